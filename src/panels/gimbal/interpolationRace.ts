/**
 * The gimbal panel's race (§3.2.2): the t moved from one orientation A to another B by
 * interpolating the Euler angles linearly (left) and by slerp (right), side by side; a slider
 * scrubs t, Play runs it, and "A = now" / "B = now" take the gimbal's current angles.
 */
import type { Vec3 } from '../../core';
import { quatFromEuler, quatSlerp } from '../../core';
import type { LabState, LabStore } from '../../state';
import { unwrapNear } from '../../state';
import { createRotationScene } from '../../render/rotationScene';
import { textNumber } from '../../render/tex';
import { View3D } from '../../render/view3d';
import { h } from '../panel';
import { touchSlider } from '../touchSlider';
import { DEG } from '../../core/units';

const rad = (a: readonly number[]): Vec3 => [a[0]! * DEG, a[1]! * DEG, a[2]! * DEG];
const reducedMotion = (): boolean =>
  window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

export interface InterpolationRace {
  readonly element: HTMLElement;
  draw(): void;
  destroy(): void;
}

export function createInterpolationRace(store: LabStore): InterpolationRace {
  const st = (): LabState => store.state;
  const racers = [0, 1].map((k) => {
    const v = new View3D({
      label:
        k === 0 ? 'The t moved by interpolating Euler angles linearly' : 'The t moved by slerp',
      cameraPosition: [2.9, 2.1, 4.3],
    });
    const scene = createRotationScene(v, { bodyAxes: false });
    return { view: v, scene };
  });
  let ends: [Vec3, Vec3] = [
    [0, 80, 0],
    [170, 80, 170],
  ];
  const scrub = h('input', {
    type: 'range',
    min: '0',
    max: '1',
    step: '0.005',
    value: '0',
    'aria-label': 'Interpolation parameter t',
    'data-field': 'interp-t',
  });
  const interpText = h('p', { class: 'hint', 'data-readout': 'interp' });
  const drawRace = (): void => {
    const t = Number(scrub.value);
    const s = st();
    const [a, b] = ends;
    const linear = a.map((x, i) => x + t * (unwrapNear(b[i]!, x) - x));
    const qEuler = quatFromEuler(rad(linear), s.order, s.frame);
    const qa = quatFromEuler(rad(a), s.order, s.frame);
    const qb = quatFromEuler(rad(b), s.order, s.frame);
    const qSlerp = quatSlerp(qa, qb, t);
    racers[0]!.scene.setRotation(qEuler);
    racers[1]!.scene.setRotation(qSlerp);
    racers.forEach((r) => r.view.requestDraw());
    const apart =
      (2 *
        Math.acos(Math.min(1, Math.abs(qEuler.reduce((acc, x, i) => acc + x * qSlerp[i]!, 0))))) /
      DEG;
    interpText.textContent = `t = ${t.toFixed(2)}: the two t's differ by ${textNumber(apart, 1)}°. From A = (${a.map((x) => textNumber(x, 0)).join(', ')})° to B = (${b
      .map((x) => textNumber(x, 0))
      .join(', ')})° in ${s.order} ${s.frame}.`;
  };
  scrub.addEventListener('input', drawRace);
  const play = h('button', { type: 'button', 'data-action': 'interp-play' }, 'Play');
  let animation = 0;
  play.addEventListener('click', () => {
    cancelAnimationFrame(animation);
    const start = performance.now();
    const step = (now: number): void => {
      // A frame's timestamp can precede the click that started it: clamp to [0, 1].
      const t = reducedMotion() ? 1 : Math.max(0, Math.min(1, (now - start) / 3000));
      scrub.value = String(t);
      drawRace();
      if (t < 1) animation = requestAnimationFrame(step);
    };
    animation = requestAnimationFrame(step);
  });
  const setA = h('button', { type: 'button', 'data-action': 'interp-set-a' }, 'A = now');
  const setB = h('button', { type: 'button', 'data-action': 'interp-set-b' }, 'B = now');
  setA.addEventListener('click', () => {
    ends = [[...st().angles] as unknown as Vec3, ends[1]];
    drawRace();
  });
  setB.addEventListener('click', () => {
    ends = [ends[0], [...st().angles] as unknown as Vec3];
    drawRace();
  });

  const element = h(
    'section',
    { class: 'race' },
    h('h3', {}, 'Interpolating: Euler angles linearly (left) against slerp (right)'),
    h('div', { class: 'race-views' }, ...racers.map((r) => r.view.element)),
    h('div', { class: 'buttons' }, play, touchSlider(scrub), setA, setB),
    interpText,
  );
  return {
    element,
    draw: drawRace,
    destroy() {
      cancelAnimationFrame(animation);
      racers.forEach((r) => {
        r.scene.dispose();
        r.view.destroy();
      });
    },
  };
}

/**
 * The `gimbal` panel (§3.2.2): three nested rings realising the chosen order and frame, each
 * draggable; a lock meter; at lock the aligned rings light up and the lost axis is named; a small
 * turn about that axis shows the jump the Euler angles must make while the quaternion moves
 * smoothly; and Euler-angle interpolation raced against slerp.
 */
import { Plane, Raycaster, Vector2, Vector3 } from 'three';
import type { Vec3 } from '../../core';
import { gimbalLostAxis, quatFromAxisAngle, quatMultiply, quatSlerp } from '../../core';
import type { LabState } from '../../state';
import { nearestEuler } from '../../state';
import type { GimbalScene } from '../../render/gimbalScene';
import { createGimbalScene } from '../../render/gimbalScene';
import { View3D } from '../../render/view3d';
import { pickNear, pointerNdc } from '../../render/viewDrags';
import { texNumber, textNumber } from '../../render/tex';
import { renderMath } from '../../render/katex';
import { attempt, numberField, orderAndFrame } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { h, liveSummary } from '../panel';
import { degrees, sentence, spoken } from '../words';
import { eulerLabel } from '../rotation/rotationPanel';
import { createInterpolationRace } from './interpolationRace';
import { DEG } from '../../core/units';
import { VIEW_CAMERAS } from '../viewCameras';

const rad = (a: readonly number[]): Vec3 => [a[0]! * DEG, a[1]! * DEG, a[2]! * DEG];
const reducedMotion = (): boolean =>
  window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

export function createGimbalPanel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  const view = new View3D({
    label: 'A gimbal: three nested rings with the t inside',
    keys: 'Keys 1, 2 and 3 turn ring 1, 2 or 3 by 5 degrees; with Shift, back by 5 degrees. Arrow keys orbit the view.',
    cameraPosition: VIEW_CAMERAS.gimbal.position,
    fov: VIEW_CAMERAS.gimbal.fov,
  });
  /** The ring moved last (by a key or a drag), said first in the summary. */
  let lastRing: number | null = null;
  let gimbal: GimbalScene | null = null;
  let built = '';
  const rebuild = (): void => {
    const key = `${st().order}/${st().frame}`;
    if (key === built) return;
    gimbal?.dispose();
    gimbal = createGimbalScene(view, st().order, st().frame);
    built = key;
  };
  view.beforeDraw = () => {
    rebuild();
    gimbal!.setAngles(rad(st().angles));
    const lock = store.derived.gimbalLockMeasure;
    gimbal!.highlight(
      lock < 0.03 ? gimbalLostAxis(rad(st().angles), st().order, st().frame).aligned : [],
    );
    if (view.canvas.dataset.wantAnchors !== undefined) {
      view.canvas.dataset.ringAnchors = JSON.stringify(ringAnchors());
    }
  };

  /**
   * For tests and automation: for each ring, a point of the canvas (CSS px) where that ring is the
   * nearest thing under the pointer. Computed only when the canvas has `data-want-anchors`.
   */
  const ringAnchors = (): Record<number, [number, number] | null> => {
    const out: Record<number, [number, number] | null> = {};
    if (!gimbal) return out;
    view.scene.updateMatrixWorld(true);
    const w = view.canvas.clientWidth;
    const hgt = view.canvas.clientHeight;
    const meshes = gimbal.rings.map((r) => r.mesh);
    for (const ring of gimbal.rings) {
      out[ring.rotation] = null;
      const radius = (ring.mesh.geometry as unknown as { parameters: { radius: number } })
        .parameters.radius;
      for (let k = 0; k < 24 && !out[ring.rotation]; k++) {
        const a = ((k * 15 + 37) * Math.PI) / 180;
        const local = new Vector3(radius * Math.cos(a), radius * Math.sin(a), 0);
        const p = ring.mesh.localToWorld(local).project(view.camera);
        raycaster.setFromCamera(new Vector2(p.x, p.y), view.camera);
        const hit = raycaster.intersectObjects(meshes, false)[0];
        if (hit?.object === ring.mesh && Math.abs(p.x) < 0.9 && Math.abs(p.y) < 0.9) {
          out[ring.rotation] = [((p.x + 1) / 2) * w, ((1 - p.y) / 2) * hgt];
        }
      }
    }
    return out;
  };

  // Dragging a ring turns it about its own axis: the pointer's angle around that axis.
  const raycaster = new Raycaster();
  const ray = (e: PointerEvent): void =>
    raycaster.setFromCamera(pointerNdc(view.canvas, e), view.camera);
  const angleOn = (plane: Plane, axis: Vector3): number | null => {
    const hit = raycaster.ray.intersectPlane(plane, new Vector3());
    if (!hit) return null;
    const u = new Vector3()
      .crossVectors(axis, Math.abs(axis.y) < 0.9 ? new Vector3(0, 1, 0) : new Vector3(1, 0, 0))
      .normalize();
    const v = new Vector3().crossVectors(axis, u);
    return Math.atan2(hit.dot(v), hit.dot(u));
  };
  type RingDrag = {
    rotation: number;
    plane: Plane;
    last: number;
    axis: Vector3;
    before: LabState['angles'];
  };
  const stopDrag = view.onDrag<RingDrag>({
    start(e) {
      if (!gimbal) return null;
      const meshes = gimbal.rings.map((r) => r.mesh);
      const hit = pickNear(view.canvas, e, (ndc) => {
        raycaster.setFromCamera(ndc, view.camera);
        return raycaster.intersectObjects(meshes, false)[0] ?? null;
      });
      if (!hit) return null;
      ray(e);
      const ring = gimbal.rings.find((r) => r.mesh === hit.object)!;
      const axis = new Vector3(
        ...(['X', 'Y', 'Z'].map((l) => (l === st().order[ring.rotation] ? 1 : 0)) as [
          number,
          number,
          number,
        ]),
      )
        .transformDirection(ring.group.matrixWorld)
        .normalize();
      const plane = new Plane().setFromNormalAndCoplanarPoint(axis, new Vector3(0, 0, 0));
      const a = angleOn(plane, axis);
      return a === null
        ? null
        : { rotation: ring.rotation, plane, last: a, axis, before: st().angles };
    },
    move(e, drag) {
      ray(e);
      const a = angleOn(drag.plane, drag.axis);
      if (a === null) return;
      let delta = a - drag.last;
      delta -= 2 * Math.PI * Math.round(delta / (2 * Math.PI));
      drag.last = a;
      const angles = [...st().angles];
      lastRing = drag.rotation;
      angles[drag.rotation] = angles[drag.rotation]! + delta / DEG;
      attempt(() => store.setState({ angles: angles as unknown as Vec3 }), report);
    },
    cancel(drag) {
      attempt(() => store.setState({ angles: drag.before }), report);
    },
  });
  view.canvas.addEventListener('keydown', (e) => {
    const map: Record<string, [number, number]> = {
      '1': [0, 1],
      '2': [1, 1],
      '3': [2, 1],
      '!': [0, -1],
      '@': [1, -1],
      '#': [2, -1],
    };
    // By the key's place too, so that Shift + 1 means −5° on any keyboard layout.
    const digit = /^(?:Digit|Numpad)([123])$/.exec(e.code)?.[1];
    const m = digit ? ([Number(digit) - 1, e.shiftKey ? -1 : 1] as [number, number]) : map[e.key];
    if (m) {
      e.preventDefault();
      const angles = [...st().angles];
      lastRing = m[0];
      angles[m[0]] = angles[m[0]]! + 5 * m[1];
      attempt(() => store.setState({ angles: angles as unknown as Vec3 }), report);
    } else if (e.key.startsWith('Arrow')) {
      e.preventDefault();
      const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[
        e.key
      ] as [number, number];
      view.orbit(d[0] * 5 * DEG, d[1] * 5 * DEG);
    }
  });

  const [orderControl, frameControl] = orderAndFrame(store, report, true);
  const angleFields = [0, 1, 2].map((i) =>
    numberField({
      label: eulerLabel(st().order, st().frame, i),
      name: `gimbal-angles-${i}`,
      get: () => st().angles[i]!,
      set: (x) =>
        store.setState({
          angles: st()
            .angles.map((c, k) => (k === i ? String(x) : String(c)))
            .join(','),
        }),
      slider: { min: -180, max: 180, step: 0.5 },
      // Rounded for reading (a drag leaves 18.000062); the state keeps every digit.
      format: (x) => String(Number(x.toFixed(2))),
      unit: '°',
    }),
  );

  const meterBar = h('div', { class: 'meter-fill' });
  const meterValue = h('output', { 'data-readout': 'lock-measure' });
  const lockMath = h('div', { class: 'math', 'data-readout': 'lock-math' });
  const meter = h(
    'div',
    {
      class: 'lock-meter',
      role: 'meter',
      'aria-valuemin': '0',
      'aria-valuemax': '1',
      'aria-label': 'Gimbal lock measure',
    },
    h('div', { class: 'meter-track' }, meterBar),
    meterValue,
  );
  const lockText = h('p', {
    class: 'lock-text',
    'data-readout': 'lock-text',
  });

  // A small turn about the lost axis: the t moves 5°, the Euler angles jump.
  const jumpText = h('p', { class: 'hint', 'data-readout': 'jump' });
  const jumpButton = h(
    'button',
    { type: 'button', 'data-action': 'lost-turn' },
    'Turn the t 5° about the lost axis',
  );
  let animation = 0;
  /** The pose the jump's sentence speaks of: any other change makes the sentence stale. */
  let jumpPose: string | null = null;
  const poseOf = (s: { angles: readonly number[]; order: string; frame: string }): string =>
    `${s.order}/${s.frame}/${s.angles.join(',')}`;
  jumpButton.addEventListener('click', () => {
    cancelAnimationFrame(animation);
    jumpText.textContent = '';
    jumpPose = null;
    const s0 = st();
    const q0 = store.derived.quat;
    const { axis } = gimbalLostAxis(rad(s0.angles), s0.order, s0.frame);
    const q1 = quatMultiply(quatFromAxisAngle(axis, 5 * DEG), q0);
    const start = performance.now();
    const duration = reducedMotion() ? 0 : 1200;
    const step = (now: number): void => {
      // A frame's timestamp can precede the click that started it: clamp to [0, 1].
      const t = duration ? Math.max(0, Math.min(1, (now - start) / duration)) : 1;
      const q = quatSlerp(q0, q1, t);
      attempt(() => store.setState({ angles: nearestEuler(st(), q), mode: 'euler' }), report);
      if (t < 1) animation = requestAnimationFrame(step);
      else {
        const d = st().angles.map((a, i) => a - s0.angles[i]!);
        jumpText.textContent = `The t turned by 5° about (${axis.map((x) => textNumber(x, 3)).join(', ')}); to follow it the Euler angles changed by (${d
          .map((x) => `${x >= 0 ? '+' : ''}${textNumber(x, 1)}°`)
          .join(', ')}), while the quaternion moved by 5° along a great circle.`;
        jumpPose = poseOf(st());
      }
    };
    animation = requestAnimationFrame(step);
  });
  const lockPoseButton = h(
    'button',
    { type: 'button', 'data-action': 'lock-pose' },
    'Go to gimbal lock',
  );
  lockPoseButton.addEventListener('click', () => {
    const proper = st().order[0] === st().order[2];
    const a = st().angles;
    attempt(() => store.setState({ angles: [a[0], proper ? 0 : 90, a[2]], mode: 'euler' }), report);
  });

  const race = createInterpolationRace(store);

  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel gimbal-panel' },
    summary.element,
    h(
      'header',
      { class: 'panel-head' },
      h('h2', {}, 'The gimbal and gimbal lock (§3.2.2)'),
      orderControl.element,
      frameControl.element,
    ),
    h(
      'div',
      { class: 'rotation-main' },
      h(
        'div',
        {},
        view.element,
        h(
          'p',
          { class: 'hint' },
          'Drag a ring to turn it; drag around to orbit. Keys 1, 2, 3 turn the rings (Shift for back), arrows orbit.',
        ),
      ),
      h(
        'div',
        { class: 'controls' },
        ...angleFields.map((f) => f.element),
        meter,
        lockText,
        lockMath,
        h('div', { class: 'buttons' }, lockPoseButton, jumpButton),
        jumpText,
      ),
    ),
    race.element,
  );
  container.append(root);

  const controls = [orderControl, frameControl, ...angleFields];
  const panel: Panel = {
    update() {
      const s = st();
      controls.forEach((c) => c.update());
      // The jump's sentence is about the pose it left the t in; another pose makes it stale.
      if (jumpPose !== null && jumpPose !== poseOf(s)) {
        jumpPose = null;
        jumpText.textContent = '';
      }
      angleFields.forEach((f, i) => {
        const l = f.element.querySelector('label');
        if (l) l.textContent = eulerLabel(s.order, s.frame, i);
      });
      const measure = store.derived.gimbalLockMeasure;
      meterBar.style.width = `${(measure * 100).toFixed(1)}%`;
      meterBar.classList.toggle('low', measure < 0.1);
      meter.setAttribute('aria-valuenow', measure.toFixed(3));
      meterValue.textContent = `${measure.toFixed(3)} (${s.order[0] === s.order[2] ? '|sin β|' : '|cos β|'} of the middle angle)`;
      // The measure in the article's terms: the three ring axes as the columns of a determinant.
      const proper = s.order[0] === s.order[2];
      const fn = proper ? '|\\sin' : '|\\cos';
      const det = `\\left|\\det\\begin{pmatrix}\\mathbf{g}_1 & \\mathbf{g}_2 & \\mathbf{g}_3\\end{pmatrix}\\right|`;
      const value = `${fn}\\,${texNumber(s.angles[1], 2)}^\\circ| = ${texNumber(measure, 4)}`;
      renderMath(
        lockMath,
        [
          `${det} = ${fn}\\,\\beta| = ${value}`,
          `\\begin{aligned} ${det} &= ${fn}\\,\\beta| \\\\ &= ${value} \\end{aligned}`,
          `\\begin{aligned} ${det} &= ${fn}\\,\\beta| \\\\ &= ${value.replace('| =', '| \\\\ &=')} \\end{aligned}`,
        ],
        { display: true },
      );
      if (measure < 0.03) {
        const lost = gimbalLostAxis(rad(s.angles), s.order, s.frame);
        lockText.textContent = `${store.derived.euler.gimbalLock ? 'Gimbal lock' : 'Nearly locked'}: the rings of rotations ${lost.aligned[0] + 1} and ${lost.aligned[1] + 1} turn about the same axis. Turning about (${lost.axis
          .map((x) => textNumber(x, 3))
          .join(', ')}) is lost: no small change of the three angles produces it.`;
        lockText.classList.add('locked');
      } else {
        lockText.textContent = 'The three ring axes are independent: any small turn is reachable.';
        lockText.classList.remove('locked');
      }
      const ring = (k: number) =>
        `ring ${k + 1}, about ${s.order[k]!.toLowerCase()}, ${degrees(s.angles[k]!)}`;
      const rings = [0, 1, 2].map(ring).join('; ');
      const lock = `lock measure ${spoken(measure, 2)}${measure < 0.03 ? ': gimbal lock, one direction of turn is lost' : ''}`;
      view.describe(`${rings}; ${lock}`);
      const first = lastRing === null ? rings : ring(lastRing);
      summary.say(`${sentence(first)}. ${sentence(lock)}.`);
      view.requestDraw();
      race.draw();
    },
    destroy() {
      summary.destroy();
      cancelAnimationFrame(animation);
      stopDrag();
      gimbal?.dispose();
      view.destroy();
      race.destroy();
      root.remove();
    },
  };
  return panel;
}

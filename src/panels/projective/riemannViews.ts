/**
 * §1's two spheres (note 14), side by side, each a 3-D view of its own (the shared view
 * machinery: its own context while there are fewer than eight on the page, the shared renderer
 * beyond; a drag or the arrow keys turn it): the Riemann sphere, onto which the board's plane is
 * wrapped (its lines become circles through the north pole N, and the whole horizon at infinity
 * is N); and the sphere of directions round the eye, the picture sphere's own model (the
 * board's lines become great circles, and each family of parallels meets at its own pair of
 * opposite points, its vanishing point).
 */
import type { Vec3 } from '../../core';
import type { RiemannDerived } from '../../state/projective';
import type { SphereCurve, SphereMark } from '../../render/sphereOfPoints';
import { createSphereOfPoints } from '../../render/sphereOfPoints';
import { View3D } from '../../render/view3d';
import { h } from '../panel';

export interface SphereViews {
  readonly element: HTMLElement;
  draw(r: RiemannDerived): void;
  destroy(): void;
}

const COLOURS = { u: '#2f6fd6', v: '#b06d00', circle: '#1d1d1f' } as const;
const KEYS = 'Arrow keys turn the sphere (Shift: faster); + and − zoom.';

/** One sphere in a view of its own, with its caption. */
function sphereView(title: string, description: string) {
  const view = new View3D({
    label: `${title} ${description}`,
    keys: KEYS,
    cameraPosition: [2.4, 1.5, 2.6],
    fov: 38,
  });
  view.canvas.addEventListener('keydown', (e) => {
    const step = ((e.shiftKey ? 15 : 5) * Math.PI) / 180;
    const turn: Record<string, [number, number]> = {
      ArrowLeft: [step, 0],
      ArrowRight: [-step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const t = turn[e.key];
    if (t) {
      e.preventDefault();
      view.orbit(t[0], t[1]);
    } else if (e.key === '+' || e.key === '=') view.zoom(0.9);
    else if (e.key === '-') view.zoom(1.1);
  });
  const sphere = createSphereOfPoints(view);
  const element = h(
    'figure',
    { class: 'sphere' },
    view.element,
    h('figcaption', {}, h('strong', {}, title), ` ${description}`),
  );
  return { view, sphere, element };
}

/** The two spheres of note 14. */
export function createSphereViews(): SphereViews {
  const riemann = sphereView(
    'The Riemann sphere.',
    'The board’s plane wrapped round the sphere from its south pole: every line of the grid becomes a circle through the north pole N, whatever its direction — one point at infinity for the whole plane.',
  );
  const directions = sphereView(
    'The sphere of directions round the eye.',
    'Each line of the grid, seen from the eye, sweeps a great circle. The lines of one family meet only at their own pair of opposite points: their vanishing point, one for each direction — a whole line of points at infinity, the horizon.',
  );
  const element = h('div', { class: 'spheres' }, riemann.element, directions.element);
  return {
    element,
    draw(r) {
      const curves: SphereCurve[] = r.lines.map((l) => ({
        points: r.samples.slice(l.from, l.to).map((s) => s.sphere),
        color: COLOURS[l.family],
      }));
      riemann.sphere.update(curves, [
        { p: [0, 0, 1], text: 'N', color: '#c0392b' },
        { p: [0, 0, -1], text: 'O', color: '#c0392b' },
      ]);
      riemann.view.describe(
        `The Riemann sphere: ${r.lines.length - 1} lines of the board’s grid, each a circle through N at the top, and the board’s circle round the equator.`,
      );
      // Directions in the viewer's frame (x right, y up, z ahead), drawn with y up: (x, z, y).
      const turn = (d: Vec3): Vec3 => [d[0], d[2], d[1]];
      const opposite = (d: Vec3): Vec3 => [-d[0], -d[1], -d[2]];
      const dirCurves: SphereCurve[] = r.directions.flatMap((l) => [
        { points: l.dirs.map(turn), color: COLOURS[l.family] },
        { points: l.dirs.map((d) => turn(opposite(d))), color: COLOURS[l.family], faint: true },
      ]);
      const { u, v } = r.vanishing;
      const marks: SphereMark[] = [
        { p: turn(u), text: 'V', color: COLOURS.u },
        { p: turn(opposite(u)), text: '−V', color: COLOURS.u },
        { p: turn(v), text: 'U', color: COLOURS.v },
        { p: turn(opposite(v)), text: '−U', color: COLOURS.v },
      ];
      directions.sphere.update(dirCurves, marks);
      directions.view.describe(
        'The sphere of directions: each line of the grid a great circle; the blue family meets at V and −V, the orange at U and −U.',
      );
    },
    destroy() {
      for (const s of [riemann, directions]) {
        s.sphere.dispose();
        s.view.destroy();
      }
    },
  };
}

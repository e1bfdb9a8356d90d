/**
 * §1's two spheres (note 14), side by side, each turned by the arrow keys or a drag: the Riemann
 * sphere, onto which the board's plane is wrapped (its lines become circles through the north
 * pole N, and the whole horizon at infinity is N); and the sphere of directions round the eye,
 * the picture sphere's own model (the board's lines become great circles, and each family of
 * parallels meets at its own pair of opposite points, its vanishing point).
 */
import type { Vec3 } from '../../core';
import type { RiemannDerived } from '../../state/projective';
import { fingerGestures } from '../../render/fingers';
import { h, svgEl } from '../panel';

const SIZE = 260;
const R = 110;

export interface SphereView {
  readonly element: HTMLElement;
  draw(r: RiemannDerived): void;
  destroy(): void;
}

type Curve = { readonly points: readonly Vec3[]; readonly cls: string };
type Mark = { readonly p: Vec3; readonly label: string; readonly cls: string };

/** One sphere, seen from outside by an orthographic view that the learner turns. */
function sphere(
  title: string,
  description: string,
): {
  element: HTMLElement;
  draw(curves: readonly Curve[], marks: readonly Mark[]): void;
  destroy(): void;
} {
  let az = 35;
  let el = 20;
  const svg = svgEl('svg', {
    class: 'sphere-svg',
    viewBox: `0 0 ${SIZE} ${SIZE}`,
    role: 'img',
    tabindex: '0',
    'aria-roledescription': 'sphere you can turn',
    'aria-label': `${title}: ${description} Turn it with the arrow keys.`,
  });
  const content = svgEl('g');
  svg.append(svgEl('circle', { class: 'sphere-rim', cx: SIZE / 2, cy: SIZE / 2, r: R }), content);
  /** World (x right, y away, z up: the Riemann sphere's frame) to the view: x right, y up, depth towards the reader. */
  const view = (p: Vec3): Vec3 => {
    const a = (az * Math.PI) / 180;
    const e = (el * Math.PI) / 180;
    const x = p[0] * Math.cos(a) - p[1] * Math.sin(a);
    const y0 = p[0] * Math.sin(a) + p[1] * Math.cos(a);
    const up = p[2] * Math.cos(e) + y0 * Math.sin(e);
    const depth = -y0 * Math.cos(e) + p[2] * Math.sin(e);
    return [x, up, depth];
  };
  const sx = (v: Vec3): string => (SIZE / 2 + R * v[0]).toFixed(1);
  const sy = (v: Vec3): string => (SIZE / 2 - R * v[1]).toFixed(1);
  let last: { curves: readonly Curve[]; marks: readonly Mark[] } = { curves: [], marks: [] };
  const render = (): void => {
    const nodes: SVGElement[] = [];
    for (const c of last.curves) {
      // Front (towards the reader) solid, back dotted.
      let front = '';
      let back = '';
      let prevFront: boolean | null = null;
      for (const p of c.points) {
        const v = view(p);
        const isFront = v[2] >= 0;
        const cmd = `${sx(v)} ${sy(v)}`;
        if (isFront) front += `${prevFront === true ? 'L' : 'M'}${cmd}`;
        else back += `${prevFront === false ? 'L' : 'M'}${cmd}`;
        prevFront = isFront;
      }
      if (back) nodes.push(svgEl('path', { class: `${c.cls} back`, d: back }));
      if (front) nodes.push(svgEl('path', { class: c.cls, d: front }));
    }
    for (const m of last.marks) {
      const v = view(m.p);
      const g = svgEl('g', { class: `sphere-mark ${m.cls}${v[2] < 0 ? ' back' : ''}` });
      g.append(svgEl('circle', { cx: sx(v), cy: sy(v), r: 5 }));
      const t = svgEl('text', {
        x: (Number(sx(v)) + 8).toFixed(1),
        y: (Number(sy(v)) - 8).toFixed(1),
      });
      t.textContent = m.label;
      g.append(t);
      nodes.push(g);
    }
    content.replaceChildren(...nodes);
  };
  const onKey = (e: KeyboardEvent): void => {
    const step = e.shiftKey ? 15 : 5;
    if (e.key === 'ArrowLeft') az -= step;
    else if (e.key === 'ArrowRight') az += step;
    else if (e.key === 'ArrowUp') el = Math.min(89, el + step);
    else if (e.key === 'ArrowDown') el = Math.max(-89, el - step);
    else return;
    e.preventDefault();
    render();
  };
  // A mouse drag or a sideways (or held) finger turns it; a steep swipe scrolls the page.
  let from: { x: number; y: number; az: number; el: number } | null = null;
  const stop = fingerGestures(svg, {
    begin(e) {
      from = { x: e.clientX, y: e.clientY, az, el };
      return true;
    },
    move(e) {
      if (!from) return;
      az = from.az + (e.clientX - from.x) * 0.5;
      el = Math.max(-89, Math.min(89, from.el + (e.clientY - from.y) * 0.5));
      render();
    },
    end() {
      from = null;
    },
    cancel() {
      if (from) [az, el] = [from.az, from.el];
      from = null;
      render();
    },
  });
  svg.addEventListener('keydown', onKey);
  const element = h(
    'figure',
    { class: 'sphere' },
    svg,
    h('figcaption', {}, h('strong', {}, title), ` ${description}`),
  );
  return {
    element,
    draw(curves, marks) {
      last = { curves, marks };
      render();
    },
    destroy() {
      svg.removeEventListener('keydown', onKey);
      stop();
    },
  };
}

/** The two spheres of note 14. */
export function createSphereViews(): SphereView {
  const riemann = sphere(
    'The Riemann sphere.',
    'The board’s plane wrapped round the sphere from its south pole: every line of the grid becomes a circle through the north pole N, whatever its direction — one point at infinity for the whole plane.',
  );
  const directions = sphere(
    'The sphere of directions round the eye.',
    'Each line of the grid, seen from the eye, sweeps a great circle. The lines of one family meet only at their own pair of opposite points: their vanishing point, one for each direction — a whole line of points at infinity, the horizon.',
  );
  const element = h('div', { class: 'spheres' }, riemann.element, directions.element);
  return {
    element,
    draw(r) {
      const curves: Curve[] = r.lines.map((l) => ({
        points: r.samples.slice(l.from, l.to).map((s) => s.sphere),
        cls: `sphere-line family-${l.family}`,
      }));
      riemann.draw(curves, [
        { p: [0, 0, 1], label: 'N = ∞', cls: 'north' },
        { p: [0, 0, -1], label: 'centre', cls: 'south' },
      ]);
      // Directions in the viewer's frame (x right, y up, z ahead), drawn with z up for the view: (x, z, y).
      const turn = (d: Vec3): Vec3 => [d[0], d[2], d[1]];
      const dirCurves: Curve[] = r.directions.flatMap((l) => [
        { points: l.dirs.map(turn), cls: `sphere-line family-${l.family}` },
        {
          points: l.dirs.map((d) => turn([-d[0], -d[1], -d[2]])),
          cls: `sphere-line family-${l.family} opposite`,
        },
      ]);
      const { u, v } = r.vanishing;
      directions.draw(dirCurves, [
        { p: turn(u), label: 'V', cls: 'family-u' },
        { p: turn([-u[0], -u[1], -u[2]]), label: '−V', cls: 'family-u' },
        { p: turn(v), label: 'U', cls: 'family-v' },
        { p: turn([-v[0], -v[1], -v[2]]), label: '−U', cls: 'family-v' },
      ]);
    },
    destroy() {
      riemann.destroy();
      directions.destroy();
    },
  };
}

/**
 * The glass sphere unrolled (§1, issue 29): the whole sphere of directions around the eye as the
 * picture's map lays it flat ("ironed"), beside the scene panel's 3-D view. Its graticule — for an
 * azimuthal map, circles at every 15° from the line of sight and meridians every 30°; for a
 * panorama, every 30° of azimuth and elevation — shows how the map stretches the sphere; the
 * picture's frame is the patch the picture shows, and the scene's rays are the dots.
 */
import type { Vec2, Vec3 } from '../../core';
import { isCylindrical, pictureHalfWidth, projectionLimit, projector } from '../../core';
import type { LabState, worldOf } from '../../state';
import { viewerOf } from '../../state';
import { h, svgEl } from '../panel';
import { MAP_WORDS } from '../mapNames';
import { pictureExtent } from '../picture/svg';
import { DEG } from '../../core/units';

const [W, H] = [400, 300];

export interface UnrolledSphere {
  readonly element: HTMLElement;
  draw(s: LabState, world: ReturnType<typeof worldOf>): void;
}

export function createUnrolledSphere(): UnrolledSphere {
  const svg = svgEl('svg', {
    viewBox: `0 0 ${W} ${H}`,
    class: 'unrolled-sphere',
    role: 'img',
    'data-readout': 'unrolled-sphere',
  });
  const caption = h('figcaption', {});
  const element = h('figure', { class: 'unrolled' }, svg, caption);
  return {
    element,
    draw(s, world) {
      const beta = s.balance * DEG;
      const project = projector(s.projection, 1, beta);
      const { angle, open } = projectionLimit(s.projection);
      // A map that ends is shown whole (panoramas: their full turn); one that runs off to
      // infinity, out to half as far again as the picture reaches (at least 100°), so that the
      // picture's patch is not lost in the outskirts.
      const reach = open
        ? Math.min(angle - 5 * DEG, Math.max(100 * DEG, 0.75 * s.fov * DEG))
        : angle;
      const whole = pictureHalfWidth(s.projection, reach, 1, beta);
      const k = (W / 2 - 12) / whole;
      const X = (u: number): number => W / 2 + k * u;
      const Y = (v: number): number => H / 2 - k * v;
      const path = (dirs: readonly Vec3[]): string => {
        let d = '';
        let pen = false;
        let last: Vec2 | null = null;
        for (const v of dirs) {
          const p = project(v);
          // Off the map, or a jump across a panorama's seam: lift the pen.
          if (!p || (last && Math.hypot(p[0] - last[0], p[1] - last[1]) > whole * 0.5)) {
            pen = false;
            last = p;
            if (!p) continue;
          }
          d += `${pen ? 'L' : 'M'}${X(p[0]).toFixed(1)},${Y(p[1]).toFixed(1)}`;
          pen = true;
          last = p;
        }
        return d;
      };
      const lines: string[] = [];
      if (isCylindrical(s.projection)) {
        const at = (l: number, f: number): Vec3 => [
          Math.cos(f) * Math.sin(l),
          Math.sin(f),
          Math.cos(f) * Math.cos(l),
        ];
        for (let l = -180; l <= 180; l += 30) {
          const dirs: Vec3[] = [];
          for (let f = -89; f <= 89; f += 2) dirs.push(at(l * DEG * 0.999, f * DEG));
          lines.push(path(dirs));
        }
        for (let f = -60; f <= 60; f += 30) {
          const dirs: Vec3[] = [];
          for (let l = -179; l <= 179; l += 2) dirs.push(at(l * DEG, f * DEG));
          lines.push(path(dirs));
        }
      } else {
        const at = (t: number, f: number): Vec3 => [
          Math.sin(t) * Math.cos(f),
          Math.sin(t) * Math.sin(f),
          Math.cos(t),
        ];
        for (let t = 15; t * DEG <= reach + 1e-9; t += 15) {
          const dirs: Vec3[] = [];
          for (let f = 0; f <= 360; f += 4) dirs.push(at(t * DEG, f * DEG));
          lines.push(path(dirs));
        }
        for (let f = 0; f < 360; f += 30) {
          const dirs: Vec3[] = [];
          for (let t = 0; t * DEG <= reach + 1e-9; t += 2) dirs.push(at(t * DEG, f * DEG));
          lines.push(path(dirs));
        }
      }
      // The picture's frame: the patch of the sphere the picture shows.
      const hw = pictureExtent(s) / s.d;
      const hh = (hw * 3) / 4;
      const { toView } = viewerOf(s);
      const dots = world.corners
        .map((c) => project(toView(c.p)))
        .filter((p): p is Vec2 => !!p && Math.abs(p[0]) <= whole && Math.abs(p[1]) <= whole);
      svg.replaceChildren(
        svgEl('rect', { x: 0, y: 0, width: W, height: H, class: 'paper' }),
        ...lines.filter(Boolean).map((d) => svgEl('path', { d, class: 'graticule' })),
        svgEl('rect', {
          x: X(-hw),
          y: Y(hh),
          width: 2 * k * hw,
          height: 2 * k * hh,
          class: 'patch',
          'data-patch': '',
        }),
        ...dots.map((p) => svgEl('circle', { cx: X(p[0]), cy: Y(p[1]), r: 2.5, class: 'pierce' })),
      );
      const words = MAP_WORDS[s.projection];
      svg.setAttribute(
        'aria-label',
        `The sphere of directions unrolled by ${words.inSentence}: its graticule, the picture's frame and the scene's rays.`,
      );
      caption.textContent = `The sphere unrolled by ${words.inSentence}${open ? ` (out to ${Math.round(reach / DEG)}° from the line of sight)` : ''}: the graticule shows how it is stretched flat; the rectangle is the picture (${Math.round(s.fov)}° across), the dots are where the scene’s rays pierce the sphere.`;
    },
  };
}

/**
 * Tissot's indicatrices on the picture (§4, issue 29): small circles of the sphere of directions
 * (5° across, at every 30° from the line of sight and every 45° of azimuth) drawn through the
 * picture's own map. A map that keeps angles draws them round, one that keeps areas draws them
 * all the same size, linear perspective stretches them towards its edge: how each map bends the
 * sphere to flatten it, at a glance.
 */
import type { Vec2, Vec3 } from '../../core';
import { isCylindrical, projectionLimit } from '../../core';
import type { PictureFrame } from './svg';
import { svgEl } from './svg';
import { DEG } from '../../core/units';

/** The indicatrices' angular radius. */
export const TISSOT_RADIUS = 5 * DEG;

/** The unit directions of a small circle of angular radius ρ about the direction at (θ, φ). */
function smallCircle(theta: number, phi: number, rho: number, count = 40): Vec3[] {
  const c: Vec3 = [
    Math.sin(theta) * Math.cos(phi),
    Math.sin(theta) * Math.sin(phi),
    Math.cos(theta),
  ];
  // Two unit vectors perpendicular to c: along θ and along φ.
  const e1: Vec3 = [
    Math.cos(theta) * Math.cos(phi),
    Math.cos(theta) * Math.sin(phi),
    -Math.sin(theta),
  ];
  const e2: Vec3 = [-Math.sin(phi), Math.cos(phi), 0];
  const out: Vec3[] = [];
  for (let i = 0; i <= count; i++) {
    const a = (2 * Math.PI * i) / count;
    const s = Math.sin(rho);
    out.push([
      Math.cos(rho) * c[0] + s * (Math.cos(a) * e1[0] + Math.sin(a) * e2[0]),
      Math.cos(rho) * c[1] + s * (Math.cos(a) * e1[1] + Math.sin(a) * e2[1]),
      Math.cos(rho) * c[2] + s * (Math.cos(a) * e1[2] + Math.sin(a) * e2[2]),
    ]);
  }
  return out;
}

/** Draws the indicatrices the picture shows into `layer` (each a closed path, data-tissot="θ,φ"). */
export function drawTissot(
  layer: SVGGElement,
  { state: s, project, X, Y, extent, k }: PictureFrame,
): void {
  layer.replaceChildren();
  const { angle, open } = projectionLimit(s.projection);
  const reach = Math.min((s.fov / 2) * DEG + 45 * DEG, open ? angle - TISSOT_RADIUS : angle);
  const margin = extent * 1.6 + 40 / k;
  for (let t = 0; t <= 180; t += 30) {
    const theta = t * DEG;
    if (theta + TISSOT_RADIUS > reach + 1e-9 && t > 0) break;
    for (let f = 0; f < 360; f += t === 0 ? 360 : 45) {
      // A panorama unrolls the circles round straight up and straight down into bands across
      // the whole picture: those are left out.
      if (isCylindrical(s.projection) && t === 90 && (f === 90 || f === 270)) continue;
      const pts = smallCircle(theta, f * DEG, TISSOT_RADIUS).map(project);
      if (pts.some((p) => !p)) continue;
      const img = pts as Vec2[];
      if (img.every((p) => Math.abs(p[0]) > margin || Math.abs(p[1]) > margin)) continue;
      const d = img
        .map((p, i) => `${i ? 'L' : 'M'}${X(p[0]).toFixed(2)},${Y(p[1]).toFixed(2)}`)
        .join('');
      layer.append(svgEl('path', { d: `${d}Z`, class: 'tissot', 'data-tissot': `${t},${f}` }));
    }
  }
}

/**
 * Drawing the picture (§2, §4): the polylines of a scene projected through linear perspective
 * (straight edges stay straight, clipped at a near plane) or any other map of the picture sphere
 * (pictureMaps.ts: straight edges become curves, subdivided adaptively until the chord is within
 * a tolerance of the curve).
 */
import type { Vec2, Vec3 } from './types';
import type { PictureProjection, Projector } from './pictureMaps';

export type { PictureProjection, Projector } from './pictureMaps';
export { projector } from './pictureMaps';

const mid = (a: Vec3, b: Vec3): Vec3 => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];

/**
 * The images of a polyline (points in the viewer's frame) as 2-D polylines, broken where the
 * line leaves the picture (behind the eye). `tolerance` is in picture units: for a curved map, segments
 * are split until the image of each midpoint is within it of the chord (at most 2¹² pieces a
 * segment; a segment whose image is shorter than 8 tolerances and whose midpoint is within it
 * is not split at all). Given `box`, the part of the picture that will be shown, a piece whose
 * image lies well outside it is not split further (it is clipped away after). For linear
 * perspective, segments are clipped at z = near.
 */
export function projectPolyline(
  points: readonly Vec3[],
  kind: PictureProjection,
  project: Projector,
  tolerance: number,
  near = 1e-3,
  box?: PictureBox,
): Vec2[][] {
  const out: Vec2[][] = [];
  let current: Vec2[] = [];
  const flush = (): void => {
    if (current.length > 1) out.push(current);
    current = [];
  };
  const push = (p: Vec2): void => {
    const last = current[current.length - 1];
    if (!last || last[0] !== p[0] || last[1] !== p[1]) current.push(p);
  };
  for (let i = 0; i + 1 < points.length; i++) {
    let a = points[i]!;
    let b = points[i + 1]!;
    if (kind === 'linear') {
      if (a[2] < near && b[2] < near) {
        flush();
        continue;
      }
      const clip = (p: Vec3, q: Vec3): Vec3 => {
        const t = (near - p[2]) / (q[2] - p[2]);
        return [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), near];
      };
      if (a[2] < near) {
        flush();
        a = clip(a, b);
      }
      const endsVisible = b[2] >= near;
      if (!endsVisible) b = clip(a, b);
      push(project(a)!);
      push(project(b)!);
      if (!endsVisible) flush();
      continue;
    }
    const pa = project(a);
    const pb = project(b);
    if (!pa || !pb) {
      flush();
      continue;
    }
    push(pa);
    subdivide(a, b, pa, pb, 0);
  }
  flush();
  return out;

  function subdivide(a: Vec3, b: Vec3, pa: Vec2, pb: Vec2, depth: number): void {
    const m = mid(a, b);
    const pm = project(m);
    if (!pm) {
      flush();
      return;
    }
    const cu = (pa[0] + pb[0]) / 2;
    const cv = (pa[1] + pb[1]) / 2;
    const off = Math.hypot(pm[0] - cu, pm[1] - cv);
    const chord = Math.hypot(pb[0] - pa[0], pb[1] - pa[1]);
    if (box && depth >= 1) {
      // Off the picture, with room for the curve's bulge: clipped away later, so not refined.
      const grow = 2 * off + tolerance;
      if (
        Math.max(pa[0], pb[0], pm[0]) + grow < box.minX ||
        Math.min(pa[0], pb[0], pm[0]) - grow > box.maxX ||
        Math.max(pa[1], pb[1], pm[1]) + grow < box.minY ||
        Math.min(pa[1], pb[1], pm[1]) - grow > box.maxY
      ) {
        push(pb);
        return;
      }
    }
    if ((off <= tolerance && (depth >= 1 || chord < 8 * tolerance)) || depth >= 12) {
      if (depth >= 12 && off > 50 * tolerance) {
        // A jump (the line passes close behind the eye): break the curve here.
        flush();
        push(pb);
        return;
      }
      push(pb);
      return;
    }
    subdivide(a, m, pa, pm, depth + 1);
    subdivide(m, b, pm, pb, depth + 1);
  }
}

/** An axis-aligned rectangle of the picture plane. */
export interface PictureBox {
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
}

/**
 * The parts of 2-D polylines that lie inside `box` (Liang–Barsky on each segment): a line that
 * leaves the box is broken there and resumes where it comes back, with the exact crossing
 * points. What a picture draws should be clipped first: near the eye (linear) and behind it
 * (Airy) images reach enormous coordinates, and a renderer that dashes or rasterises such a
 * line does work for millions of invisible pixels. Non-finite points break a line. A box with
 * `minX > maxX` or `minY > maxY` is a RangeError.
 */
export function clipPolylines(parts: readonly (readonly Vec2[])[], box: PictureBox): Vec2[][] {
  const { minX, minY, maxX, maxY } = box;
  if (!(minX <= maxX && minY <= maxY))
    throw new RangeError('box must have minX ≤ maxX and minY ≤ maxY');
  const out: Vec2[][] = [];
  for (const line of parts) {
    let current: Vec2[] = [];
    const flush = (): void => {
      if (current.length > 1) out.push(current);
      current = [];
    };
    for (let i = 0; i + 1 < line.length; i++) {
      const a = line[i]!;
      const b = line[i + 1]!;
      const dx = b[0] - a[0];
      const dy = b[1] - a[1];
      if (![a[0], a[1], dx, dy].every(Number.isFinite)) {
        flush();
        continue;
      }
      // Liang–Barsky: the parameter range [t0, t1] of a + t(b − a) inside the box.
      let t0 = 0;
      let t1 = 1;
      const edges: [number, number][] = [
        [-dx, a[0] - minX],
        [dx, maxX - a[0]],
        [-dy, a[1] - minY],
        [dy, maxY - a[1]],
      ];
      let inside = true;
      for (const [p, q] of edges) {
        if (p === 0) {
          if (q < 0) inside = false;
        } else {
          const t = q / p;
          if (p < 0) t0 = Math.max(t0, t);
          else t1 = Math.min(t1, t);
        }
      }
      if (!inside || t0 > t1) {
        flush();
        continue;
      }
      // A crossing lies on an edge: clamping corrects the rounding of far-away endpoints.
      const at = (t: number): Vec2 => [
        Math.min(maxX, Math.max(minX, a[0] + t * dx)),
        Math.min(maxY, Math.max(minY, a[1] + t * dy)),
      ];
      const start: Vec2 = t0 === 0 ? a : at(t0);
      const end: Vec2 = t1 === 1 ? b : at(t1);
      if (t0 > 0) flush();
      if (!current.length) current.push(start);
      current.push(end);
      if (t1 < 1) flush();
    }
    flush();
  }
  return out;
}

/**
 * Lines traced on a photograph of Fig 6's green box taken through a lens: points along each
 * edge's image, bent by the lens's radial distortion and, if asked, shaken by a seeded noise.
 * For the camera panel's tests (state and browser).
 */
import type { Vec2, Vec3 } from '../../src/core';
import {
  directionFromViewer,
  distortPoint,
  figure6Boxes,
  projectLinear,
  toViewer,
} from '../../src/core';
import type { CameraLineInput, SceneAxis } from '../../src/state';

const DEG = Math.PI / 180;

/** A seeded normal deviate (Box–Muller over a Park–Miller generator). */
function normal(seed: number): () => number {
  let s = seed;
  const u = (): number => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647;
  };
  return () => Math.sqrt(-2 * Math.log(u())) * Math.cos(2 * Math.PI * u());
}

/** The pinhole image of a segment cut to the frame |u| ≤ 1.2, |v| ≤ 0.9 (null if none of it is there). */
function clipped(a: Vec2, b: Vec2): [Vec2, Vec2] | null {
  let t0 = 0;
  let t1 = 1;
  const d: Vec2 = [b[0] - a[0], b[1] - a[1]];
  for (const [p, q] of [
    [-d[0], a[0] + 1.2],
    [d[0], 1.2 - a[0]],
    [-d[1], a[1] + 0.9],
    [d[1], 0.9 - a[1]],
  ] as const) {
    if (p === 0) {
      if (q < 0) return null;
    } else if (p < 0) t0 = Math.max(t0, q / p);
    else t1 = Math.min(t1, q / p);
  }
  if (t1 - t0 < 0.05) return null;
  return [
    [a[0] + t0 * d[0], a[1] + t0 * d[1]],
    [a[0] + t1 * d[0], a[1] + t1 * d[1]],
  ];
}

/**
 * The green box's edges as a viewer at the origin sees them through a lens of `k1`, in a frame
 * 1.2 wide and 0.9 high on either side: `n` points along what the frame shows of each edge, each
 * moved by `noise` (a normal deviate per coordinate, picture units).
 */
export function photographed(o: {
  yaw: number;
  pitch: number;
  d: number;
  k1: number;
  n: number;
  noise?: number;
  seed?: number;
}): CameraLineInput[] {
  const green = figure6Boxes()[0]!;
  const rand = normal(o.seed ?? 7);
  const dirOf = (a: Vec3, b: Vec3): SceneAxis => (a[0] !== b[0] ? 'x' : a[1] !== b[1] ? 'y' : 'z');
  const image = (q: Vec3): Vec2 =>
    projectLinear(toViewer(q, [0, 0, 0], o.yaw * DEG, o.pitch * DEG), o.d) as Vec2;
  const out: CameraLineInput[] = [];
  for (const [i, j] of green.edges) {
    const a = green.corners[i]!;
    const b = green.corners[j]!;
    const seen = clipped(image(a), image(b));
    if (!seen) continue;
    const [pa, pb] = seen;
    const points = Array.from({ length: o.n }, (_, k): [number, number] => {
      const t = k / (o.n - 1);
      const p: Vec2 = [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])];
      const [u, v] = distortPoint(p, o.k1);
      const e = o.noise ?? 0;
      return [u + e * rand(), v + e * rand()];
    });
    out.push({ dir: dirOf(a, b), points });
  }
  return out;
}

/** A viewer, its lens, and the 1-pixel noise of a hand on a photo 2,000 px wide. */
export interface SyntheticPhoto {
  readonly yaw: number;
  readonly pitch: number;
  /** In half-widths of the photo (its frame is |u| ≤ 1, |v| ≤ 0.75). */
  readonly d: number;
  readonly k1: number;
  readonly lines: CameraLineInput[];
}

/**
 * A photo of a cube standing square to the scene's axes in front of the camera, 2,000 × 1,500
 * px, through a lens of k₁ about the centre: `n` points along what the frame shows of each of
 * its twelve edges (inside the frame and inside a barrel lens's fold), each moved by a normal
 * deviate of `noise` (0.001: one pixel).
 */
export function syntheticPhoto(o: {
  yaw: number;
  pitch: number;
  d: number;
  k1: number;
  n: number;
  noise: number;
  seed: number;
}): SyntheticPhoto {
  const rand = normal(o.seed);
  const ahead = directionFromViewer([0.15, -0.1, 1], o.yaw * DEG, o.pitch * DEG);
  const centre: Vec3 = [5 * ahead[0], 5 * ahead[1], 5 * ahead[2]];
  const s = 1.6;
  const corner = (i: number): Vec3 => [
    centre[0] + (i & 1 ? s : -s),
    centre[1] + (i & 2 ? s : -s),
    centre[2] + (i & 4 ? s : -s),
  ];
  const image = (q: Vec3): Vec2 | null =>
    projectLinear(toViewer(q, [0, 0, 0], o.yaw * DEG, o.pitch * DEG), o.d);
  const fold = o.k1 < 0 ? 0.95 / Math.sqrt(-3 * o.k1) : Infinity;
  const inside = (p: Vec2): boolean => Math.abs(p[0]) <= 0.98 && Math.abs(p[1]) <= 0.73;
  const lines: CameraLineInput[] = [];
  for (let i = 0; i < 8; i++)
    for (const bit of [1, 2, 4]) {
      if (i & bit) continue;
      const a = corner(i);
      const b = corner(i | bit);
      // What the frame shows of the edge, sampled finely, then n points spread over it.
      const seen: Vec2[] = [];
      for (let k = 0; k <= 400; k++) {
        const t = k / 400;
        const p = image([
          a[0] + t * (b[0] - a[0]),
          a[1] + t * (b[1] - a[1]),
          a[2] + t * (b[2] - a[2]),
        ]);
        if (!p || Math.hypot(p[0], p[1]) >= fold) continue;
        const q = distortPoint(p, o.k1);
        if (inside(q)) seen.push(q);
      }
      if (seen.length < 40) continue;
      const points = Array.from({ length: o.n }, (_, k): [number, number] => {
        const q = seen[Math.round((k * (seen.length - 1)) / (o.n - 1))]!;
        return [q[0] + o.noise * rand(), q[1] + o.noise * rand()];
      });
      lines.push({ dir: bit === 1 ? 'x' : bit === 2 ? 'y' : 'z', points });
    }
  return { yaw: o.yaw, pitch: o.pitch, d: o.d, k1: o.k1, lines };
}

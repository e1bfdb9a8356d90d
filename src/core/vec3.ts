/**
 * Vectors of three components. Exported checked functions validate their arguments; the
 * `unchecked` helpers at the bottom are for the core's own inner loops.
 */
import type { Vec3 } from './types';
import { checkNonZeroVec3, checkVec3 } from './validate';

/** a · b. */
export function dot(a: Vec3, b: Vec3): number {
  checkVec3(a, 'a');
  checkVec3(b, 'b');
  return dot3(a, b);
}

/** a × b (right-handed); finite whenever the answer is (inputs near the top of the range are scaled first). */
export function cross(a: Vec3, b: Vec3): Vec3 {
  checkVec3(a, 'a');
  checkVec3(b, 'b');
  // Scaled so that no product or difference overflows on the way to a finite answer.
  const sa = Math.max(Math.abs(a[0]), Math.abs(a[1]), Math.abs(a[2]));
  const sb = Math.max(Math.abs(b[0]), Math.abs(b[1]), Math.abs(b[2]));
  if (sa > 1e150 || sb > 1e150) {
    const u: Vec3 = [a[0] / sa, a[1] / sa, a[2] / sa];
    const w: Vec3 = [b[0] / sb, b[1] / sb, b[2] / sb];
    return cross3(u, w).map((x) => x * sa * sb) as unknown as Vec3;
  }
  return cross3(a, b);
}

/** v / |v|. A zero vector is a RangeError. */
export function normalize(v: Vec3): Vec3 {
  checkNonZeroVec3(v, 'v');
  return unit3(v);
}

/** |v|, without overflow for large components. */
export function length(v: Vec3): number {
  checkVec3(v, 'v');
  return Math.hypot(v[0], v[1], v[2]);
}

// --- unchecked helpers for the core's own use -------------------------------------------

export function dot3(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross3(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function length3(v: Vec3): number {
  return Math.hypot(v[0], v[1], v[2]);
}

/** v / |v|; the caller guarantees v ≠ 0. */
export function unit3(v: Vec3): Vec3 {
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
}

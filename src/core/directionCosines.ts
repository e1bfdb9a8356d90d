/**
 * §3.2.1, point 3, and Eq 10–12: completing a matrix of direction cosines from three of its
 * entries, "like a sudoku".
 */
import type { Mat3 } from './types';
import { checkFinite } from './validate';
import { cross3 } from './vec3';

/**
 * Every proper rotation matrix whose entries c11, c31 and c33 (row, column, counting from 1)
 * have the given values — the article's example fixes u's angle to x, and w's angles to x and
 * z (Eq 10). Row 3 is (c31, ±√(1 − c31² − c33²), c33); row 1 is (c11, f, g) with f, g from
 * |row 1| = 1 and row 1 ⊥ row 3; row 2 = row 3 × row 1 (which makes det = +1). So there are up
 * to four: Eq 11 and Eq 12 are two of them. Returns [] when the values admit no rotation
 * (e.g. c11² + c31² > 1). Each must be in [−1, 1]; c31 = ±1 leaves a one-parameter family
 * and is a RangeError.
 */
export function rotationsFromDirectionCosines(c11: number, c31: number, c33: number): Mat3[] {
  for (const [value, name] of [
    [c11, 'c11'],
    [c31, 'c31'],
    [c33, 'c33'],
  ] as const) {
    checkFinite(value, name);
    if (Math.abs(value) > 1) throw new RangeError(`${name} must be in [−1, 1], got ${value}`);
  }
  if (Math.abs(c31) === 1) {
    throw new RangeError('c31 must not be ±1: the other entries are then not determined');
  }
  const m2 = 1 - c31 * c31 - c33 * c33;
  const r2 = 1 - c11 * c11;
  const eps = 1e-12;
  if (m2 < -eps || 1 - c11 * c11 - c31 * c31 < -eps) return [];
  const out: Mat3[] = [];
  const mAbs = Math.sqrt(Math.max(0, m2));
  for (const m of mAbs === 0 ? [0] : [mAbs, -mAbs]) {
    // Row 1 = (c11, f, g): f·m + g·c33 = −c11·c31 and f² + g² = 1 − c11².
    const k = -c11 * c31;
    const n2 = m * m + c33 * c33; // = 1 − c31² > 0
    const along = k / n2;
    const t2 = r2 - (k * k) / n2;
    if (t2 < -eps) continue;
    const t = Math.sqrt(Math.max(0, t2) / n2);
    for (const sign of t === 0 ? [1] : [1, -1]) {
      const f = along * m - sign * t * c33;
      const g = along * c33 + sign * t * m;
      const row1 = [c11, f, g] as const;
      const row3 = [c31, m, c33] as const;
      out.push([row1, cross3(row3, row1), row3]);
    }
  }
  return out;
}

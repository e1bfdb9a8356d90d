/**
 * The projective plane of §1: what a change of view keeps. Points are homogeneous `[x, y, w]`
 * (w = 0: a point at infinity, the direction a vanishing point stands for); lines are
 * `[a, b, c]`, the points with a·x + b·y + c·w = 0. Joining two points and meeting two lines
 * are both the cross product, which is why every statement here has a dual (pole and polar).
 * Results are scaled to unit length, so that a point at infinity is as finite as any other.
 */
import type { ConicCoefficients } from './circleEstimate';
import type { ConicKind } from './conic';
import type { Vec2, Vec3 } from './types';
import { checkNonZeroVec3, checkPoint, checkTuple } from './validate';
import { cross3, dot3, length3, unit3 } from './vec3';

/** Below this, two unit points (or lines) are one: their join (or meet) is undefined. */
const SAME = 1e-12;

/** The homogeneous point of a point of the plane: `[u, v, 1]`. */
export function homogeneous(p: Vec2): Vec3 {
  return [p[0], p[1], 1];
}

/** p × q for unit p̂, q̂, scaled to unit length; a RangeError naming `what` when p̂ = ±q̂. */
function crossUnit(p: Vec3, q: Vec3, what: string): Vec3 {
  const c = cross3(unit3(p), unit3(q));
  const n = length3(c);
  if (!(n > SAME)) throw new RangeError(what);
  return [c[0] / n, c[1] / n, c[2] / n];
}

/**
 * The line through two points of the projective plane (§1): p × q, unit length. Either may be
 * at infinity (w = 0): the line through a point and a direction. A zero or non-finite vector
 * is a RangeError naming it; so is the same point twice (within 1e-12 once both are unit).
 */
export function join(p: Vec3, q: Vec3): Vec3 {
  checkNonZeroVec3(p, 'p');
  checkNonZeroVec3(q, 'q');
  return crossUnit(p, q, 'p and q are the same point: no one line joins them');
}

/**
 * The point where two lines meet: l × m, unit length; at infinity (w = 0) for parallel lines,
 * as parallel edges meet at their vanishing point (Eq 3–4). A zero or non-finite vector is a
 * RangeError naming it; so is the same line twice (within 1e-12 once both are unit).
 */
export function meet(l: Vec3, m: Vec3): Vec3 {
  checkNonZeroVec3(l, 'l');
  checkNonZeroVec3(m, 'm');
  return crossUnit(l, m, 'l and m are the same line: they meet everywhere');
}

/** |det[p̂; q̂; r̂]| of three unit vectors, unchecked. */
export function incidenceOf(p: Vec3, q: Vec3, r: Vec3): number {
  return Math.min(1, Math.abs(dot3(unit3(p), cross3(unit3(q), unit3(r)))));
}

/**
 * How far three points are from one line (or three lines from one point): |det[p̂; q̂; r̂]|,
 * each scaled to unit length first. 0 exactly when they are collinear (concurrent), at most 1
 * (three orthogonal directions). §1's "three points on the same straight line" is
 * `incidence = 0`, and no central projection (Eq 1) changes that. A zero or non-finite vector
 * is a RangeError naming it.
 */
export function incidence(p: Vec3, q: Vec3, r: Vec3): number {
  checkNonZeroVec3(p, 'p');
  checkNonZeroVec3(q, 'q');
  checkNonZeroVec3(r, 'r');
  return incidenceOf(p, q, r);
}

/** The symmetric matrix of A u² + B uv + C v² + D u + E v + F = 0. */
export function conicMatrix(conic: ConicCoefficients): readonly [Vec3, Vec3, Vec3] {
  const [A, B, C, D, E, F] = conic;
  return [
    [A, B / 2, D / 2],
    [B / 2, C, E / 2],
    [D / 2, E / 2, F],
  ];
}

/** Six finite coefficients, not all zero, scaled so that the largest |coefficient| is 1. */
export function checkConic(value: unknown, name = 'conic'): ConicCoefficients {
  const c = checkTuple(value, 6, name);
  const big = Math.max(...c.map(Math.abs));
  if (!(big > 0)) throw new RangeError(`${name}: six zero coefficients are no conic`);
  return c.map((x) => x / big) as unknown as ConicCoefficients;
}

/** M·p for the conic matrix M. */
function conicTimes(conic: ConicCoefficients, p: Vec3): Vec3 {
  const m = conicMatrix(conic);
  return [dot3(m[0], p), dot3(m[1], p), dot3(m[2], p)];
}

/**
 * The polar line of p with respect to a conic: M·p, unit length, for the conic matrix
 * M = [[A, B/2, D/2], [B/2, C, E/2], [D/2, E/2, F]] of `[A, B, C, D, E, F]`. When p is on the
 * conic it is the tangent there; Brianchon's theorem is Pascal's read through this map (§1,
 * Fig 4). Coefficients that are not six finite numbers (or all zero), or a zero p, are a
 * RangeError; so is p at the singular point of a degenerate conic (M·p = 0: no polar).
 */
export function polar(conic: ConicCoefficients, p: Vec3): Vec3 {
  const c = checkConic(conic);
  checkNonZeroVec3(p, 'p');
  const l = conicTimes(c, unit3(p));
  const n = length3(l);
  if (!(n > SAME)) throw new RangeError('p: it is the conic’s singular point, which has no polar');
  return [l[0] / n, l[1] / n, l[2] / n];
}

/** |pᵀMp| / (|p|²·max|Mᵢⱼ|): how far p is off the conic, relative; 0 on it. */
export function offConic(conic: ConicCoefficients, p: Vec3): number {
  const u = unit3(p);
  return Math.abs(dot3(u, conicTimes(conic, u)));
}

/** det M of a conic's matrix (scaled to max |coefficient| 1 by `checkConic`, a relative measure). */
export function conicDeterminant(c: ConicCoefficients): number {
  const [a, b, d] = conicMatrix(c);
  return dot3(a, cross3(b, d));
}

/**
 * What kind of conic A u² + B uv + C v² + D u + E v + F = 0 is (§1: "essentially the same
 * object"): `degenerate` when its matrix's determinant is 0 (relative 1e-12: a pair of lines or
 * a point), else by B² − 4AC: `ellipse` (< 0), `parabola` (0, relative 1e-9), `hyperbola` (> 0).
 * The image of a circle is an ellipse exactly when the circle lies wholly in front of the eye's
 * plane, a parabola when it touches that plane and a hyperbola when it crosses it (note 13).
 * The kind is the matrix's: an ellipse with no real points (u² + v² + 1 = 0) is an `ellipse`.
 * Coefficients that are not six finite numbers, or all zero, are a RangeError.
 */
export function conicKindOf(conic: ConicCoefficients): ConicKind {
  const c = checkConic(conic);
  if (Math.abs(conicDeterminant(c)) <= 1e-12) return 'degenerate';
  const [A, B, C] = c;
  const disc = B * B - 4 * A * C;
  if (Math.abs(disc) <= 1e-9) return 'parabola';
  return disc < 0 ? 'ellipse' : 'hyperbola';
}

/**
 * The cross-ratio (A, B; C, D) = (AC · BD) / (BC · AD) of four points on one line, the lengths
 * signed along it (§1: the number a change of view keeps). Any central projection (Eq 1) of
 * the four leaves it unchanged, though it changes every length and every ratio of two lengths.
 * Points that are not on one line (the incidence of any three of their homogeneous forms above
 * 1e-9, or a point off the line of the farthest two by more than 1e-9 of their distance), or two
 * equal points, are a RangeError.
 */
export function crossRatio(a: Vec2, b: Vec2, c: Vec2, d: Vec2): number {
  const ps = [a, b, c, d].map((p, i) => checkPoint(p, 'abcd'[i]!));
  for (let i = 0; i < 4; i++)
    for (let j = i + 1; j < 4; j++)
      if (ps[i]![0] === ps[j]![0] && ps[i]![1] === ps[j]![1])
        throw new RangeError(`${'abcd'[i]} and ${'abcd'[j]} are the same point`);
  // The line's direction from the farthest pair, and each point's signed place along it.
  let far: [Vec2, Vec2] = [ps[0]!, ps[1]!];
  let best = -1;
  for (let i = 0; i < 4; i++)
    for (let j = i + 1; j < 4; j++) {
      const dist = Math.hypot(ps[j]![0] - ps[i]![0], ps[j]![1] - ps[i]![1]);
      if (dist > best) [best, far] = [dist, [ps[i]!, ps[j]!]];
    }
  const h = ps.map(homogeneous);
  const worst = Math.max(
    incidenceOf(h[0]!, h[1]!, h[2]!),
    incidenceOf(h[0]!, h[1]!, h[3]!),
    incidenceOf(h[0]!, h[2]!, h[3]!),
    incidenceOf(h[1]!, h[2]!, h[3]!),
  );
  const dir: Vec2 = [(far[1][0] - far[0][0]) / best, (far[1][1] - far[0][1]) / best];
  const off =
    Math.max(
      ...ps.map((p) => Math.abs((p[0] - far[0][0]) * dir[1] - (p[1] - far[0][1]) * dir[0])),
    ) / best;
  if (worst > 1e-9 || off > 1e-9) throw new RangeError('a, b, c, d must lie on one line');
  const [sa, sb, sc, sd] = ps.map(
    (p) => (p[0] - far[0][0]) * dir[0] + (p[1] - far[0][1]) * dir[1],
  ) as [number, number, number, number];
  return ((sc - sa) * (sd - sb)) / ((sc - sb) * (sd - sa));
}

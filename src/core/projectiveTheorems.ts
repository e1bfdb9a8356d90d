/**
 * Fig 4's theorems, and Desargues's, as numbers: each returns the points the theorem speaks of
 * and a residual, the incidence (`incidence`) that the theorem says is 0. None of them uses a
 * length or an angle, so a change of view (Eq 1) keeps every one of them true.
 */
import type { ConicCoefficients } from './circleEstimate';
import type { Vec2, Vec3 } from './types';
import {
  checkConic,
  conicDeterminant,
  homogeneous,
  incidenceOf,
  offConic,
  polar,
} from './projective';
import { checkPoint } from './validate';
import { cross3, length3, unit3 } from './vec3';

/** Below this, two unit points (or lines) are one. */
const SAME = 1e-12;
/** Below this incidence, three of a figure's points count as on one line. */
const COLLINEAR = 1e-10;

/** p × q of unit p̂, q̂, unit length, or null when p̂ = ±q̂. */
function crossOrNull(p: Vec3, q: Vec3): Vec3 | null {
  const c = cross3(unit3(p), unit3(q));
  const n = length3(c);
  return n > SAME ? [c[0] / n, c[1] / n, c[2] / n] : null;
}

/** p × q, or a RangeError with `message`. */
function crossOr(p: Vec3, q: Vec3, message: string): Vec3 {
  const c = crossOrNull(p, q);
  if (!c) throw new RangeError(message);
  return c;
}

/** The points of `value`, `count` of them, no two equal; a RangeError naming `name`. */
function checkPoints(value: unknown, count: number, name: string): Vec3[] {
  if (!Array.isArray(value) || value.length !== count)
    throw new RangeError(`${name} must be ${count} points [u, v]`);
  const ps = value.map((p, i) => homogeneous(checkPoint(p, `${name}[${i}]`)));
  for (let i = 0; i < count; i++)
    for (let j = i + 1; j < count; j++)
      if (!crossOrNull(ps[i]!, ps[j]!))
        throw new RangeError(`${name}: points ${i} and ${j} are the same point`);
  return ps;
}

export interface PascalResult {
  /** AB∩DE, BC∩EF, CD∩FA: Fig 4's three points of intersection (unit, homogeneous). */
  readonly points: readonly [Vec3, Vec3, Vec3];
  /** The Pascal line: the join of the first two points (of the two farthest apart, should they coincide). */
  readonly line: Vec3;
  /** The incidence of the three points: 0 for six points of one conic. */
  readonly residual: number;
}

/**
 * Pascal's theorem (§1, Fig 4): for six points A…F of one conic, taken in the hexagon's order,
 * the meets of opposite sides AB∩DE, BC∩EF and CD∩FA lie on one line. Fig 4's caption takes A,
 * B, C on one arc and D, E, F on the other. Any meet may be at infinity (opposite sides
 * parallel: w = 0). `residual` is their incidence, 0 to rounding whatever conic the points are
 * on, and whatever view they are seen from. Not six points, two equal, or three of them on
 * one line (incidence below 1e-10, so no conic but a pair of lines passes through them) is a
 * RangeError naming `hexagon`.
 */
export function pascalLine(hexagon: readonly Vec2[]): PascalResult {
  const h = checkPoints(hexagon, 6, 'hexagon');
  for (let i = 0; i < 6; i++)
    for (let j = i + 1; j < 6; j++)
      for (let k = j + 1; k < 6; k++)
        if (incidenceOf(h[i]!, h[j]!, h[k]!) < COLLINEAR)
          throw new RangeError(`hexagon: points ${i}, ${j} and ${k} are on one line`);
  const side = (i: number): Vec3 => crossOr(h[i]!, h[(i + 1) % 6]!, 'hexagon: a side has no line');
  const points: [Vec3, Vec3, Vec3] = [0, 1, 2].map((i) =>
    crossOr(side(i), side(i + 3), 'hexagon: two opposite sides are one line'),
  ) as [Vec3, Vec3, Vec3];
  const line =
    crossOrNull(points[0], points[1]) ??
    crossOrNull(points[0], points[2]) ??
    crossOrNull(points[1], points[2]) ??
    // All three points are one: any line through it will do; this one is through it and the origin.
    crossOr(points[0], [0, 0, 1], 'hexagon: its three points are one, at the origin');
  return { points, line, residual: incidenceOf(...points) };
}

export interface BrianchonResult {
  /** vertices[i] = tangent i ∩ tangent i+1 (mod 6): the circumscribed hexagon's corners. */
  readonly vertices: readonly Vec3[];
  /** The meet of the diagonals vertices 0–3 and 1–4. */
  readonly point: Vec3;
  /** The incidence of the three diagonals 0–3, 1–4, 2–5: 0 by Brianchon's theorem. */
  readonly residual: number;
}

/**
 * Brianchon's theorem (§1, Fig 4), Pascal's dual: the hexagon whose six sides touch a conic at
 * `touching` (in order) has three diagonals through one point. Each side is the tangent
 * (`polar`) at its touching point; pole and polar turn Pascal's points on a line into these
 * lines through a point. Any vertex may be at infinity. A conic that is not six finite numbers,
 * or a degenerate one, is a RangeError naming `conic`; not six points, two equal, or a point off
 * the conic by more than 1e-9 (relative) is a RangeError naming `touching`.
 */
export function brianchonPoint(
  conic: ConicCoefficients,
  touching: readonly Vec2[],
): BrianchonResult {
  const c = checkConic(conic);
  if (Math.abs(conicDeterminant(c)) <= 1e-12)
    throw new RangeError('conic: a degenerate conic (lines or a point) has no tangent hexagon');
  const t = checkPoints(touching, 6, 'touching');
  t.forEach((p, i) => {
    if (offConic(c, p) > 1e-9) throw new RangeError(`touching[${i}] is not on the conic`);
  });
  const tangents = t.map((p) => polar(c, p));
  const vertices = tangents.map((l, i) =>
    crossOr(l, tangents[(i + 1) % 6]!, 'touching: two sides are one tangent'),
  );
  const diagonal = (i: number): Vec3 =>
    crossOr(vertices[i]!, vertices[i + 3]!, 'touching: a diagonal’s ends are one point');
  const diagonals = [diagonal(0), diagonal(1), diagonal(2)] as const;
  const point = crossOr(diagonals[0], diagonals[1], 'touching: two diagonals are one line');
  return { vertices, point, residual: incidenceOf(...diagonals) };
}

export interface DesarguesResult {
  /** AA′ ∩ BB′: the centre of perspective, when there is one. */
  readonly centre: Vec3;
  /** The incidence of the lines AA′, BB′, CC′: 0 when the triangles are in perspective from a point. */
  readonly centreResidual: number;
  /** AB∩A′B′, BC∩B′C′, CA∩C′A′. */
  readonly axis: readonly [Vec3, Vec3, Vec3];
  /** Their incidence: 0 when the triangles are in perspective from a line. */
  readonly axisResidual: number;
}

/**
 * Desargues's theorem (§1): two triangles ABC and A′B′C′ are in perspective from a point (AA′,
 * BB′, CC′ through one centre) exactly when they are in perspective from a line (the meets of
 * corresponding sides on one axis). So `centreResidual` is 0 exactly when `axisResidual` is.
 * A triangle whose corners are on one line, a corner equal to its partner (A = A′), or a side
 * equal to its partner (AB the line A′B′), is a RangeError naming `first` or `second`.
 */
export function desargues(
  first: readonly [Vec2, Vec2, Vec2],
  second: readonly [Vec2, Vec2, Vec2],
): DesarguesResult {
  const p = checkPoints(first, 3, 'first');
  const q = checkPoints(second, 3, 'second');
  if (incidenceOf(p[0]!, p[1]!, p[2]!) < COLLINEAR)
    throw new RangeError('first: its corners are on one line');
  if (incidenceOf(q[0]!, q[1]!, q[2]!) < COLLINEAR)
    throw new RangeError('second: its corners are on one line');
  const rays = [0, 1, 2].map((i) =>
    crossOr(p[i]!, q[i]!, `second: corner ${i} is the same point as first’s`),
  ) as [Vec3, Vec3, Vec3];
  const axis = [0, 1, 2].map((i) => {
    const j = (i + 1) % 3;
    const s = crossOr(p[i]!, p[j]!, 'first: a side has no line');
    const s2 = crossOr(q[i]!, q[j]!, 'second: a side has no line');
    return crossOr(s, s2, `second: side ${i}${j} is the same line as first’s`);
  }) as [Vec3, Vec3, Vec3];
  // AA′ and BB′ are one line when A, A′, B, B′ are collinear: then CC′ meets it.
  const centre =
    crossOrNull(rays[0], rays[1]) ??
    crossOr(rays[0], rays[2], 'first: its corners are on one line');
  return {
    centre,
    centreResidual: incidenceOf(...rays),
    axis,
    axisResidual: incidenceOf(...axis),
  };
}

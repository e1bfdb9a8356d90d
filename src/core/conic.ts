/**
 * The image of a circle in any plane (§2.2–2.3, Appendix 1): the rays from the eye through the
 * circle form an elliptical cone, and the picture plane cuts it in a conic.
 */
import type { Vec2, Vec3 } from './types';
import { checkNonZeroVec3, checkPositive, checkVec3 } from './validate';
import { dot3, unit3 } from './vec3';

export type ConicKind = 'ellipse' | 'parabola' | 'hyperbola' | 'degenerate';

export interface ConicImage {
  /** A u² + B uv + C v² + D u + E v + F = 0, scaled so that the largest |coefficient| is 1. */
  readonly coefficients: readonly [number, number, number, number, number, number];
  /** An ellipse when the whole circle is in front of the eye; otherwise it crosses the eye's plane. */
  readonly kind: ConicKind;
  /** For an ellipse: its centre, semi-axes (major first) and the angle of its major axis from +u (radians, in (−π/2, π/2]). */
  readonly ellipse: {
    readonly centre: Vec2;
    readonly semiAxes: Vec2;
    readonly angle: number;
  } | null;
}

/**
 * The conic that the circle of radius r centred at c in the plane with normal n projects to
 * on the picture plane z = d (viewer frame). A point P = (u, v, d) is on the cone of rays when
 * the ray through P meets the circle's plane at distance r from c:
 *   (n·c)²|P|² − 2(n·c)(n·P)(c·P) + (|c|² − r²)(n·P)² = 0.
 * For the horizontal circle of §2.2 this is `circleImage`'s ellipse; for a circle turned or
 * displaced sideways the ellipse turns (Fig 10, 11). A zero normal is a RangeError; so is a
 * circle whose plane passes through the eye (n·c = 0: it is seen edge-on, as a segment).
 */
export function conicImage(centre: Vec3, normal: Vec3, r: number, d = 1): ConicImage {
  checkVec3(centre, 'centre');
  checkNonZeroVec3(normal, 'normal');
  checkPositive(r, 'r');
  checkPositive(d, 'd');
  const n = unit3(normal);
  const c = centre;
  const nc = dot3(n, c);
  if (Math.abs(nc) < 1e-12 * Math.max(1, Math.hypot(...c))) {
    throw new RangeError(
      'normal: the circle’s plane passes through the eye, so it is seen edge-on',
    );
  }
  const k = dot3(c, c) - r * r;
  // M = (n·c)² I − (n·c)(n cᵀ + c nᵀ) + k n nᵀ
  const m = (i: number, j: number): number =>
    (i === j ? nc * nc : 0) - nc * (n[i]! * c[j]! + c[i]! * n[j]!) + k * n[i]! * n[j]!;
  let coef: [number, number, number, number, number, number] = [
    m(0, 0),
    2 * m(0, 1),
    m(1, 1),
    2 * d * m(0, 2),
    2 * d * m(1, 2),
    d * d * m(2, 2),
  ];
  const big = Math.max(...coef.map(Math.abs));
  coef = coef.map((x) => x / big) as typeof coef;
  return { coefficients: coef, ...ellipseOfConic(coef) };
}

/**
 * What kind of conic A u² + B uv + C v² + D u + E v + F = 0 is, and for an ellipse its centre,
 * semi-axes (major first) and the angle of its major axis from +u (radians, in (−π/2, π/2]).
 * The coefficients are used as given (no validation: `conicImage` and `conicThroughPoints`
 * check theirs); an "ellipse" with no real points is `degenerate`.
 */
export function ellipseOfConic(
  coef: readonly [number, number, number, number, number, number],
): Omit<ConicImage, 'coefficients'> {
  const [A, B, C, D, E, F] = coef;
  const disc = B * B - 4 * A * C;
  const kind: ConicKind = Math.abs(disc) < 1e-14 ? 'parabola' : disc < 0 ? 'ellipse' : 'hyperbola';
  if (kind !== 'ellipse') return { kind, ellipse: null };
  // Centre: the gradient vanishes.
  const det = 4 * A * C - B * B;
  const u0 = (B * E - 2 * C * D) / det;
  const v0 = (B * D - 2 * A * E) / det;
  const f0 = A * u0 * u0 + B * u0 * v0 + C * v0 * v0 + D * u0 + E * v0 + F;
  // Principal axes of [[A, B/2], [B/2, C]].
  const mean = (A + C) / 2;
  const diff = Math.hypot((A - C) / 2, B / 2);
  const l1 = mean - diff; // smaller eigenvalue: the major axis
  const l2 = mean + diff;
  if (!(-f0 / l1 > 0 && -f0 / l2 > 0)) return { kind: 'degenerate', ellipse: null };
  const major = Math.sqrt(-f0 / l1);
  const minor = Math.sqrt(-f0 / l2);
  let angle = 0.5 * Math.atan2(B, A - C) + Math.PI / 2; // direction of the smaller eigenvalue
  if (angle > Math.PI / 2) angle -= Math.PI;
  if (angle <= -Math.PI / 2) angle += Math.PI;
  if (diff < 1e-15) angle = 0; // a circle: any direction
  return { kind, ellipse: { centre: [u0, v0], semiAxes: [major, minor], angle } };
}

/**
 * Wootton's rule (§2.3): the angle between the major axis of a wheel's image and the image of
 * its axle, in radians in [0, π/2]. The wheel is the circle of radius r centred at `centre`
 * with its axle along `axle`. It is exactly π/2 for a wheel at the centre of the picture, and
 * drifts as the wheel moves to the side (Fig 13). Throws where `conicImage` does, or when
 * the image is not an ellipse.
 */
export function axleAngle(centre: Vec3, axle: Vec3, r: number, d = 1): number {
  const img = conicImage(centre, axle, r, d);
  if (!img.ellipse) throw new RangeError('centre: the wheel is not wholly in front of the eye');
  const n = unit3(axle);
  // The axle's image: through the image of the centre, towards the axle's vanishing point.
  const cu = (centre[0] * d) / centre[2];
  const cv = (centre[1] * d) / centre[2];
  const far: Vec3 = [centre[0] + n[0] * 1e-3, centre[1] + n[1] * 1e-3, centre[2] + n[2] * 1e-3];
  const du = (far[0] * d) / far[2] - cu;
  const dv = (far[1] * d) / far[2] - cv;
  const a = Math.atan2(dv, du);
  let diff = Math.abs(a - img.ellipse.angle) % Math.PI;
  if (diff > Math.PI / 2) diff = Math.PI - diff;
  return diff;
}

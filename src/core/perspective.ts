/**
 * Linear perspective (§2) in the article's viewer frame: the eye at the origin, x to the
 * right, y up, z forward along the line of sight (a left-handed frame, Fig 5), and the
 * picture plane at z = d.
 */
import type { Radians, Vec3 } from './types';
import { checkFinite, checkNonZeroVec3, checkPositive, checkVec3 } from './validate';

/**
 * Eq 1: the image (u, v) = (x·d/z, y·d/z) of the point p on the picture plane at distance d.
 * Returns null when p is at or behind the eye (z ≤ 0): it has no image. The article states
 * Eq 1 for z > d; points between the eye and the plane (0 < z < d) project by the same rule.
 * d must be > 0.
 */
export function projectLinear(p: Vec3, d = 1): [number, number] | null {
  checkVec3(p, 'p');
  checkPositive(d, 'd');
  if (p[2] <= 0) return null;
  return [(p[0] * d) / p[2], (p[1] * d) / p[2]];
}

/**
 * Eq 3: the vanishing point (d·bx/bz, d·by/bz) of every line with direction b. Null when
 * bz = 0: lines parallel to the picture plane have no finite vanishing point. A zero-length
 * direction is a RangeError. Opposite directions share one vanishing point.
 */
export function vanishingPoint(direction: Vec3, d = 1): [number, number] | null {
  checkNonZeroVec3(direction, 'direction');
  checkPositive(d, 'd');
  if (direction[2] === 0) return null;
  return [(direction[0] * d) / direction[2], (direction[1] * d) / direction[2]];
}

/**
 * Eq 5, corrected: the point p of the scene in the frame of a viewer lowered by h and looking
 * up by theta, x unchanged and
 *   y → (y + h)·cos θ − z·sin θ,   z → (y + h)·sin θ + z·cos θ.
 * The article prints the opposite signs on the z·sin θ and z·cos θ terms; its own worked
 * example (W3: (1.866, −1, 4.5) → (1.866, −0.518, 4.90)) and third vanishing point (0, √3)
 * need the signs used here (notes, item 1).
 */
export function lookUp(p: Vec3, h: number, theta: Radians): Vec3 {
  checkVec3(p, 'p');
  checkFinite(h, 'h');
  checkFinite(theta, 'theta');
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const y = p[1] + h;
  return [p[0], y * c - p[2] * s, y * s + p[2] * c];
}

/** The ellipse u²/a² + (v − c)²/b² = 1 that a horizontal circle projects to (§2.2). */
export interface CircleImage {
  /** Semi-axis along u (horizontal). */
  readonly a: number;
  /** Semi-axis along v (vertical); 0 when the circle is at eye level (seen edge-on). */
  readonly b: number;
  /** The v coordinate of the ellipse's centre E. */
  readonly c: number;
  /** y0·d/z0 − c: the image of the circle's centre C lies this far from E (along v). */
  readonly delta: number;
}

/**
 * §2.2 (Fig 8): the horizontal circle of radius r centred at (0, y0, z0) projects to the
 * ellipse u²/a² + (v − c)²/b² = 1 with
 *   a = r·d/√(z0² − r²),  b = r·|y0|·d/(z0² − r²),  c = y0·z0·d/(z0² − r²),
 * and the image of the centre lies delta = y0·d/z0 − c = −r²·y0·d/(z0(z0² − r²)) from E.
 * Needs r > 0 and z0 > r (the whole circle in front of the eye), else RangeError.
 */
export function circleImage(r: number, y0: number, z0: number, d = 1): CircleImage {
  checkPositive(r, 'r');
  checkFinite(y0, 'y0');
  checkFinite(z0, 'z0');
  checkPositive(d, 'd');
  if (!(z0 > r)) throw new RangeError(`z0 must be greater than r (${r}), got ${z0}`);
  // z0² − r² as (z0 − r)(z0 + r): no cancellation when z0 is close to r.
  const k = (z0 - r) * (z0 + r);
  const c = (y0 * z0 * d) / k;
  return {
    a: (r * d) / Math.sqrt(k),
    b: (r * Math.abs(y0) * d) / k,
    c,
    delta: (-r * r * y0 * d) / (z0 * k),
  };
}

/**
 * Appendix 1: the semi-angle α of the elliptical cone of rays from the eye to a horizontal
 * ellipse with semi-axes a (along x) and b (along z) centred at (0, y0, z0), in the x
 * direction: tan α = a/√(z0² − b²). For a circle (a = b = r) it is r/√(z0² − r²), the
 * semi-axis of §2.2 at d = 1. Needs a, b > 0 and z0 > b.
 */
export function coneHalfAngle(a: number, b: number, z0: number): Radians {
  checkPositive(a, 'a');
  checkPositive(b, 'b');
  checkFinite(z0, 'z0');
  if (!(z0 > b)) throw new RangeError(`z0 must be greater than b (${b}), got ${z0}`);
  return Math.atan2(a, Math.sqrt((z0 - b) * (z0 + b)));
}

/** The elliptical cone of Appendix 1: its semi-angles and its axis. */
export interface EllipticalCone {
  /** tan α = a/√(z0² − b²): the semi-angle across (in x). */
  readonly tanAlpha: number;
  /** The rays to the farthest and nearest points, from the line of sight: tan β₁ = y0/(z0 + b), tan β₂ = y0/(z0 − b). */
  readonly beta1: Radians;
  readonly beta2: Radians;
  /** A1.2: tan β₀ of the cone's axis, (β₁ + β₂)/2, from the half-angle tangents. */
  readonly tanAxis: number;
  /** A1.3: tan of the semi-angle (β₂ − β₁)/2 in the vertical plane. */
  readonly tanSemi: number;
}

/**
 * Appendix 1's cone of rays from the eye to a flat ellipse with semi-axes a (along x) and b
 * (along z) centred at (0, y0, z0): tan α, the angles β₁, β₂ of the rays to its farthest and
 * nearest points, and through tan(u/2) = (√(1 + tan²u) − 1)/tan u, A1.2 (tan β₀) and A1.3
 * (tan β_semi). Needs a, b > 0, z0 > b and y0 finite; y0 = 0 (the ellipse at eye level, seen
 * edge-on) gives β₁ = β₂ = 0.
 */
export function ellipticalCone(a: number, b: number, y0: number, z0: number): EllipticalCone {
  const tanAlpha = Math.tan(coneHalfAngle(a, b, z0));
  checkFinite(y0, 'y0');
  const t1 = y0 / (z0 + b);
  const t2 = y0 / (z0 - b);
  // tan(u/2) from tan u, in the form that keeps its precision for small u.
  const half = (t: number): number => t / (1 + Math.sqrt(1 + t * t));
  const h1 = half(t1);
  const h2 = half(t2);
  return {
    tanAlpha,
    beta1: Math.atan(t1),
    beta2: Math.atan(t2),
    tanAxis: (h2 + h1) / (1 - h1 * h2),
    tanSemi: (h2 - h1) / (1 + h1 * h2),
  };
}

/**
 * A photo's lens (§1's barrel and pincushion distortion): the one-coefficient radial model. A
 * point that a pinhole camera would put at distance ρ from the principal point appears at
 * ρ·(1 + k₁ρ²), along the same ray from the principal point (k₁ < 0: barrel, k₁ > 0:
 * pincushion), all in picture units. The plumb-line method finds k₁ from edges that are straight
 * in the scene: the k₁ for which their points, corrected, lie best on straight lines.
 */
import type { Vec2 } from './types';
import { checkFinite } from './validate';

function checkVec2(p: unknown, name: string): Vec2 {
  if (!Array.isArray(p) || p.length !== 2)
    throw new RangeError(`${name} must be a point [u, v], got ${String(p)}`);
  checkFinite(p[0], `${name}[0]`);
  checkFinite(p[1], `${name}[1]`);
  return p as unknown as Vec2;
}

/** The checked arguments of the two maps, as p's offset from the principal point. */
function fromPrincipal(p: Vec2, k1: number, principal: Vec2): [du: number, dv: number] {
  checkVec2(p, 'point');
  checkFinite(k1, 'k1');
  checkVec2(principal, 'principal');
  return [p[0] - principal[0], p[1] - principal[1]];
}

/**
 * Where the pinhole image point `p` appears through a lens with radial coefficient `k1`:
 * principal + (p − principal)·(1 + k1·ρ²), ρ = |p − principal|. Non-finite input is a
 * RangeError. (A barrel lens folds back beyond ρ = 1/√(−3k1): points past the fold are mapped
 * all the same, inwards; `undistortPoint` refuses their images.)
 */
export function distortPoint(p: Vec2, k1: number, principal: Vec2 = [0, 0]): Vec2 {
  const [du, dv] = fromPrincipal(p, k1, principal);
  const s = 1 + k1 * (du * du + dv * dv);
  return [principal[0] + du * s, principal[1] + dv * s];
}

/**
 * The pinhole radius ρ_u whose image through the lens is at radius `rho`: the root of
 * ρ_u(1 + k1·ρ_u²) = ρ nearest ρ (the one inside the fold for a barrel lens), to full precision;
 * null where none exists (k1 < 0 and ρ beyond (2/3)/√(−3k1), the image of the fold).
 */
export function undistortRadius(rho: number, k1: number): number | null {
  // A correction below double precision (tiny k1 or ρ): none.
  if (rho === 0 || Math.abs(k1) * rho * rho < 1e-17) return rho;
  const f = (r: number): number => r * (1 + k1 * r * r) - rho;
  // The root lies between ρ and the fold (barrel) or between 0 and ρ (pincushion).
  let lo: number;
  let hi: number;
  if (k1 < 0) {
    const fold = 1 / Math.sqrt(-3 * k1);
    if (f(fold) < 0) return null;
    lo = rho;
    hi = fold;
  } else {
    lo = 0;
    hi = rho;
  }
  // Newton from the middle, kept inside the bracket (bisection where it would leave it).
  let r = (lo + hi) / 2;
  for (let i = 0; i < 100; i++) {
    const value = f(r);
    if (value === 0) return r;
    if (value < 0) lo = r;
    else hi = r;
    const slope = 1 + 3 * k1 * r * r;
    let next = r - value / slope;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;
    if (Math.abs(next - r) <= 1e-16 * Math.max(1, r)) return next;
    r = next;
  }
  return r;
}

/**
 * The inverse of `distortPoint`: the pinhole image point that the lens shows at `p`. Its radius
 * is the root of ρ_u(1 + k1·ρ_u²) = ρ nearest ρ (`undistortRadius`). RangeError where none
 * exists (k1 < 0, p beyond the image of the fold at ρ_u = 1/√(−3k1)) or on non-finite input.
 */
export function undistortPoint(p: Vec2, k1: number, principal: Vec2 = [0, 0]): Vec2 {
  const [du, dv] = fromPrincipal(p, k1, principal);
  const rho = Math.hypot(du, dv);
  const ru = undistortRadius(rho, k1);
  if (ru === null)
    throw new RangeError(
      `point: no pinhole point is shown ${rho} from the principal point by a lens with k1 = ${k1} (its fold is at ${(2 / 3 / Math.sqrt(-3 * k1)).toPrecision(4)})`,
    );
  if (rho === 0) return [principal[0], principal[1]];
  const s = ru / rho;
  return [principal[0] + du * s, principal[1] + dv * s];
}

/** The result of the plumb-line fit. */
export interface RadialDistortionFit {
  /** The radial coefficient that makes the edges straightest. */
  readonly k1: number;
  /** The corrected points' root-mean-square perpendicular distance from their lines. */
  readonly rms: number;
  /** One standard deviation of k1, from the points' scatter; Infinity where the edges cannot tell. */
  readonly sigma: number;
}

/**
 * The total-least-squares line through two or more points (not all at one place): through
 * their centroid, along the larger eigenvector of their scatter matrix (a unit direction), with
 * each point's perpendicular distance from it, summed directly (the smaller eigenvalue as a
 * difference of large numbers would lose small distances to rounding far from the origin).
 */
export function fitLine(points: readonly Vec2[]): {
  centre: Vec2;
  direction: Vec2;
  residuals: number[];
} {
  const n = points.length;
  let mu = 0;
  let mv = 0;
  for (const [u, v] of points) {
    mu += u;
    mv += v;
  }
  mu /= n;
  mv /= n;
  let suu = 0;
  let svv = 0;
  let suv = 0;
  for (const [u, v] of points) {
    suu += (u - mu) ** 2;
    svv += (v - mv) ** 2;
    suv += (u - mu) * (v - mv);
  }
  const angle = 0.5 * Math.atan2(2 * suv, suu - svv);
  const du = Math.cos(angle);
  const dv = Math.sin(angle);
  return {
    centre: [mu, mv],
    direction: [du, dv],
    residuals: points.map(([u, v]) => Math.abs(-(u - mu) * dv + (v - mv) * du)),
  };
}

/** The sum of squared perpendicular distances of points from their total-least-squares line. */
function lineResidual(points: readonly Vec2[]): number {
  return fitLine(points).residuals.reduce((sum, r) => sum + r * r, 0);
}

/**
 * The plumb-line method: the k1 for which the undistorted points of each polyline (the images of
 * one straight edge, three or more points each; shorter ones are left out) lie best on straight
 * lines, by least squares of their perpendicular distances; with the rms distance left and the
 * standard deviation of k1 (from the curvature of the sum of squares at its minimum and the
 * scatter left, Infinity where the edges cannot tell k1 apart: fewer points than unknowns, or
 * every edge through the principal point). k1 is sought where every point can be undistorted.
 * Fewer than one polyline of three points, or non-finite points, is a RangeError.
 */
export function fitRadialDistortion(
  polylines: readonly (readonly Vec2[])[],
  principal: Vec2 = [0, 0],
): RadialDistortionFit {
  if (!Array.isArray(polylines)) throw new RangeError('polylines must be an array of polylines');
  checkVec2(principal, 'principal');
  const lines: readonly (readonly Vec2[])[] = polylines.filter(
    (l: readonly Vec2[]) => Array.isArray(l) && l.length >= 3,
  );
  if (lines.length === 0)
    throw new RangeError('polylines: the plumb-line fit needs at least one edge of three points');
  lines.forEach((l, i) => l.forEach((p, j) => checkVec2(p, `polylines[${i}][${j}]`)));
  const count = lines.reduce((n, l) => n + l.length, 0);
  let rhoMax = 0;
  for (const l of lines)
    for (const p of l)
      rhoMax = Math.max(rhoMax, Math.hypot(p[0] - principal[0], p[1] - principal[1]));
  if (!(rhoMax > 0)) return { k1: 0, rms: 0, sigma: Infinity };

  const corrected = (k1: number): Vec2[][] =>
    lines.map((l) =>
      l.map((p) => {
        const du = p[0] - principal[0];
        const dv = p[1] - principal[1];
        const rho = Math.hypot(du, dv);
        const s = rho === 0 ? 1 : undistortRadius(rho, k1)! / rho;
        return [du * s, dv * s] as Vec2;
      }),
    );
  const cost = (k1: number): number => corrected(k1).reduce((sum, l) => sum + lineResidual(l), 0);

  // Where every point can be undistorted: k1 ≥ −4/(27 ρmax²) (the fold's image at ρmax).
  // Scaled by ρmax², the search runs over κ = k1·ρmax² in [−4/27, 1].
  const scale = rhoMax * rhoMax;
  const lo = (-4 / 27) * 0.999;
  const hi = 1;
  const at = (kappa: number): number => cost(kappa / scale);
  const steps = 120;
  let best = 0;
  let bestCost = Infinity;
  let worstCost = 0;
  for (let i = 0; i <= steps; i++) {
    const kappa = lo + ((hi - lo) * i) / steps;
    const c = at(kappa);
    if (c < bestCost) [best, bestCost] = [kappa, c];
    worstCost = Math.max(worstCost, c);
  }
  // Edges that stay straight whatever k1 (through the principal point): only rounding is left.
  const blind = worstCost <= 1e-24 * scale * count;
  // Golden-section search in the cells around the best of the scan.
  const cell = (hi - lo) / steps;
  let a = Math.max(lo, best - cell);
  let b = Math.min(hi, best + cell);
  const g = (Math.sqrt(5) - 1) / 2;
  let x1 = b - g * (b - a);
  let x2 = a + g * (b - a);
  let f1 = at(x1);
  let f2 = at(x2);
  for (let i = 0; i < 200 && b - a > 1e-13; i++) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = at(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = at(x2);
    }
  }
  const kappa = (a + b) / 2;
  const k1 = kappa / scale;
  const residual = at(kappa);
  const rms = Math.sqrt(residual / count);

  // σ² of k1 = s² / (½ S″(k1)), with s² the scatter per degree of freedom left (each line takes
  // two, k1 one).
  const freedom = count - 2 * lines.length - 1;
  const h = 1e-4 * Math.max(1e-3, Math.abs(kappa)) + 1e-5;
  const curvature =
    (at(Math.min(hi, kappa + h)) - 2 * residual + at(Math.max(lo, kappa - h))) / (h * h);
  const sigmaKappa =
    !blind && freedom > 0 && curvature > 0
      ? Math.sqrt(residual / freedom / (curvature / 2))
      : Infinity;
  return { k1, rms, sigma: sigmaKappa / scale };
}

/** The diagonal of a 35 mm film frame (36 × 24 mm), mm. */
export const FILM_35MM_DIAGONAL = Math.hypot(36, 24);

/**
 * The horizontal field of view, in radians, of a photo `width` × `height` (any units) taken at
 * the 35 mm equivalent focal length `focal35` mm (a photo's EXIF FocalLengthIn35mmFilm). The
 * equivalence is by the diagonal, as cameras reckon it: the photo's width spans
 * 43.27·w/√(w² + h²) mm of the film frame, so the view is 2·atan of half that over focal35.
 * Non-positive or non-finite input is a RangeError.
 */
export function fovFrom35mm(focal35: number, width: number, height: number): number {
  for (const [x, name] of [
    [focal35, 'focal35'],
    [width, 'width'],
    [height, 'height'],
  ] as const)
    if (!(x > 0 && Number.isFinite(x))) throw new RangeError(`${name} must be a positive number`);
  const span = (FILM_35MM_DIAGONAL * width) / Math.hypot(width, height);
  return 2 * Math.atan(span / (2 * focal35));
}

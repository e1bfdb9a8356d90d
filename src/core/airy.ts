/**
 * Airy's "balance of errors" projection (§4, Eq 22–26). Angles in radians; the sphere of
 * directions has unit radius, so r(θ) ≈ θ near the centre of the map.
 *
 * Airy's 1861 paper balances the errors over a cap of angular radius β. Its general form is
 *   r(θ) = −2·[ln cos(θ/2)/tan(θ/2) + tan(θ/2)·ln cos(β/2)/tan²(β/2)],
 * and the article's Eq 26, r = tan(θ/2) − 2 ln cos(θ/2)/tan(θ/2), is its limit β → 0
 * (`balanceRadius = 0`). d3-geo-projection's `geoAiryRaw(β)` and PROJ's `+proj=airy +lat_b`
 * implement the general form.
 */
import type { Radians, Vec2, Vec3 } from './types';
import { checkFinite, checkVec3 } from './validate';
import { integrate } from './quadrature';
import { PERTURBATION_AT_ZERO_TOLERANCE } from './tolerance';

/** Options of `airyMisrepresentation`. */
export interface AiryMisrepresentationOptions {
  /** Airy's balance radius β in [0, π), radians; 0 (the default) is Eq 26. */
  readonly balanceRadius?: number;
  /**
   * h(θ), added to r(θ); θ in radians on [0, thetaMax]. Must vanish at 0. Default: none.
   */
  readonly perturbation?: (theta: number) => number;
}

/** The local errors of a radial map r(θ) at θ (Eq 22–23). */
export interface AiryErrors {
  /** δa/a = dr/dθ − 1: the radial scale error. */
  readonly radial: number;
  /** δb/b = r/sin θ − 1: the azimuthal (around the centre) scale error. */
  readonly azimuthal: number;
  /** ε_A = δa/a + δb/b: the error in area (Eq 22). */
  readonly area: number;
  /** ε_D ≈ δa/a − δb/b: the error in shape, "distortion" (Eq 22). */
  readonly shape: number;
  /** Q = (δa/a)² + (δb/b)² = (ε_A² + ε_D²)/2 (Eq 22–23). */
  readonly q: number;
}

/**
 * r(θ) of Airy's projection for θ in [0, π). With `balanceRadius = 0` it is Eq 26; for
 * β in (0, π) Airy's general form (see the module comment). Full double precision for tiny θ
 * (a series below 1e-4, log1p above: no cancellation in ln cos(θ/2)) and up to θ near π,
 * where ln cos(θ/2) is computed as ln sin((π − θ)/2). θ outside [0, π) or β outside [0, π)
 * is a RangeError. r(θ) grows without bound as θ → π.
 */
export function airyRadius(theta: Radians, balanceRadius: Radians = 0): number {
  checkTheta(theta, 'theta');
  return airyRadiusUnchecked(theta, balanceCoefficient(checkBalance(balanceRadius)));
}

/**
 * dr/dθ of `airyRadius`, analytically: 1 + (1 + T²)(L/T² − C) with T = tan(θ/2),
 * L = ln cos(θ/2) and C the balance coefficient. Domain as `airyRadius`.
 */
export function airyRadiusDerivative(theta: Radians, balanceRadius: Radians = 0): number {
  checkTheta(theta, 'theta');
  return airyDerivativeUnchecked(theta, balanceCoefficient(checkBalance(balanceRadius)));
}

/**
 * The smallest θ ≥ 0 with airyRadius(θ, β) = r, for r ≥ 0 (else RangeError). r(θ) increases
 * on all of [0, π) unless β exceeds about 166.5°, where the map folds over; the smallest
 * root is found either way (a scan for the first crossing, then bisection to the last bit); an
 * r within 16 ulps of the fold's top (the largest value r takes there, as doubles) is the top's.
 * For an r beyond what any double θ < π reaches, the largest double below π is returned.
 */
export function airyInverse(r: number, balanceRadius: Radians = 0): Radians {
  checkFinite(r, 'r');
  if (r < 0) throw new RangeError(`r must be ≥ 0, got ${r}`);
  const c = balanceCoefficient(checkBalance(balanceRadius));
  if (r === 0) return 0;
  const f = (t: number): number => airyRadiusUnchecked(t, c) - r;
  const top = Math.PI - 2 * Number.EPSILON; // just below π
  // Where the map folds (balance radius above ~166.47°), r rises to a local maximum and falls
  // back: the smallest root lies below that maximum when r does not exceed it, and a scan for a
  // sign change of r − r(θ) could step over a root within a hair of the maximum. So the
  // maximum is found first (where r′ = 0), and the root bracketed from it.
  const peak = firstMaximum(c, top);
  // Within rounding of the fold's top counts as reaching it: near its maximum r(θ) is flat to
  // about √ε in θ, and the largest double r takes there may lie a few ulps above r(peak).
  if (peak !== null && f(peak) >= -FOLD_TOP_ULPS * Number.EPSILON * r)
    return f(peak) >= 0 ? bisect(f, 0, peak) : peak;
  const from = peak ?? 0;
  // r increases from `from` on (or the map shows no such r): the first sign change is the root.
  const steps = 256;
  let lo = from;
  let hi = top;
  for (let k = 1; k <= steps; k++) {
    const t = from + ((top - from) * k) / steps;
    if (f(t) >= 0) {
      hi = t;
      break;
    }
    lo = t;
  }
  if (f(hi) < 0) return top;
  return bisect(f, lo, hi);
}

/** How close (in units of r's last place) to the fold's top an r counts as reaching it. */
const FOLD_TOP_ULPS = 16;

/** The root of f in [lo, hi] (f(lo) < 0 ≤ f(hi)) by bisection to the last bit. */
function bisect(f: (t: number) => number, lo: number, hi: number): number {
  for (let n = 0; n < 200; n++) {
    const mid = (lo + hi) / 2;
    if (mid <= lo || mid >= hi) break;
    if (f(mid) >= 0) hi = mid;
    else lo = mid;
  }
  return Math.abs(f(lo)) < Math.abs(f(hi)) ? lo : hi;
}

/**
 * The first local maximum of r(θ) on (0, top) for balance coefficient c, or null where r keeps
 * rising (no fold). r′ is sampled finely; a sampled minimum of r′ that stays positive is
 * refined by golden-section search, so that a narrow dip below zero is not missed.
 */
function firstMaximum(c: number, top: number): number | null {
  const dr = (t: number): number => airyDerivativeUnchecked(t, c);
  const n = 2048;
  let prev = dr(top / n);
  for (let k = 2; k <= n; k++) {
    const t = (top * k) / n;
    const now = dr(t);
    if (now <= 0) return bisect((x) => -dr(x), (top * (k - 1)) / n, t);
    const next = k < n ? dr((top * (k + 1)) / n) : Infinity;
    if (now < prev && now <= next) {
      // A local minimum of r′ above zero on the grid: look closer.
      let a = (top * (k - 1)) / n;
      let b = Math.min(top, (top * (k + 1)) / n);
      const g = (Math.sqrt(5) - 1) / 2;
      for (let i = 0; i < 80; i++) {
        const x1 = b - g * (b - a);
        const x2 = a + g * (b - a);
        if (dr(x1) < dr(x2)) b = x2;
        else a = x1;
      }
      const lowest = (a + b) / 2;
      if (dr(lowest) <= 0) return bisect((x) => -dr(x), (top * (k - 1)) / n, lowest);
    }
    prev = now;
  }
  return null;
}

/**
 * Airy's projection of a point p of the viewer's frame (§4): θ is the angle of p from the
 * +z line of sight (atan2, so points beside and behind the eye work), φ its azimuth, and the
 * image is [r(θ)·cos φ, r(θ)·sin φ]. `[0, 0]` on the line of sight; null at the eye and
 * straight behind it (θ = π), where there is no image.
 */
export function projectAiry(p: Vec3, balanceRadius: Radians = 0): [number, number] | null {
  checkVec3(p, 'p');
  const c = balanceCoefficient(checkBalance(balanceRadius));
  const out = projectAiryUnchecked(p, c);
  return out === null ? null : [out[0], out[1]];
}

/**
 * The local errors ε_A, ε_D and Q of Eq 22–23 at θ in (0, π) for Airy's r(θ) (with balance
 * radius β) plus an optional perturbation h. Where `h` is given, `dh` is its derivative.
 */
export function airyErrors(theta: Radians, balanceRadius: Radians = 0, h = 0, dh = 0): AiryErrors {
  checkTheta(theta, 'theta');
  if (theta === 0) throw new RangeError('theta must be greater than 0 (Q is 0/0 at the centre)');
  checkFinite(h, 'h');
  checkFinite(dh, 'dh');
  const c = balanceCoefficient(checkBalance(balanceRadius));
  return errorsAt(theta, airyRadiusUnchecked(theta, c) + h, airyDerivativeUnchecked(theta, c) + dh);
}

/**
 * ∫₀^θmax Q(θ)·sin θ dθ with Q of Eq 23 and r replaced by r + h: the quantity of the article's
 * Table 2 (Eq 24 without its 2π), to better than 1e-9 relative. thetaMax in (0, π), the
 * balance radius in [0, π). h is evaluated only on [0, thetaMax]; its derivative is taken
 * numerically (second order, one-sided within a step of the ends). h must vanish at 0
 * (|h(0)| > 1e-9 is a RangeError: the integral would diverge there) and return finite values.
 */
export function airyMisrepresentation(
  thetaMax: Radians,
  options: AiryMisrepresentationOptions = {},
): number {
  checkFinite(thetaMax, 'thetaMax');
  if (!(thetaMax > 0 && thetaMax < Math.PI)) {
    throw new RangeError(`thetaMax must be in (0, π), got ${thetaMax}`);
  }
  const c = balanceCoefficient(checkBalance(options.balanceRadius ?? 0));
  const h = options.perturbation;
  if (h !== undefined && typeof h !== 'function') {
    throw new RangeError('perturbation must be a function of θ');
  }
  const hAt = (t: number): number => {
    const value = h === undefined ? 0 : h(t);
    if (typeof value !== 'number' || !Number.isFinite(value)) {
      throw new RangeError(`perturbation(${t}) must be a finite number, got ${String(value)}`);
    }
    return value;
  };
  if (h !== undefined && Math.abs(hAt(0)) > PERTURBATION_AT_ZERO_TOLERANCE) {
    throw new RangeError(`perturbation must vanish at θ = 0, got h(0) = ${hAt(0)}`);
  }
  const step = 1e-6 * Math.max(thetaMax, 1e-3);
  const dhAt = (t: number): number => {
    if (h === undefined) return 0;
    if (t - step < 0) return (-3 * hAt(t) + 4 * hAt(t + step) - hAt(t + 2 * step)) / (2 * step);
    if (t + step > thetaMax) {
      return (3 * hAt(t) - 4 * hAt(t - step) + hAt(t - 2 * step)) / (2 * step);
    }
    return (hAt(t + step) - hAt(t - step)) / (2 * step);
  };
  const integrand = (t: number): number => {
    const e = errorsAt(
      t,
      airyRadiusUnchecked(t, c) + hAt(t),
      airyDerivativeUnchecked(t, c) + dhAt(t),
    );
    return e.q * Math.sin(t);
  };
  return integrate(integrand, 0, thetaMax);
}

/**
 * The balance coefficient C(β) = ln cos(β/2)/tan²(β/2), with C(0) = −1/2 (its limit); then
 * r(θ) = −2 ln cos(θ/2)/tan(θ/2) − 2C·tan(θ/2). Checked β in [0, π).
 */
export function balanceCoefficient(beta: Radians): number {
  if (beta < 1e-4) return -0.5 + (beta * beta) / 16;
  const t = Math.tan(beta / 2);
  return lnCosHalf(beta) / (t * t);
}

// --- unchecked implementation ------------------------------------------------------------

/** π − Math.PI: the part of π that the double Math.PI leaves out. */
const PI_LOW = 1.2246467991473532e-16;

/**
 * ln cos(θ/2) for θ in [0, π), without cancellation at either end: through log1p near 0,
 * and as ln sin((π − θ)/2) near π, with π − θ computed exactly (Math.PI − θ is exact there,
 * and PI_LOW restores the rest of π).
 */
export function lnCosHalf(theta: number): number {
  if (theta < Math.PI / 2) {
    const s = Math.sin(theta / 4);
    return Math.log1p(-2 * s * s);
  }
  return Math.log(Math.sin((Math.PI - theta + PI_LOW) / 2));
}

/** r(θ) for a balance coefficient c (see `balanceCoefficient`). */
export function airyRadiusUnchecked(theta: number, c: number): number {
  if (theta < 1e-4) {
    const t3 = theta * theta * theta;
    return theta * (0.5 - c) + t3 * (-1 / 48 - c / 12);
  }
  const t = Math.tan(theta / 2);
  return (-2 * lnCosHalf(theta)) / t - 2 * c * t;
}

/** dr/dθ for a balance coefficient c. */
export function airyDerivativeUnchecked(theta: number, c: number): number {
  if (theta < 1e-4) {
    // d/dθ of the series in airyRadiusUnchecked.
    return 0.5 - c + 3 * theta * theta * (-1 / 48 - c / 12);
  }
  const t = Math.tan(theta / 2);
  const t2 = t * t;
  return 1 + (1 + t2) * (lnCosHalf(theta) / t2 - c);
}

/** Airy's projection for a balance coefficient c; null at the eye and straight behind it. */
export function projectAiryUnchecked(p: Vec3, c: number): Vec2 | null {
  const rho = Math.hypot(p[0], p[1]);
  if (rho === 0) {
    if (p[2] > 0) return [0, 0];
    return null; // at the eye (z = 0) or straight behind it (θ = π)
  }
  const theta = Math.atan2(rho, p[2]);
  if (!(theta < Math.PI)) return null;
  const r = airyRadiusUnchecked(theta, c);
  return [(r * p[0]) / rho, (r * p[1]) / rho];
}

function errorsAt(theta: number, r: number, dr: number): AiryErrors {
  const radial = dr - 1;
  const azimuthal = r / Math.sin(theta) - 1;
  return {
    radial,
    azimuthal,
    area: radial + azimuthal,
    shape: radial - azimuthal,
    q: radial * radial + azimuthal * azimuthal,
  };
}

function checkTheta(theta: number, name: string): void {
  checkFinite(theta, name);
  if (!(theta >= 0 && theta < Math.PI)) {
    throw new RangeError(`${name} must be in [0, π), got ${theta}`);
  }
}

function checkBalance(beta: unknown): number {
  const b = checkFinite(beta, 'balanceRadius');
  if (!(b >= 0 && b < Math.PI)) throw new RangeError(`balanceRadius must be in [0, π), got ${b}`);
  return b;
}

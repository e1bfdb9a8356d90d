/**
 * The picture sphere (§1, §4): the family of azimuthal maps of the sphere of directions around
 * the eye. Each puts the direction at angle θ from the line of sight at radius r(θ) (the azimuth
 * kept), at unit scale at the centre (r ≈ θ there, as Eq 26 is):
 *
 *   linear        r = tan θ          the gnomonic map, Eq 1 with d = 1: straight lines stay straight
 *   stereographic r = 2 tan(θ/2)     conformal: angles kept
 *   equidistant   r = θ              distances from the centre kept
 *   equal-area    r = 2 sin(θ/2)     Lambert's: areas kept
 *   orthographic  r = sin θ          the sphere seen from far away
 *   airy          Eq 26, or Airy's balanced form (airy.ts)
 *
 * and Airy's measure of how badly each misrepresents (Eq 22–24): Q = (r′ − 1)² + (r/sin θ − 1)²,
 * integrated over the cap the map shows. Every error term is written without cancellation
 * (tan²θ, not sec²θ − 1), so Q keeps full relative precision near the centre.
 */
import type { Radians } from './types';
import { airyMisrepresentation, airyRadius, airyRadiusDerivative } from './airy';
import { checkFinite } from './validate';
import { integrate } from './quadrature';

/** The azimuthal maps of the picture sphere. */
export type AzimuthalProjection =
  'linear' | 'stereographic' | 'equidistant' | 'equal-area' | 'orthographic' | 'airy';

/** Every azimuthal map, in the order of the contract's table. */
export const AZIMUTHAL_PROJECTIONS: readonly AzimuthalProjection[] = [
  'linear',
  'stereographic',
  'equidistant',
  'equal-area',
  'orthographic',
  'airy',
];

const HALF_PI = Math.PI / 2;

function checkKind(kind: AzimuthalProjection): void {
  if (!(AZIMUTHAL_PROJECTIONS as readonly string[]).includes(kind))
    throw new RangeError(
      `projection must be one of ${AZIMUTHAL_PROJECTIONS.join(', ')}, got ${String(kind)}`,
    );
}

/** Throws the RangeError of a θ outside the map `kind` (θ finite and ≥ 0 checked first). */
function checkOnMap(kind: AzimuthalProjection, theta: number, name: string): void {
  checkFinite(theta, name);
  if (theta < 0) throw new RangeError(`${name} must be at least 0, got ${theta}`);
  const edge: Record<AzimuthalProjection, [number, boolean, string]> = {
    // [limit, whether the limit itself is outside, its name]
    linear: [HALF_PI, true, 'π/2 (a direction at 90° has no image in a plane)'],
    orthographic: [HALF_PI, false, 'π/2 (the far hemisphere is hidden behind the near one)'],
    stereographic: [Math.PI, true, 'π (the point behind the eye goes to infinity)'],
    airy: [Math.PI, true, 'π (r grows without bound towards the point behind the eye)'],
    equidistant: [Math.PI, false, 'π'],
    'equal-area': [Math.PI, false, 'π'],
  };
  const [limit, open, words] = edge[kind];
  if (open ? theta >= limit : theta > limit)
    throw new RangeError(
      `${name} must be ${open ? 'less than' : 'at most'} ${words} for the ${kind} map, got ${theta}`,
    );
}

/**
 * r(θ) of the azimuthal map `kind` at angle θ from the centre, on a unit sphere at unit scale at
 * the centre: tan θ, 2 tan(θ/2), θ, 2 sin(θ/2), sin θ, and `airyRadius(theta, balanceRadius)`
 * (`balanceRadius`, β in [0, π), is used by `airy` only). θ outside the map is a RangeError:
 * linear θ ≥ π/2, orthographic θ > π/2, stereographic and airy θ ≥ π, the others θ > π, any
 * θ < 0 or not finite.
 */
export function projectionRadius(
  kind: AzimuthalProjection,
  theta: Radians,
  balanceRadius: Radians = 0,
): number {
  checkKind(kind);
  checkOnMap(kind, theta, 'theta');
  switch (kind) {
    case 'linear':
      return Math.tan(theta);
    case 'stereographic':
      return 2 * Math.tan(theta / 2);
    case 'equidistant':
      return theta;
    case 'equal-area':
      return 2 * Math.sin(theta / 2);
    case 'orthographic':
      return Math.sin(theta);
    case 'airy':
      return airyRadius(theta, balanceRadius);
  }
}

/** θ/sin θ − 1 without cancellation near 0 (its series below 0.01). */
function overSinMinusOne(theta: number): number {
  if (theta < 0.01) {
    const t2 = theta * theta;
    return t2 / 6 + (7 * t2 * t2) / 360 + (31 * t2 * t2 * t2) / 15120;
  }
  return theta / Math.sin(theta) - 1;
}

/**
 * The radial and azimuthal scale errors δa/a = r′ − 1 and δb/b = r/sin θ − 1 of Eq 22 for the
 * map `kind` at θ in (0, the map's edge), each in a form without cancellation. Unchecked.
 */
export function azimuthalScaleErrors(
  kind: AzimuthalProjection,
  theta: number,
  balanceRadius = 0,
): [radial: number, azimuthal: number] {
  switch (kind) {
    case 'linear': {
      // sec²θ − 1 = tan²θ; sec θ − 1 = 2 sin²(θ/2)/cos θ.
      const s = Math.sin(theta / 2);
      return [Math.tan(theta) ** 2, (2 * s * s) / Math.cos(theta)];
    }
    case 'stereographic': {
      // r′ = sec²(θ/2) and r/sin θ = sec²(θ/2): both errors tan²(θ/2).
      const t = Math.tan(theta / 2) ** 2;
      return [t, t];
    }
    case 'equidistant':
      return [0, overSinMinusOne(theta)];
    case 'equal-area': {
      // cos(θ/2) − 1 = −2 sin²(θ/4); sec(θ/2) − 1 = 2 sin²(θ/4)/cos(θ/2).
      const s = Math.sin(theta / 4);
      return [-2 * s * s, (2 * s * s) / Math.cos(theta / 2)];
    }
    case 'orthographic': {
      // cos θ − 1 = −2 sin²(θ/2); sin θ/sin θ − 1 = 0.
      const s = Math.sin(theta / 2);
      return [-2 * s * s, 0];
    }
    case 'airy':
      return [
        airyRadiusDerivative(theta, balanceRadius) - 1,
        airyRadius(theta, balanceRadius) / Math.sin(theta) - 1,
      ];
  }
}

/**
 * Airy's total misrepresentation of the map `kind` over the cap θ ≤ thetaMax: ∫₀^θmax Q(θ)·sin θ dθ
 * with Q = (r′ − 1)² + (r/sin θ − 1)² of Eq 23 (Table 2's quantity, Eq 24 without its 2π), to
 * better than 1e-9 relative; for `airy` the same as `airyMisrepresentation(thetaMax,
 * { balanceRadius })`. `Infinity` where r diverges inside the cap (linear, θmax ≥ π/2).
 * thetaMax outside (0, π), or beyond π/2 for the orthographic map, is a RangeError.
 */
export function projectionMisrepresentation(
  kind: AzimuthalProjection,
  thetaMax: Radians,
  balanceRadius: Radians = 0,
): number {
  checkKind(kind);
  checkFinite(thetaMax, 'thetaMax');
  if (!(thetaMax > 0 && thetaMax < Math.PI))
    throw new RangeError(`thetaMax must be in (0, π), got ${thetaMax}`);
  if (kind === 'orthographic' && thetaMax > HALF_PI)
    throw new RangeError(
      `thetaMax must be at most π/2 for the orthographic map (the far hemisphere is hidden), got ${thetaMax}`,
    );
  if (kind === 'linear' && thetaMax >= HALF_PI) return Infinity;
  if (kind === 'airy') return airyMisrepresentation(thetaMax, { balanceRadius });
  return integrate(
    (t) => {
      const [a, b] = azimuthalScaleErrors(kind, t);
      return (a * a + b * b) * Math.sin(t);
    },
    0,
    thetaMax,
  );
}

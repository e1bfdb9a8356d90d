/**
 * Every map the picture may be (§1's picture sphere, §4's cartographers' maps): the azimuthal
 * family (azimuthalMaps.ts: linear, stereographic, equidistant, equal-area, orthographic, Airy)
 * and three cylindrical panoramas for a head that turns, with azimuth λ about the viewer's
 * vertical and elevation ϕ above its horizontal plane, both from the line of sight:
 *
 *   equirectangular  u = λ,             v = ϕ
 *   mercator         u = λ,             v = ln tan(π/4 + ϕ/2)        conformal
 *   pannini          u = S sin λ,       v = S tan ϕ,  S = 2/(1 + cos λ)  (d = 1: verticals and
 *                                                    lines through the centre stay straight)
 *
 * each at scale d (the picture plane's distance, as in Eq 1). A point of the viewer's frame
 * (x right, y up, z ahead) is projected; the inverse gives the direction of a picture point
 * (what the solid view's shader computes per pixel).
 */
import type { AzimuthalProjection } from './azimuthalMaps';
import { AZIMUTHAL_PROJECTIONS } from './azimuthalMaps';
import { airyInverse, airyRadius, balanceCoefficient, projectAiryUnchecked } from './airy';
import type { Vec2, Vec3 } from './types';

/** The cylindrical panoramas. */
export type CylindricalProjection = 'equirectangular' | 'mercator' | 'pannini';
export const CYLINDRICAL_PROJECTIONS: readonly CylindricalProjection[] = [
  'equirectangular',
  'mercator',
  'pannini',
];

/** Every map of the picture. */
export type PictureProjection = AzimuthalProjection | CylindricalProjection;
export const PICTURE_PROJECTIONS: readonly PictureProjection[] = [
  ...AZIMUTHAL_PROJECTIONS,
  ...CYLINDRICAL_PROJECTIONS,
];

/** Projects a point of the viewer's frame, or null where it has no image. */
export type Projector = (p: Vec3) => Vec2 | null;

/** Whether a map is one of the cylindrical panoramas. */
export function isCylindrical(kind: PictureProjection): kind is CylindricalProjection {
  return (CYLINDRICAL_PROJECTIONS as readonly string[]).includes(kind);
}

/** A picture point this little (relatively) beyond a disc's rim is on it: rounding. */
const RIM = 1 + 1e-12;

/** A direction this close to a map's open edge (radians) is taken as beyond it: its image would be unbounded. */
const EDGE = 1e-9;

/**
 * The largest half field of view, radians, that a map shows (from the line of sight to the
 * frame's side, horizontally for a panorama): linear and orthographic π/2 (linear's open),
 * the others π (stereographic's, Airy's and Pannini's open: their images grow without bound).
 */
export function projectionLimit(kind: PictureProjection): {
  readonly angle: number;
  readonly open: boolean;
} {
  switch (kind) {
    case 'linear':
      return { angle: Math.PI / 2, open: true };
    case 'orthographic':
      return { angle: Math.PI / 2, open: false };
    case 'stereographic':
    case 'airy':
    case 'pannini':
      return { angle: Math.PI, open: true };
    default:
      return { angle: Math.PI, open: false };
  }
}

/**
 * The projector of a map at scale d (Airy's with balance radius β, radians). Linear is Eq 1 on
 * the plane z = d (null behind it); the azimuthal maps put a direction at radius d·r(θ) along
 * its azimuth (null beyond the map's edge, and at the eye); the panoramas as above (null at
 * the eye, and where Mercator's or Pannini's image is unbounded: straight up or down, or
 * straight behind). Unknown kinds are a RangeError.
 */
export function projector(kind: PictureProjection, d = 1, balanceRadius = 0): Projector {
  switch (kind) {
    case 'linear':
      return (p) => (p[2] > 0 ? [(p[0] * d) / p[2], (p[1] * d) / p[2]] : null);
    case 'airy': {
      const c = balanceCoefficient(balanceRadius);
      return (p) => {
        const q = projectAiryUnchecked(p, c);
        return q ? [q[0] * d, q[1] * d] : null;
      };
    }
    case 'stereographic':
      return azimuthal((t) => (t < Math.PI - EDGE ? 2 * Math.tan(t / 2) : null), d);
    case 'equidistant':
      return azimuthal((t) => t, d);
    case 'equal-area':
      return azimuthal((t) => 2 * Math.sin(t / 2), d);
    case 'orthographic':
      return azimuthal((t) => (t <= Math.PI / 2 ? Math.sin(t) : null), d);
    case 'equirectangular':
      return cylindrical((l, f) => [l, f], d);
    case 'mercator':
      return cylindrical(
        (l, f) =>
          Math.abs(f) < Math.PI / 2 - EDGE ? [l, Math.log(Math.tan(Math.PI / 4 + f / 2))] : null,
        d,
      );
    case 'pannini':
      return cylindrical((l, f) => {
        const s = 2 / (1 + Math.cos(l));
        return Math.abs(l) < Math.PI - EDGE && Math.abs(f) < Math.PI / 2 - EDGE
          ? [s * Math.sin(l), s * Math.tan(f)]
          : null;
      }, d);
    default:
      throw new RangeError(
        `projection must be one of ${PICTURE_PROJECTIONS.join(', ')}, got ${String(kind)}`,
      );
  }
}

/** An azimuthal projector from r(θ) (null: beyond the map). */
function azimuthal(r: (theta: number) => number | null, d: number): Projector {
  return (p) => {
    const rho = Math.hypot(p[0], p[1]);
    if (rho === 0) return p[2] > 0 ? [0, 0] : null;
    const radius = r(Math.atan2(rho, p[2]));
    if (radius === null) return null;
    const s = (d * radius) / rho;
    return [s * p[0], s * p[1]];
  };
}

/** A cylindrical projector from (λ, ϕ) ↦ (u, v) at d = 1 (null: no image). */
function cylindrical(map: (lambda: number, phi: number) => Vec2 | null, d: number): Projector {
  return (p) => {
    const flat = Math.hypot(p[0], p[2]);
    if (flat === 0 && p[1] === 0) return null;
    const q = map(Math.atan2(p[0], p[2]), Math.atan2(p[1], flat));
    return q ? [d * q[0], d * q[1]] : null;
  };
}

/**
 * Half the picture's width, in picture units, for a map showing `halfFov` either side of the
 * line of sight (radians, capped just inside the map's limit): d·r(halfFov) for an azimuthal map,
 * d·u(λ = halfFov, ϕ = 0) for a panorama.
 */
export function pictureHalfWidth(
  kind: PictureProjection,
  halfFov: number,
  d = 1,
  balanceRadius = 0,
): number {
  const { angle, open } = projectionLimit(kind);
  // Five degrees short of an open edge, where the image is still of a drawable size.
  const t = Math.min(halfFov, open ? angle - 5 * (Math.PI / 180) : angle);
  switch (kind) {
    case 'linear':
      return d * Math.tan(t);
    case 'airy':
      return d * airyRadius(t, balanceRadius);
    case 'stereographic':
      return d * 2 * Math.tan(t / 2);
    case 'equidistant':
    case 'equirectangular':
    case 'mercator':
      return d * t;
    case 'equal-area':
      return d * 2 * Math.sin(t / 2);
    case 'orthographic':
      return d * Math.sin(t);
    case 'pannini':
      return (d * 2 * Math.sin(t)) / (1 + Math.cos(t));
    default:
      throw new RangeError(`projection must be one of ${PICTURE_PROJECTIONS.join(', ')}`);
  }
}

/**
 * The direction (a unit vector of the viewer's frame) that a map shows at picture point p, the
 * inverse of `projector`; null beyond the map's edge (outside its disc or band) or where no
 * direction has an image. Radius inverses: atan, 2·atan(r/2), r, 2·asin(r/2), asin r, and
 * `airyInverse`; panoramas λ = u (Pannini: 2·atan(u/2)), ϕ = v (Mercator: 2·atan(eᵛ) − π/2,
 * Pannini: atan(v·(1 + cos λ)/2)), all in units of d.
 */
export function inverseProjection(
  kind: PictureProjection,
  p: Vec2,
  d = 1,
  balanceRadius = 0,
): Vec3 | null {
  const u = p[0] / d;
  const v = p[1] / d;
  const fromAngles = (lambda: number, phi: number): Vec3 => [
    Math.cos(phi) * Math.sin(lambda),
    Math.sin(phi),
    Math.cos(phi) * Math.cos(lambda),
  ];
  if (isCylindrical(kind)) {
    if (kind === 'pannini') {
      const lambda = 2 * Math.atan(u / 2);
      return fromAngles(lambda, Math.atan((v * (1 + Math.cos(lambda))) / 2));
    }
    if (Math.abs(u) > Math.PI) return null;
    if (kind === 'mercator') return fromAngles(u, 2 * Math.atan(Math.exp(v)) - Math.PI / 2);
    return Math.abs(v) > Math.PI / 2 ? null : fromAngles(u, v);
  }
  const r = Math.hypot(u, v);
  let theta: number | null;
  switch (kind) {
    case 'linear':
      theta = Math.atan(r);
      break;
    case 'stereographic':
      theta = 2 * Math.atan(r / 2);
      break;
    // A disc's rim, rounding allowed for: r a few ulps past it is on it.
    case 'equidistant':
      theta = r <= Math.PI * RIM ? Math.min(r, Math.PI) : null;
      break;
    case 'equal-area':
      theta = r <= 2 * RIM ? 2 * Math.asin(Math.min(r / 2, 1)) : null;
      break;
    case 'orthographic':
      theta = r <= RIM ? Math.asin(Math.min(r, 1)) : null;
      break;
    default:
      theta = airyInverse(r, balanceRadius);
  }
  if (theta === null) return null;
  const s = r > 0 ? Math.sin(theta) / r : 0;
  return [s * u, s * v, Math.cos(theta)];
}

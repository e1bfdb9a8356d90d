/**
 * The Riemann sphere of §1 (note 14): the plane z = 0 wrapped onto the unit sphere by inverse
 * stereographic projection from the north pole N = (0, 0, 1). The plane's centre goes to the
 * south pole, the unit circle to the equator, and the whole horizon at infinity, in every
 * direction at once, to the one point N. Lines of the plane become circles through N.
 */
import type { Vec2, Vec3 } from './types';
import { checkPoint, checkVec3 } from './validate';

/**
 * The point of the Riemann sphere for the point p of the plane:
 * (2x, 2y, x² + y² − 1) / (x² + y² + 1) (§1; note 14). Finite for every finite p (points far
 * out are computed without overflow and approach N). A p that is not two finite numbers is a
 * RangeError naming `p`.
 */
export function toRiemannSphere(p: Vec2): Vec3 {
  const [x, y] = checkPoint(p, 'p');
  const h = Math.hypot(x, y);
  if (h > 1e150) {
    // r² would overflow: divide through by h².
    const e = 1 / h;
    const s = 1 + e * e;
    return [(2 * (x / h) * e) / s, (2 * (y / h) * e) / s, (1 - e * e) / s];
  }
  const r2 = x * x + y * y;
  return [(2 * x) / (r2 + 1), (2 * y) / (r2 + 1), (r2 - 1) / (r2 + 1)];
}

/**
 * The inverse of `toRiemannSphere`: (x, y) = (s_x, s_y) / (1 − s_z), computed near N as
 * (s_x, s_y)(1 + s_z) / (s_x² + s_y²) so that no digits cancel. N itself (the point at
 * infinity, which no point of the plane reaches), or an s off the unit sphere by more than
 * 1e-9, is a RangeError naming `s`.
 */
export function fromRiemannSphere(s: Vec3): Vec2 {
  const [x, y, z] = checkVec3(s, 's');
  if (Math.abs(Math.hypot(x, y, z) - 1) > 1e-9)
    throw new RangeError('s must be a point of the unit sphere (|s| = 1 within 1e-9)');
  const rho2 = x * x + y * y;
  if (z > 0) {
    if (rho2 === 0)
      throw new RangeError(
        's is the north pole N: the point at infinity, which is no point of the plane',
      );
    const k = (1 + z) / rho2;
    return [x * k, y * k];
  }
  return [x / (1 - z), y / (1 - z)];
}

/**
 * A rotation as one turn about one axis: "skewer and turn" (§3.3), and the composition of
 * two such turns by Rodrigues' construction (Fig 18, Eq 14–17, Appendix 2).
 */
import type { AxisAngle, Mat3, Radians, Vec3 } from './types';
import { checkFinite, checkNonZeroVec3, checkRotationMatrix } from './validate';
import { cross3, dot3, unit3 } from './vec3';
import { qFromMatrix } from './quat';

/**
 * The matrix of a turn by `angle` about `axis` (normalised first; a zero axis is a
 * RangeError): Rodrigues' formula R = I + sin ψ·K + (1 − cos ψ)·K², with 1 − cos ψ computed
 * as 2 sin²(ψ/2) so that small angles keep their precision.
 */
export function axisAngleToMatrix(axis: Vec3, angle: Radians): Mat3 {
  checkNonZeroVec3(axis, 'axis');
  checkFinite(angle, 'angle');
  return axisAngleMatrix(unit3(axis), angle);
}

/**
 * The axis (the eigenvector of eigenvalue 1, §3.2.1) and angle in [0, π] of a rotation
 * matrix. Computed through the quaternion (Shepperd's method), so it is stable near 0 and
 * near π, where the textbook formulas — the angle from the trace, and the axis
 * (c32 − c23, c13 − c31, c21 − c12)/(2 sin θ) — lose their digits. For the identity the angle
 * is 0 and the axis is `[1, 0, 0]`. `m` must be a rotation matrix, else RangeError.
 */
export function matrixToAxisAngle(m: Mat3): AxisAngle {
  checkRotationMatrix(m, 'm');
  const [w, x, y, z] = qFromMatrix(m);
  const s = Math.hypot(x, y, z);
  return { axis: s > 0 ? [x / s, y / s, z / s] : [1, 0, 0], angle: 2 * Math.atan2(s, w) };
}

/**
 * The single rotation equal to `first`, then `second` (Eq 17, the Rodrigues / Euler
 * construction of Fig 18):
 *   cos(ψ3/2) = cos(ψ1/2)cos(ψ2/2) − sin(ψ1/2)sin(ψ2/2)(u2·u1),
 *   sin(ψ3/2)u3 = cos(ψ2/2)sin(ψ1/2)u1 + cos(ψ1/2)sin(ψ2/2)u2 + sin(ψ2/2)sin(ψ1/2)(u2 × u1).
 * The angle is ψ3 = 2·acos λ3 in [0, 2π], as Eq 17 gives it (computed as 2·atan2(|V3|, λ3)).
 * When the composite is the identity (ψ3 = 0 or 2π), the axis is `first.axis`.
 * Axes are normalised first; zero axes are a RangeError.
 */
export function composeAxisAngle(first: AxisAngle, second: AxisAngle): AxisAngle {
  checkNonZeroVec3(first?.axis, 'first.axis');
  checkFinite(first.angle, 'first.angle');
  checkNonZeroVec3(second?.axis, 'second.axis');
  checkFinite(second.angle, 'second.angle');
  const u1 = unit3(first.axis);
  const u2 = unit3(second.axis);
  const c1 = Math.cos(first.angle / 2);
  const s1 = Math.sin(first.angle / 2);
  const c2 = Math.cos(second.angle / 2);
  const s2 = Math.sin(second.angle / 2);
  const lambda = c1 * c2 - s1 * s2 * dot3(u2, u1);
  const x = cross3(u2, u1);
  const v: Vec3 = [
    c2 * s1 * u1[0] + c1 * s2 * u2[0] + s2 * s1 * x[0],
    c2 * s1 * u1[1] + c1 * s2 * u2[1] + s2 * s1 * x[1],
    c2 * s1 * u1[2] + c1 * s2 * u2[2] + s2 * s1 * x[2],
  ];
  const n = Math.hypot(v[0], v[1], v[2]);
  return { axis: n > 0 ? [v[0] / n, v[1] / n, v[2] / n] : u1, angle: 2 * Math.atan2(n, lambda) };
}

// --- unchecked implementation ------------------------------------------------------------

export function axisAngleMatrix(u: Vec3, angle: number): Mat3 {
  const [x, y, z] = u;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const half = Math.sin(angle / 2);
  const t = 2 * half * half;
  return [
    [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
    [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
    [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
  ];
}

/**
 * Quaternions `[w, x, y, z]` (§3.4, Appendix 3). A rotation by ψ about the unit axis u is
 * `[cos(ψ/2), sin(ψ/2)·u]` (Eq 19). Products follow Hamilton's rules ij = k, jk = i, ki = j
 * (Appendix 3; the printed Eq 18 has a sign slip, see the notes). Every function that reads
 * a quaternion as a rotation normalises it first.
 */
import type { AxisAngle, EulerFrame, EulerOrder, Mat3, Quat, Radians, Vec3 } from './types';
import {
  checkFinite,
  checkFrame,
  checkNonZeroQuat,
  checkNonZeroVec3,
  checkOrder,
  checkQuat,
  checkRotationMatrix,
  checkVec3,
} from './validate';
import { unit3 } from './vec3';
import { axisVector } from './mat3';
import { SLERP_SMALL_ANGLE } from './tolerance';

/** Eq 19: the unit quaternion of a turn by `angle` about `axis` (normalised first). */
export function quatFromAxisAngle(axis: Vec3, angle: Radians): Quat {
  checkNonZeroVec3(axis, 'axis');
  checkFinite(angle, 'angle');
  return qFromAxisAngle(unit3(axis), angle);
}

/**
 * The axis and angle of a quaternion read as a rotation: angle = 2·acos w in [0, 2π]
 * (computed as 2·atan2(|v|, w), which is accurate near 0 and 2π). For angle 0 or 2π the
 * axis is undefined and `[1, 0, 0]` is returned. A zero quaternion is a RangeError.
 */
export function quatToAxisAngle(q: Quat): AxisAngle {
  checkNonZeroQuat(q, 'q');
  const [w, x, y, z] = qNormalize(q);
  const s = Math.hypot(x, y, z);
  const angle = 2 * Math.atan2(s, w);
  return { axis: s > 0 ? [x / s, y / s, z / s] : [1, 0, 0], angle };
}

/**
 * The Hamilton product a·b (Appendix 3). As rotations: b first, then a (Eq 20b).
 * Not normalised: |a·b| = |a|·|b|.
 */
export function quatMultiply(a: Quat, b: Quat): Quat {
  checkQuat(a, 'a');
  checkQuat(b, 'b');
  return qMul(a, b);
}

/** The conjugate [w, −x, −y, −z]: for a unit quaternion, the reverse rotation. */
export function quatConjugate(q: Quat): Quat {
  checkQuat(q, 'q');
  return [q[0], -q[1], -q[2], -q[3]];
}

/** |q| = √(w² + x² + y² + z²). */
export function quatNorm(q: Quat): number {
  checkQuat(q, 'q');
  return Math.hypot(q[0], q[1], q[2], q[3]);
}

/** q / |q|. A zero quaternion is a RangeError. */
export function quatNormalize(q: Quat): Quat {
  checkNonZeroQuat(q, 'q');
  return qNormalize(q);
}

/** q⁻¹ = q* / |q|², so that q·q⁻¹ = 1. A zero quaternion is a RangeError. */
export function quatInverse(q: Quat): Quat {
  checkNonZeroQuat(q, 'q');
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (n2 === 0 || !Number.isFinite(n2)) {
    // Underflow or overflow of |q|²: go through the unit quaternion instead.
    const u = qNormalize(q);
    const n = Math.hypot(q[0], q[1], q[2], q[3]);
    return [u[0] / n, -u[1] / n, -u[2] / n, -u[3] / n];
  }
  return [q[0] / n2, -q[1] / n2, -q[2] / n2, -q[3] / n2];
}

/**
 * Eq 21b: v turned by the rotation q (normalised first),
 * v' = cos ψ·v + 2(V·v)V + 2λ(V × v), with λ = cos(ψ/2), V = sin(ψ/2)·u.
 * Needs a quaternion of four finite numbers, not all zero, and a vector of three finite numbers;
 * anything else is a RangeError naming the argument. Returns a new tuple.
 */
export function quatRotate(q: Quat, v: Vec3): Vec3 {
  // Runs per vertex, so the common case is one compact test, small enough for V8 to inline the
  // whole function: seven numbers (a NaN or an infinity anywhere makes a sum NaN, failing the
  // range tests), |q|² and |v|² well inside the floating-point range. Everything else goes to
  // `quatRotateChecked`, out of line, whose checks throw the RangeErrors.
  if (!q || !v || q.length !== 4 || v.length !== 3) return quatRotateChecked(q, v);
  const w = q[0];
  const x = q[1];
  const y = q[2];
  const z = q[3];
  const a = v[0];
  const b = v[1];
  const c = v[2];
  const n2 = w * w + x * x + y * y + z * z;
  if (
    !(n2 > 1e-150 && n2 < 1e150 && a * a + b * b + c * c < 1e300) ||
    typeof w !== 'number' ||
    typeof x !== 'number' ||
    typeof y !== 'number' ||
    typeof z !== 'number' ||
    typeof a !== 'number' ||
    typeof b !== 'number' ||
    typeof c !== 'number'
  )
    return quatRotateChecked(q, v);
  // Eq 21b rearranged (as three.js does) with t = 2(V × v)/|q|²: v' = v + λt + V × t, where
  // dividing by |q|² is the same as normalising q first, Eq 21b being quadratic in q.
  const s = 2 / n2;
  const tx = s * (y * c - z * b);
  const ty = s * (z * a - x * c);
  const tz = s * (x * b - y * a);
  return [a + w * tx + y * tz - z * ty, b + w * ty + z * tx - x * tz, c + w * tz + x * ty - y * tx];
}

/** quatRotate's full checks and its edge cases: extreme norms, vectors near overflow. */
function quatRotateChecked(q: Quat, v: Vec3): Vec3 {
  checkNonZeroQuat(q, 'q');
  checkVec3(v, 'v');
  // A vector near the top of the floating-point range: turn it scaled down, then scale back (a
  // turn keeps lengths, so the answer is finite whenever v is).
  const big = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (big > 1e150) {
    const r = qRotate(qNormalize(q), [v[0] / big, v[1] / big, v[2] / big]);
    return [r[0] * big, r[1] * big, r[2] * big];
  }
  return qRotate(qNormalize(q), v);
}

/**
 * Eq 21b for many points at once: `points` holds x, y, z of each point in turn (length a
 * multiple of 3); each is turned by q (normalised first) into `out` (a new array by default;
 * may be `points` itself). q is checked once; a non-finite coordinate is a RangeError naming its
 * index, and then `out` is left as it was. For a mesh's vertices, a benchmark's million vectors.
 */
export function quatRotateAll(
  q: Quat,
  points: Float64Array,
  out: Float64Array = new Float64Array(points.length),
): Float64Array {
  checkNonZeroQuat(q, 'q');
  if (!(points instanceof Float64Array) || points.length % 3 !== 0)
    throw new RangeError('points must be a Float64Array of x, y, z triples');
  if (!(out instanceof Float64Array) || out.length !== points.length)
    throw new RangeError(`out must be a Float64Array of length ${points.length}`);
  for (let i = 0; i < points.length; i++) {
    const p = points[i]!;
    if (p - p !== 0) throw new RangeError(`points[${i}] must be a finite number, got ${p}`);
  }
  const [l, x, y, z] = qNormalize(q);
  const cosPsi = l * l - (x * x + y * y + z * z);
  const l2 = 2 * l;
  for (let i = 0; i < points.length; i += 3) {
    const a = points[i]!;
    const b = points[i + 1]!;
    const c = points[i + 2]!;
    const vDotA = 2 * (x * a + y * b + z * c);
    out[i] = cosPsi * a + vDotA * x + l2 * (y * c - z * b);
    out[i + 1] = cosPsi * b + vDotA * y + l2 * (z * a - x * c);
    out[i + 2] = cosPsi * c + vDotA * z + l2 * (x * b - y * a);
  }
  return out;
}

/** The rotation matrix of q (normalised first). */
export function quatToMatrix(q: Quat): Mat3 {
  checkNonZeroQuat(q, 'q');
  return qToMatrix(qNormalize(q));
}

/**
 * The unit quaternion of a rotation matrix, with w ≥ 0 (Shepperd's method: stable at every
 * angle, 180° included). For a 180° turn (w = 0) the sign is chosen so that the first
 * non-zero of x, y, z is positive. `m` must be a rotation matrix, else RangeError.
 */
export function quatFromMatrix(m: Mat3): Quat {
  checkRotationMatrix(m, 'm');
  return qFromMatrix(m);
}

/**
 * The quaternion of an Euler sequence (see `eulerToMatrix` for the conventions):
 * extrinsic q3·q2·q1, intrinsic q1·q2·q3.
 */
export function quatFromEuler(angles: Vec3, order: EulerOrder, frame: EulerFrame): Quat {
  checkVec3(angles, 'angles');
  checkOrder(order);
  checkFrame(frame);
  return qFromEuler(angles, order, frame);
}

/**
 * Spherical linear interpolation from a (t = 0) to b (t = 1) along the shorter arc, at
 * constant angular speed. Both are normalised first; t must be in [0, 1], else RangeError.
 */
export function quatSlerp(a: Quat, b: Quat, t: number): Quat {
  checkNonZeroQuat(a, 'a');
  checkNonZeroQuat(b, 'b');
  checkFinite(t, 't');
  if (t < 0 || t > 1) throw new RangeError(`t must be in [0, 1], got ${t}`);
  return qSlerp(qNormalize(a), qNormalize(b), t);
}

// --- unchecked helpers for the core's own use -------------------------------------------

export function qFromAxisAngle(u: Vec3, angle: number): Quat {
  const s = Math.sin(angle / 2);
  return [Math.cos(angle / 2), s * u[0], s * u[1], s * u[2]];
}

export function qNormalize(q: Quat): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

export function qMul(a: Quat, b: Quat): Quat {
  return [
    a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
  ];
}

/** Eq 21b for a unit quaternion. */
export function qRotate(q: Quat, v: Vec3): Vec3 {
  const [l, x, y, z] = q;
  const cosPsi = l * l - (x * x + y * y + z * z);
  const vDotA = 2 * (x * v[0] + y * v[1] + z * v[2]);
  const cx = 2 * l * (y * v[2] - z * v[1]);
  const cy = 2 * l * (z * v[0] - x * v[2]);
  const cz = 2 * l * (x * v[1] - y * v[0]);
  return [
    cosPsi * v[0] + vDotA * x + cx,
    cosPsi * v[1] + vDotA * y + cy,
    cosPsi * v[2] + vDotA * z + cz,
  ];
}

export function qToMatrix(q: Quat): Mat3 {
  const [w, x, y, z] = q;
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

export function qFromMatrix(m: Mat3): Quat {
  const m00 = m[0][0];
  const m11 = m[1][1];
  const m22 = m[2][2];
  const trace = m00 + m11 + m22;
  let q: [number, number, number, number];
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const w = Math.sqrt(Math.max(0, 1 + trace)) / 2;
    const f = 1 / (4 * w);
    q = [w, (m[2][1] - m[1][2]) * f, (m[0][2] - m[2][0]) * f, (m[1][0] - m[0][1]) * f];
  } else if (m00 >= m11 && m00 >= m22) {
    const x = Math.sqrt(Math.max(0, 1 + m00 - m11 - m22)) / 2;
    const f = 1 / (4 * x);
    q = [(m[2][1] - m[1][2]) * f, x, (m[0][1] + m[1][0]) * f, (m[0][2] + m[2][0]) * f];
  } else if (m11 >= m22) {
    const y = Math.sqrt(Math.max(0, 1 - m00 + m11 - m22)) / 2;
    const f = 1 / (4 * y);
    q = [(m[0][2] - m[2][0]) * f, (m[0][1] + m[1][0]) * f, y, (m[1][2] + m[2][1]) * f];
  } else {
    const z = Math.sqrt(Math.max(0, 1 - m00 - m11 + m22)) / 2;
    const f = 1 / (4 * z);
    q = [(m[1][0] - m[0][1]) * f, (m[0][2] + m[2][0]) * f, (m[1][2] + m[2][1]) * f, z];
  }
  if (q[0] < 0 || (q[0] === 0 && firstNonZero(q) < 0)) q = [-q[0], -q[1], -q[2], -q[3]];
  const n = qNormalize(q);
  // Never hand out −0 as the scalar part.
  return [n[0] === 0 ? 0 : n[0], n[1], n[2], n[3]];
}

function firstNonZero(q: Quat): number {
  return q[1] !== 0 ? q[1] : q[2] !== 0 ? q[2] : q[3];
}

export function qFromEuler(angles: Vec3, order: EulerOrder, frame: EulerFrame): Quat {
  const qs = [0, 1, 2].map((i) => qFromAxisAngle(axisVector(order[i] as 'X'), angles[i]!));
  const [q1, q2, q3] = qs as [Quat, Quat, Quat];
  return frame === 'extrinsic' ? qMul(q3, qMul(q2, q1)) : qMul(q1, qMul(q2, q3));
}

export function qSlerp(a: Quat, b: Quat, t: number): Quat {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  // q and −q are the same rotation: take the one on a's side, for the shorter arc.
  const bb: Quat = d < 0 ? [-b[0], -b[1], -b[2], -b[3]] : b;
  // The angle between the unit 4-vectors, accurate when they are nearly equal.
  const diff = Math.hypot(a[0] - bb[0], a[1] - bb[1], a[2] - bb[2], a[3] - bb[3]);
  const sum = Math.hypot(a[0] + bb[0], a[1] + bb[1], a[2] + bb[2], a[3] + bb[3]);
  const theta = 2 * Math.atan2(diff, sum);
  if (theta < SLERP_SMALL_ANGLE) {
    return qNormalize([
      a[0] + t * (bb[0] - a[0]),
      a[1] + t * (bb[1] - a[1]),
      a[2] + t * (bb[2] - a[2]),
      a[3] + t * (bb[3] - a[3]),
    ]);
  }
  const s = Math.sin(theta);
  const wa = Math.sin((1 - t) * theta) / s;
  const wb = Math.sin(t * theta) / s;
  return [
    wa * a[0] + wb * bb[0],
    wa * a[1] + wb * bb[1],
    wa * a[2] + wb * bb[2],
    wa * a[3] + wb * bb[3],
  ];
}

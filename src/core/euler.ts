/**
 * Euler angles (§3.2): three turns about coordinate axes, in one of twelve sequences, about
 * the fixed global axes (extrinsic, §3.2.1) or the object's moving axes (intrinsic, §3.2.2).
 *
 * `angles[i]` is always the angle of the i-th rotation applied, about axis `order[i]`. With
 * Rᵢ = R(order[i], angles[i]): extrinsic M = R3·R2·R1, intrinsic M = R1·R2·R3 — the same
 * three matrices in reverse order, as §3.2.2 shows. The article's Eq 8–9 example (γ about z,
 * then β about y, then α about x, global axes) is `eulerToMatrix([γ, β, α], 'ZYX', 'extrinsic')`.
 */
import type { Axis, EulerFrame, EulerOrder, EulerSolutions, Mat3, Radians, Vec3 } from './types';
import { checkFrame, checkOrder, checkRotationMatrix, checkVec3 } from './validate';
import {
  apply3,
  axisIndex,
  axisVector,
  det3,
  fromColumns3,
  mul3,
  rotAxis,
  transpose3,
} from './mat3';
import { GIMBAL_LOCK_THRESHOLD } from './tolerance';

/**
 * The rotation matrix of an Euler sequence: extrinsic R3·R2·R1, intrinsic R1·R2·R3
 * (Eq 8 and §3.2.2). Angles in radians, any finite values.
 */
export function eulerToMatrix(angles: Vec3, order: EulerOrder, frame: EulerFrame): Mat3 {
  checkVec3(angles, 'angles');
  checkOrder(order);
  checkFrame(frame);
  return eulerMatrix(angles, order, frame);
}

/**
 * Every Euler angle triple in (−π, π] that gives `m` for this order and frame (§3.2.1, point
 * 2; Eq 11 and 12 show two). In general there are two: for Tait–Bryan orders the first has
 * cos β ≥ 0 and the second is (a + π, π − β, c + π); for proper Euler orders the first has
 * sin β ≥ 0 and the second is (a + π, −β, c + π), all wrapped into (−π, π].
 *
 * At gimbal lock (|cos β| for Tait–Bryan, |sin β| for proper Euler, as computed from `m`,
 * below 1e-7) the solutions form a one-parameter family: one member is returned, with its
 * third angle 0, and `gimbalLock: true`.
 *
 * `m` must be a rotation matrix (orthonormal within 1e-6, determinant +1), else RangeError.
 */
export function matrixToEuler(m: Mat3, order: EulerOrder, frame: EulerFrame): EulerSolutions {
  checkRotationMatrix(m, 'm');
  checkOrder(order);
  checkFrame(frame);
  return eulerFromMatrix(m, order, frame);
}

/**
 * The world-space directions of the three rotation axes as nested gimbal rings hold them for
 * these angles, listed [axis of rotation 1, of rotation 2, of rotation 3]. With eᵢ the unit
 * vector of axis `order[i]`: intrinsic [e1, R1·e2, R1·R2·e3] (the first rotation is the outer
 * ring); extrinsic [R3·R2·e1, R3·e2, e3] (the last rotation is the outer ring).
 */
export function gimbalAxes(angles: Vec3, order: EulerOrder, frame: EulerFrame): [Vec3, Vec3, Vec3] {
  checkVec3(angles, 'angles');
  checkOrder(order);
  checkFrame(frame);
  return axesOfGimbal(angles, order, frame);
}

/**
 * |det| of the matrix whose columns are the three `gimbalAxes`, in [0, 1]: 1 when they are
 * mutually perpendicular, 0 at gimbal lock (two axes aligned, §3.2.2). It equals |cos β| for
 * Tait–Bryan and |sin β| for proper Euler sequences.
 */
export function gimbalLockMeasure(angles: Vec3, order: EulerOrder, frame: EulerFrame): number {
  checkVec3(angles, 'angles');
  checkOrder(order);
  checkFrame(frame);
  const [a, b, c] = axesOfGimbal(angles, order, frame);
  return Math.min(1, Math.abs(det3(fromColumns3(a, b, c))));
}

/** True for the six proper Euler orders (first and last axis the same). */
export function isProperEuler(order: EulerOrder): boolean {
  return order[0] === order[2];
}

/** The axes of an order as letters, in application order. */
export function orderAxes(order: EulerOrder): [Axis, Axis, Axis] {
  return [order[0] as Axis, order[1] as Axis, order[2] as Axis];
}

/** The three elementary matrices [R1, R2, R3] of a sequence, in application order. */
export function eulerFactors(angles: Vec3, order: EulerOrder): [Mat3, Mat3, Mat3] {
  checkVec3(angles, 'angles');
  checkOrder(order);
  const [x, y, z] = orderAxes(order);
  return [rotAxis(x, angles[0]), rotAxis(y, angles[1]), rotAxis(z, angles[2])];
}

/** Wraps an angle into (−π, π]. */
export function wrapAngle(a: Radians): Radians {
  let r = a % (2 * Math.PI);
  if (r > Math.PI) r -= 2 * Math.PI;
  else if (r <= -Math.PI) r += 2 * Math.PI;
  return r === 0 ? 0 : r; // no −0
}

// --- unchecked implementation ------------------------------------------------------------

export function eulerMatrix(angles: Vec3, order: EulerOrder, frame: EulerFrame): Mat3 {
  const [a1, a2, a3] = orderAxes(order);
  const r1 = rotAxis(a1, angles[0]);
  const r2 = rotAxis(a2, angles[1]);
  const r3 = rotAxis(a3, angles[2]);
  return frame === 'extrinsic' ? mul3(r3, mul3(r2, r1)) : mul3(r1, mul3(r2, r3));
}

export function axesOfGimbal(
  angles: Vec3,
  order: EulerOrder,
  frame: EulerFrame,
): [Vec3, Vec3, Vec3] {
  const [x1, x2, x3] = orderAxes(order);
  const e1 = axisVector(x1);
  const e2 = axisVector(x2);
  const e3 = axisVector(x3);
  const r1 = rotAxis(x1, angles[0]);
  const r2 = rotAxis(x2, angles[1]);
  const r3 = rotAxis(x3, angles[2]);
  if (frame === 'intrinsic') return [e1, apply3(r1, e2), apply3(mul3(r1, r2), e3)];
  return [apply3(mul3(r3, r2), e1), apply3(r3, e2), e3];
}

/** +1 if (i, j, k) is a cyclic permutation of (0, 1, 2), else −1. */
function parity(i: number, j: number): 1 | -1 {
  return (j - i + 3) % 3 === 1 ? 1 : -1;
}

/** The angle of an elementary rotation about axis `i` read from (nearly) such a matrix. */
function angleAbout(i: 0 | 1 | 2, r: Mat3): number {
  const p = ((i + 1) % 3) as 0 | 1 | 2;
  const q = ((i + 2) % 3) as 0 | 1 | 2;
  return Math.atan2(r[q][p] - r[p][q], r[p][p] + r[q][q]);
}

/**
 * Decomposes M = R_l(c)·R_m(b)·R_f(a) (extrinsic, first axis f, middle m, last l) into its
 * two solutions [a, b, c], or reports lock. `f === l` for proper Euler orders.
 */
function decomposeExtrinsic(
  m: Mat3,
  f: 0 | 1 | 2,
  mid: 0 | 1 | 2,
  l: 0 | 1 | 2,
): { solutions: [Vec3, Vec3]; locked: boolean } {
  if (f !== l) {
    const i = f;
    const j = mid;
    const k = l;
    const s = parity(i, j);
    const sinB = -s * m[k][i];
    const cosB = Math.hypot(m[i][i], m[j][i]);
    return {
      locked: cosB < GIMBAL_LOCK_THRESHOLD,
      solutions: [
        [
          Math.atan2(s * m[k][j], m[k][k]),
          Math.atan2(sinB, cosB),
          Math.atan2(s * m[j][i], m[i][i]),
        ],
        [
          Math.atan2(-s * m[k][j], -m[k][k]),
          Math.atan2(sinB, -cosB),
          Math.atan2(-s * m[j][i], -m[i][i]),
        ],
      ],
    };
  }
  const i = f;
  const j = mid;
  const k = (3 - i - j) as 0 | 1 | 2;
  const s = parity(i, j);
  const sinB = Math.hypot(m[i][j], m[i][k]);
  return {
    locked: sinB < GIMBAL_LOCK_THRESHOLD,
    solutions: [
      [
        Math.atan2(m[i][j], s * m[i][k]),
        Math.atan2(sinB, m[i][i]),
        Math.atan2(m[j][i], -s * m[k][i]),
      ],
      [
        Math.atan2(-m[i][j], -s * m[i][k]),
        Math.atan2(-sinB, m[i][i]),
        Math.atan2(-m[j][i], s * m[k][i]),
      ],
    ],
  };
}

export function eulerFromMatrix(m: Mat3, order: EulerOrder, frame: EulerFrame): EulerSolutions {
  const [x1, x2, x3] = orderAxes(order);
  const i1 = axisIndex(x1);
  const i2 = axisIndex(x2);
  const i3 = axisIndex(x3);
  // Intrinsic R1·R2·R3 is the extrinsic sequence (3rd, 2nd, 1st) with the angles reversed.
  const extrinsic = frame === 'extrinsic';
  const { solutions, locked } = extrinsic
    ? decomposeExtrinsic(m, i1, i2, i3)
    : decomposeExtrinsic(m, i3, i2, i1);
  const inOrder = (v: Vec3): Vec3 =>
    extrinsic
      ? [wrapAngle(v[0]), wrapAngle(v[1]), wrapAngle(v[2])]
      : [wrapAngle(v[2]), wrapAngle(v[1]), wrapAngle(v[0])];

  if (locked) {
    // Third angle 0: M = R2·R1 (extrinsic) or M = R1·R2 (intrinsic); peel off R2. Inside the lock
    // band the sign of the middle angle's small part is not in the entries read above (for
    // proper Euler orders sin β ≥ 0 was assumed), so both signs are tried and the one that
    // rebuilds m best is kept.
    const b0 = inOrder(solutions[0])[1];
    let best: Vec3 = [0, b0, 0];
    let bestError = Infinity;
    // The mirror of β about the lock: −β near 0 or π (proper Euler), ±π − β near ±π/2 (Tait–Bryan).
    const mirror = isProperEuler(order)
      ? wrapAngle(-b0)
      : wrapAngle((b0 < 0 ? -Math.PI : Math.PI) - b0);
    for (const b of mirror === b0 ? [b0] : [b0, mirror]) {
      const r2t = transpose3(rotAxis(x2, b));
      const r1 = extrinsic ? mul3(r2t, m) : mul3(m, r2t);
      const candidate: Vec3 = [wrapAngle(angleAbout(i1, r1)), b, 0];
      const rebuilt = eulerMatrix(candidate, order, frame);
      let error = 0;
      for (let r = 0; r < 3; r++)
        for (let c = 0; c < 3; c++) error = Math.max(error, Math.abs(rebuilt[r]![c]! - m[r]![c]!));
      if (error < bestError) {
        bestError = error;
        best = candidate;
      }
    }
    return { solutions: [best], gimbalLock: true };
  }
  // Near the lock band the first and last angles read from the entries alone carry an error of
  // about ε/|cos β| (ε/|sin β| for proper orders): each alone is ill-determined there, though
  // the turn they make together is not. So the last angle is taken again from what remains of m
  // once the first two rotations are removed, and every solution rebuilds m to rounding.
  const [f, l] = extrinsic ? [x1, x3] : [x3, x1];
  const refine = ([a, b, c]: Vec3): Vec3 => {
    // Extrinsic form M = R_l(c)·R_mid(b)·R_f(a): R_l(c) = M·(R_mid(b)·R_f(a))ᵀ.
    const rest = mul3(m, transpose3(mul3(rotAxis(x2, b), rotAxis(f, a))));
    const refined = angleAbout(axisIndex(l), rest);
    return Number.isFinite(refined) ? [a, b, refined] : [a, b, c];
  };
  const first = inOrder(refine(solutions[0]));
  const second = inOrder(refine(solutions[1]));
  const same = first.every((v, n) => Math.abs(v - second[n]!) < 1e-15);
  return { solutions: same ? [first] : [first, second], gimbalLock: false };
}

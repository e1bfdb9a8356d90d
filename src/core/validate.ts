/**
 * Argument checks shared by the core's exported functions. Each throws a `RangeError`
 * whose message names the argument, so that bad input never turns into a silent NaN.
 */
import type { EulerFrame, EulerOrder, Mat3, Quat, Vec2, Vec3 } from './types';
import { EULER_ORDERS } from './types';
import { ROTATION_MATRIX_TOLERANCE } from './tolerance';

/** Throws unless `value` is a finite number. */
export function checkFinite(value: unknown, name: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new RangeError(`${name} must be a finite number, got ${describe(value)}`);
  }
  return value;
}

/** Throws unless `value` is a finite number greater than zero. */
export function checkPositive(value: unknown, name: string): number {
  const x = checkFinite(value, name);
  if (!(x > 0)) throw new RangeError(`${name} must be greater than 0, got ${x}`);
  return x;
}

/** Throws unless `value` is an array of `length` finite numbers. */
export function checkTuple(value: unknown, length: number, name: string): readonly number[] {
  if (!Array.isArray(value) || value.length !== length) {
    throw new RangeError(`${name} must be an array of ${length} numbers, got ${describe(value)}`);
  }
  value.forEach((x, i) => checkFinite(x, `${name}[${i}]`));
  return value as readonly number[];
}

/** Throws unless `value` is a point [u, v] of the picture: two finite numbers. */
export function checkPoint(value: unknown, name: string): Vec2 {
  if (
    !Array.isArray(value) ||
    value.length !== 2 ||
    !value.every((x) => typeof x === 'number' && Number.isFinite(x))
  )
    throw new RangeError(`${name} must be a point [u, v] of two finite numbers`);
  return value as unknown as Vec2;
}

/** Throws unless `value` is a 3-vector of finite numbers. */
export function checkVec3(value: unknown, name: string): Vec3 {
  return checkTuple(value, 3, name) as unknown as Vec3;
}

/** Throws unless `value` is a 3-vector of finite numbers with non-zero length. */
export function checkNonZeroVec3(value: unknown, name: string): Vec3 {
  const v = checkVec3(value, name);
  if (v[0] === 0 && v[1] === 0 && v[2] === 0) {
    throw new RangeError(`${name} must have non-zero length`);
  }
  const length = Math.hypot(v[0], v[1], v[2]);
  if (!Number.isFinite(length)) throw new RangeError(`${name} is too long to normalise`);
  return v;
}

/** Throws unless `value` is a quaternion of finite numbers. */
export function checkQuat(value: unknown, name: string): Quat {
  return checkTuple(value, 4, name) as unknown as Quat;
}

/** Throws unless `value` is a quaternion with non-zero, finite norm. */
export function checkNonZeroQuat(value: unknown, name: string): Quat {
  const q = checkQuat(value, name);
  const norm = Math.hypot(q[0], q[1], q[2], q[3]);
  if (norm === 0) throw new RangeError(`${name} must have non-zero length`);
  if (!Number.isFinite(norm)) throw new RangeError(`${name} is too long to normalise`);
  return q;
}

/** Throws unless `value` is a 3×3 matrix of finite numbers. */
export function checkMat3(value: unknown, name: string): Mat3 {
  if (!Array.isArray(value) || value.length !== 3) {
    throw new RangeError(`${name} must be a 3×3 matrix (three rows), got ${describe(value)}`);
  }
  value.forEach((row, i) => checkTuple(row, 3, `${name}[${i}]`));
  return value as unknown as Mat3;
}

/**
 * Throws unless `value` is a rotation matrix: orthonormal within
 * `ROTATION_MATRIX_TOLERANCE` with determinant +1 within the same.
 */
export function checkRotationMatrix(value: unknown, name: string): Mat3 {
  const m = checkMat3(value, name);
  const error = rotationMatrixError(m);
  if (error > ROTATION_MATRIX_TOLERANCE) {
    throw new RangeError(
      `${name} must be a rotation matrix (orthonormal, determinant +1); it is off by ${error.toPrecision(3)}`,
    );
  }
  return m;
}

/**
 * The largest of |(MᵀM − I)ᵢⱼ| and |det M − 1|: 0 for an exact rotation matrix.
 */
export function rotationMatrixError(m: Mat3): number {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let s = 0;
      for (let k = 0; k < 3; k++) s += m[k]![i]! * m[k]![j]!;
      worst = Math.max(worst, Math.abs(s - (i === j ? 1 : 0)));
    }
  }
  const [a, b, c] = m;
  const det =
    a[0] * (b[1] * c[2] - b[2] * c[1]) -
    a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
  return Math.max(worst, Math.abs(det - 1));
}

/** Throws unless `value` is one of the twelve Euler orders. */
export function checkOrder(value: unknown, name = 'order'): EulerOrder {
  if (typeof value !== 'string' || !(EULER_ORDERS as readonly string[]).includes(value)) {
    throw new RangeError(
      `${name} must be one of ${EULER_ORDERS.join(' ')}, got ${describe(value)}`,
    );
  }
  return value as EulerOrder;
}

/** Throws unless `value` is `'extrinsic'` or `'intrinsic'`. */
export function checkFrame(value: unknown, name = 'frame'): EulerFrame {
  if (value !== 'extrinsic' && value !== 'intrinsic') {
    throw new RangeError(`${name} must be 'extrinsic' or 'intrinsic', got ${describe(value)}`);
  }
  return value;
}

/** A short, safe description of a bad value for an error message. */
export function describe(value: unknown): string {
  if (typeof value === 'string') {
    const shown = value.length > 40 ? `${value.slice(0, 40)}…` : value;
    return JSON.stringify(shown);
  }
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (value === null) return 'null';
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  return typeof value;
}

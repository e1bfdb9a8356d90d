/**
 * The core's value types. Everything is a readonly tuple: functions never mutate their
 * arguments, and results can be shared freely.
 */

export type { Degrees, Radians } from './units';
import type { Radians } from './units';

/** A 3-vector. */
export type Vec3 = readonly [number, number, number];

/** A 3×3 matrix as three rows, row-major, as the article prints matrices. */
export type Mat3 = readonly [Vec3, Vec3, Vec3];

/**
 * A quaternion `[w, x, y, z]`, scalar first: the article's `(a, b, c, d)` of §3.4.
 * (three.js stores `x, y, z, w`.)
 */
export type Quat = readonly [number, number, number, number];

/** A point of the picture plane, `[u, v]`. */
export type Vec2 = readonly [number, number];

/** A coordinate axis of the global frame. */
export type Axis = 'X' | 'Y' | 'Z';

/** The six Tait–Bryan sequences: three different axes. */
export type TaitBryanOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';

/** The six proper Euler sequences: first and last axis the same. */
export type ProperEulerOrder = 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

/**
 * An Euler sequence, letters in the order the rotations are applied: the first letter's
 * rotation is done first.
 */
export type EulerOrder = TaitBryanOrder | ProperEulerOrder;

/**
 * `'extrinsic'`: about the fixed global axes (§3.2.1), `M = R3·R2·R1`.
 * `'intrinsic'`: about the object's own moving axes (§3.2.2), `M = R1·R2·R3`.
 */
export type EulerFrame = 'extrinsic' | 'intrinsic';

/** A rotation as a unit axis and an angle (radians) about it, right-handed. */
export interface AxisAngle {
  readonly axis: Vec3;
  readonly angle: Radians;
}

/** Every Euler angle triple that gives one matrix (see `matrixToEuler`). */
export interface EulerSolutions {
  readonly solutions: Vec3[];
  readonly gimbalLock: boolean;
}

/** All twelve Euler sequences, Tait–Bryan first. */
export const EULER_ORDERS: readonly EulerOrder[] = [
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZXZ',
  'ZYZ',
];

/** Both Euler frames. */
export const EULER_FRAMES: readonly EulerFrame[] = ['extrinsic', 'intrinsic'];

/**
 * 3×3 matrices, stored as three rows. The elementary rotations are the article's Eq 8:
 * active rotations, anticlockwise looking down the axis towards the origin.
 */
import type { Axis, Mat3, Radians, Vec3 } from './types';
import { checkFinite, checkMat3, checkVec3 } from './validate';

/** Eq 8, Mx: rotation by `angle` about the global x axis. */
export function rotationX(angle: Radians): Mat3 {
  checkFinite(angle, 'angle');
  return rotX(angle);
}

/** Eq 8, My: rotation by `angle` about the global y axis. */
export function rotationY(angle: Radians): Mat3 {
  checkFinite(angle, 'angle');
  return rotY(angle);
}

/** Eq 8, Mz: rotation by `angle` about the global z axis. */
export function rotationZ(angle: Radians): Mat3 {
  checkFinite(angle, 'angle');
  return rotZ(angle);
}

/** The matrix product a·b (apply b, then a). */
export function multiply(a: Mat3, b: Mat3): Mat3 {
  checkMat3(a, 'a');
  checkMat3(b, 'b');
  return mul3(a, b);
}

/** m·v. */
export function transform(m: Mat3, v: Vec3): Vec3 {
  checkMat3(m, 'm');
  checkVec3(v, 'v');
  return apply3(m, v);
}

/** mᵀ: for a rotation matrix, its inverse. */
export function transpose(m: Mat3): Mat3 {
  checkMat3(m, 'm');
  return transpose3(m);
}

/** det m: +1 for a rotation, −1 for a rotation combined with a reflection. */
export function determinant(m: Mat3): number {
  checkMat3(m, 'm');
  return det3(m);
}

/** The identity matrix. */
export const IDENTITY: Mat3 = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

// --- unchecked helpers for the core's own use -------------------------------------------

export function rotX(a: number): Mat3 {
  const c = Math.cos(a);
  const s = Math.sin(a);
  return [
    [1, 0, 0],
    [0, c, -s],
    [0, s, c],
  ];
}

export function rotY(a: number): Mat3 {
  const c = Math.cos(a);
  const s = Math.sin(a);
  return [
    [c, 0, s],
    [0, 1, 0],
    [-s, 0, c],
  ];
}

export function rotZ(a: number): Mat3 {
  const c = Math.cos(a);
  const s = Math.sin(a);
  return [
    [c, -s, 0],
    [s, c, 0],
    [0, 0, 1],
  ];
}

/** The elementary rotation about `axis`. */
export function rotAxis(axis: Axis, a: number): Mat3 {
  return axis === 'X' ? rotX(a) : axis === 'Y' ? rotY(a) : rotZ(a);
}

/** Index 0, 1, 2 of an axis letter. */
export function axisIndex(axis: Axis): 0 | 1 | 2 {
  return axis === 'X' ? 0 : axis === 'Y' ? 1 : 2;
}

/** The unit vector along an axis. */
export function axisVector(axis: Axis): Vec3 {
  return axis === 'X' ? [1, 0, 0] : axis === 'Y' ? [0, 1, 0] : [0, 0, 1];
}

export function mul3(a: Mat3, b: Mat3): Mat3 {
  const row = (r: Vec3): Vec3 => [
    r[0] * b[0][0] + r[1] * b[1][0] + r[2] * b[2][0],
    r[0] * b[0][1] + r[1] * b[1][1] + r[2] * b[2][1],
    r[0] * b[0][2] + r[1] * b[1][2] + r[2] * b[2][2],
  ];
  return [row(a[0]), row(a[1]), row(a[2])];
}

export function apply3(m: Mat3, v: Vec3): Vec3 {
  return [
    m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
    m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
    m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
  ];
}

export function transpose3(m: Mat3): Mat3 {
  return [
    [m[0][0], m[1][0], m[2][0]],
    [m[0][1], m[1][1], m[2][1]],
    [m[0][2], m[1][2], m[2][2]],
  ];
}

export function det3(m: Mat3): number {
  const [a, b, c] = m;
  return (
    a[0] * (b[1] * c[2] - b[2] * c[1]) -
    a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0])
  );
}

/** The matrix whose columns are a, b, c. */
export function fromColumns3(a: Vec3, b: Vec3, c: Vec3): Mat3 {
  return [
    [a[0], b[0], c[0]],
    [a[1], b[1], c[1]],
    [a[2], b[2], c[2]],
  ];
}

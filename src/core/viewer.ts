/**
 * The viewer of §2: an eye anywhere in the scene, turned by a yaw (towards +x) and tilted by a
 * pitch (looking up). Scene coordinates are the article's frame (x right, y up, z forward).
 */
import type { Radians, Vec3 } from './types';
import { checkFinite, checkVec3 } from './validate';

/**
 * The point p in the frame of a viewer at `eye`, turned right by `yaw` and looking up by
 * `pitch`: first the yaw about the vertical, then the pitch about the viewer's x axis. With
 * eye = (0, −h, 0) and yaw 0 this is Eq 5 as corrected (`lookUp(p, h, pitch)`).
 */
export function toViewer(p: Vec3, eye: Vec3, yaw: Radians, pitch: Radians): Vec3 {
  checkVec3(p, 'p');
  checkVec3(eye, 'eye');
  checkFinite(yaw, 'yaw');
  checkFinite(pitch, 'pitch');
  return toViewerUnchecked(p, eye, Math.cos(yaw), Math.sin(yaw), Math.cos(pitch), Math.sin(pitch));
}

/** A direction (not a point) in the viewer's frame: the rotation of `toViewer` alone. */
export function directionToViewer(d: Vec3, yaw: Radians, pitch: Radians): Vec3 {
  checkVec3(d, 'd');
  checkFinite(yaw, 'yaw');
  checkFinite(pitch, 'pitch');
  return toViewerUnchecked(
    d,
    [0, 0, 0],
    Math.cos(yaw),
    Math.sin(yaw),
    Math.cos(pitch),
    Math.sin(pitch),
  );
}

/** The inverse: a direction of the viewer's frame in scene coordinates. */
export function directionFromViewer(d: Vec3, yaw: Radians, pitch: Radians): Vec3 {
  checkVec3(d, 'd');
  const cy = Math.cos(yaw);
  const sy = Math.sin(yaw);
  const cp = Math.cos(pitch);
  const sp = Math.sin(pitch);
  // Undo the pitch, then the yaw.
  const y = d[1] * cp + d[2] * sp;
  const z = -d[1] * sp + d[2] * cp;
  return [d[0] * cy + z * sy, y, -d[0] * sy + z * cy];
}

/** Unchecked `toViewer` with the cosines and sines given (hot paths). */
export function toViewerUnchecked(
  p: Vec3,
  eye: Vec3,
  cy: number,
  sy: number,
  cp: number,
  sp: number,
): Vec3 {
  const qx = p[0] - eye[0];
  const qy = p[1] - eye[1];
  const qz = p[2] - eye[2];
  // Yaw: a point straight ahead after turning right by ψ, (sin ψ, 0, cos ψ), comes to +z.
  const x = qx * cy - qz * sy;
  const z1 = qx * sy + qz * cy;
  // Pitch: a point at elevation θ comes to the line of sight.
  return [x, qy * cp - z1 * sp, qy * sp + z1 * cp];
}

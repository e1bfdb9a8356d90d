/**
 * The recovered camera as JSON, for a 3-D program: the article's numbers (d, yaw, pitch, roll,
 * the principal point, in the picture's units) and the matching three.js `PerspectiveCamera`
 * (vertical field of view, aspect, and orientation as a quaternion [x, y, z, w]). The article's
 * frame is left-handed (x right, y up, z forward); three.js's is right-handed with the camera
 * looking down −z, so a direction (x, y, z) of the article is (x, y, −z) there.
 */
import type { Mat3, Vec2, Vec3 } from '../../core';
import { directionFromViewer, quatFromMatrix } from '../../core';
import { DEG } from '../../core/units';

export interface RecoveredCamera {
  readonly d: number;
  /** Degrees. */
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
  readonly principal: Vec2;
}

export interface CameraJson {
  readonly units: string;
  readonly d: number;
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
  readonly principal: Vec2;
  readonly horizontalFov: number;
  readonly threejs: {
    readonly fov: number;
    readonly aspect: number;
    readonly quaternion: readonly [number, number, number, number];
  };
}

/** The viewer's right, up and forward directions in the article's frame (roll included). */
export function viewerAxes(c: RecoveredCamera): { right: Vec3; up: Vec3; forward: Vec3 } {
  const r = c.roll * DEG;
  const cs = Math.cos(r);
  const sn = Math.sin(r);
  const yaw = c.yaw * DEG;
  const pitch = c.pitch * DEG;
  return {
    right: directionFromViewer([cs, sn, 0], yaw, pitch),
    up: directionFromViewer([-sn, cs, 0], yaw, pitch),
    forward: directionFromViewer([0, 0, 1], yaw, pitch),
  };
}

/**
 * The JSON of a recovered camera whose frame is `halfWidth` × `halfHeight` picture units on
 * either side of its centre.
 */
export function cameraJson(
  c: RecoveredCamera,
  frame: { halfWidth: number; halfHeight: number },
  units: string,
): CameraJson {
  const { right, up, forward } = viewerAxes(c);
  const flip = (v: Vec3): Vec3 => [v[0], v[1], -v[2]];
  const [rx, ux, bx] = [flip(right), flip(up), flip(forward).map((x) => -x) as unknown as Vec3];
  // Columns: the camera's x (right), y (up) and z (backwards) in three.js's world.
  const m: Mat3 = [
    [rx[0], ux[0], bx[0]],
    [rx[1], ux[1], bx[1]],
    [rx[2], ux[2], bx[2]],
  ];
  const [w, x, y, z] = quatFromMatrix(m);
  const round = (v: number) => Number(v.toPrecision(12)) + 0;
  return {
    units,
    d: round(c.d),
    yaw: round(c.yaw),
    pitch: round(c.pitch),
    roll: round(c.roll),
    principal: [round(c.principal[0]), round(c.principal[1])],
    horizontalFov: round((2 * Math.atan(frame.halfWidth / c.d)) / DEG),
    threejs: {
      fov: round((2 * Math.atan(frame.halfHeight / c.d)) / DEG),
      aspect: round(frame.halfWidth / frame.halfHeight),
      quaternion: [round(x), round(y), round(z), round(w)],
    },
  };
}

/**
 * A 3-D view's camera: how it starts (lit, looking at the origin) and how the keyboard moves it
 * (the equivalents of a drag and of Ctrl + wheel).
 */
import type { PerspectiveCamera, Scene } from 'three';
import { AmbientLight, DirectionalLight, Vector3 } from 'three';

/** The lights every view's scene has: a soft ambient light, a sun and a fill from below. */
export function addLights(scene: Scene): void {
  scene.add(new AmbientLight('#ffffff', 1.4));
  const sun = new DirectionalLight('#ffffff', 2.2);
  sun.position.set(3, 5, 4);
  scene.add(sun);
  const fill = new DirectionalLight('#ffffff', 0.8);
  fill.position.set(-4, -2, -3);
  scene.add(fill);
}

/** What the camera moves about, and how near and far it may go. */
export interface Orbit {
  readonly target: Vector3;
  readonly minDistance: number;
  readonly maxDistance: number;
}

/**
 * Moves `camera` towards (factor < 1) or away from the target. Returns false, moving nothing,
 * when that would take it nearer than `minDistance` or further than `maxDistance`.
 */
export function zoomCamera(camera: PerspectiveCamera, orbit: Orbit, factor: number): boolean {
  const offset = camera.position.clone().sub(orbit.target).multiplyScalar(factor);
  const len = offset.length();
  if (len < orbit.minDistance || len > orbit.maxDistance) return false;
  camera.position.copy(orbit.target).add(offset);
  return true;
}

/**
 * Orbits `camera` about the target by small angles (radians): `dAzimuth` about the vertical,
 * `dPolar` from it, the polar angle kept 0.05 rad from either pole (never over the top).
 */
export function orbitCamera(
  camera: PerspectiveCamera,
  orbit: Orbit,
  dAzimuth: number,
  dPolar: number,
): void {
  const offset = new Vector3().subVectors(camera.position, orbit.target);
  const r = offset.length();
  let az = Math.atan2(offset.x, offset.z) + dAzimuth;
  let pol = Math.acos(Math.max(-1, Math.min(1, offset.y / r))) + dPolar;
  pol = Math.max(0.05, Math.min(Math.PI - 0.05, pol));
  az = ((az + Math.PI) % (2 * Math.PI)) - Math.PI;
  offset.set(r * Math.sin(pol) * Math.sin(az), r * Math.cos(pol), r * Math.sin(pol) * Math.cos(az));
  camera.position.copy(orbit.target).add(offset);
  camera.lookAt(orbit.target);
}

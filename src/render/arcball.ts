/**
 * Arcball rotation (Shoemake, with Holroyd's hyperbolic sheet outside the ball so that drags
 * beyond its rim stay smooth): a drag across the view turns the object about the axis
 * perpendicular to the drag, in world coordinates.
 */
import { Quaternion, Vector3 } from 'three';
import type { Camera } from 'three';

/** The point of the arcball under (x, y), both in [−1, 1] across the ball's radius. */
export function arcballPoint(x: number, y: number): Vector3 {
  const d2 = x * x + y * y;
  const z = d2 <= 0.5 ? Math.sqrt(1 - d2) : 0.5 / Math.sqrt(d2);
  return new Vector3(x, y, z).normalize();
}

/** The world-frame turn that carries the ball point under `from` to the point under `to`. */
export function arcballTurn(
  camera: Camera,
  from: readonly [number, number],
  to: readonly [number, number],
): Quaternion {
  const a = arcballPoint(from[0], from[1]);
  const b = arcballPoint(to[0], to[1]);
  const inCamera = new Quaternion().setFromUnitVectors(a, b);
  // Conjugate by the camera's orientation: camera-frame axis → world-frame axis.
  const c = camera.quaternion;
  return c.clone().multiply(inCamera).multiply(c.clone().invert());
}

/** Pointer position as ball coordinates: the ball's radius is 45% of the smaller side. */
export function toBall(canvas: HTMLElement, clientX: number, clientY: number): [number, number] {
  const r = canvas.getBoundingClientRect();
  const radius = 0.45 * Math.min(r.width, r.height);
  return [
    (clientX - (r.left + r.width / 2)) / radius,
    -(clientY - (r.top + r.height / 2)) / radius,
  ];
}

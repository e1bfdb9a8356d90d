/**
 * The world of the rotation panel: the t, the global axes x, y, z (red, yellow, blue, §3.2),
 * the t's own axes u, v, w, and a faint unit sphere (Fig 14).
 */
import { Group, Mesh, MeshBasicMaterial, SphereGeometry } from 'three';
import type { Quat } from '../core';
import { Disposer, axisTriad } from './axes';
import { createT } from './tShape';
import type { View3D } from './view3d';

export interface RotationScene {
  /** The group that turns (the t with its axes u, v, w). */
  readonly body: Group;
  readonly sphere: Mesh;
  setRotation(q: Quat): void;
  dispose(): void;
}

export function createRotationScene(
  view: View3D,
  options: { bodyAxes?: boolean } = {},
): RotationScene {
  const disposer = new Disposer();
  const world = axisTriad(['x', 'y', 'z'], 1.7, disposer, 0.014);
  const body = new Group();
  const t = createT();
  disposer.add(t);
  body.add(t.group);
  if (options.bodyAxes ?? true) body.add(axisTriad(['u', 'v', 'w'], 1.25, disposer, 0.024, 0.85));
  const sphereGeometry = disposer.add(new SphereGeometry(1, 24, 12));
  const sphereMaterial = disposer.add(
    new MeshBasicMaterial({
      color: '#7a8fb8',
      wireframe: true,
      transparent: true,
      opacity: 0.09,
      depthWrite: false,
    }),
  );
  const sphere = new Mesh(sphereGeometry, sphereMaterial);
  view.scene.add(world, body, sphere);
  return {
    body,
    sphere,
    setRotation(q) {
      body.quaternion.set(q[1], q[2], q[3], q[0]); // three.js stores x, y, z, w
    },
    dispose() {
      view.scene.remove(world, body, sphere);
      disposer.dispose();
    },
  };
}

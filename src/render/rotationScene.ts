/**
 * The world of the rotation panel: the t, the global axes x, y, z (red, yellow, blue, §3.2),
 * the t's own axes u, v, w, and a faint unit sphere (Fig 14).
 */
import {
  BufferGeometry,
  CylinderGeometry,
  Group,
  Euler,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
} from 'three';
import type { Quat, Vec3 } from '../core';
import { Disposer, axisTriad } from './axes';
import { createT } from './tShape';
import type { View3D } from './view3d';

export interface RotationScene {
  /** The group that turns (the t with its axes u, v, w). */
  readonly body: Group;
  readonly sphere: Group;
  /** The rotation axis through the origin, with a handle where it meets the unit sphere. */
  readonly axisHandle: Mesh;
  setRotation(q: Quat): void;
  /** Shows the rotation axis (unit vector), or hides it (null). */
  setAxis(axis: Vec3 | null): void;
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
  // The sphere as a few circles (the equator, three meridians, two parallels) rather than a
  // wireframe mesh: as readable, and a tenth of the lines — they cost dearly without a GPU. All
  // six are one set of line segments: one draw.
  const N = 48;
  // The equator in the x–z plane, three meridians through ±y, the parallels at ±45°.
  const rings: Matrix4[] = [new Matrix4()];
  for (const turn of [0, Math.PI / 3, (2 * Math.PI) / 3])
    rings.push(new Matrix4().makeRotationFromEuler(new Euler(Math.PI / 2, turn, 0, 'YXZ')));
  for (const y of [-Math.SQRT1_2, Math.SQRT1_2])
    rings.push(
      new Matrix4().compose(
        new Vector3(0, y, 0),
        new Quaternion(),
        new Vector3(Math.SQRT1_2, 1, Math.SQRT1_2),
      ),
    );
  const points: Vector3[] = [];
  for (const m of rings)
    for (let i = 0; i < N; i++)
      for (const k of [i, i + 1]) {
        const a = (k / N) * 2 * Math.PI;
        points.push(new Vector3(Math.cos(a), 0, Math.sin(a)).applyMatrix4(m));
      }
  const sphereMaterial = disposer.add(
    new LineBasicMaterial({
      color: '#7a8fb8',
      transparent: true,
      opacity: 0.35,
      depthWrite: false,
    }),
  );
  const sphere = new Group();
  sphere.add(
    new LineSegments(disposer.add(new BufferGeometry().setFromPoints(points)), sphereMaterial),
  );
  const axisGroup = new Group();
  const axisLine = new Mesh(
    disposer.add(new CylinderGeometry(0.008, 0.008, 3.2, 8)),
    disposer.add(new MeshBasicMaterial({ color: '#1e8449', transparent: true, opacity: 0.8 })),
  );
  const axisHandle = new Mesh(
    disposer.add(new SphereGeometry(0.07, 20, 14)),
    disposer.add(new MeshBasicMaterial({ color: '#1e8449' })),
  );
  axisHandle.name = 'axis-handle';
  axisHandle.position.set(0, 1, 0);
  axisGroup.add(axisLine, axisHandle);
  view.scene.add(world, body, sphere, axisGroup);
  return {
    body,
    sphere,
    axisHandle,
    setRotation(q) {
      body.quaternion.set(q[1], q[2], q[3], q[0]); // three.js stores x, y, z, w
    },
    setAxis(axis) {
      axisGroup.visible = axis !== null;
      if (axis)
        axisGroup.quaternion.copy(
          new Quaternion().setFromUnitVectors(
            new Vector3(0, 1, 0),
            new Vector3(...axis).normalize(),
          ),
        );
    },
    dispose() {
      view.scene.remove(world, body, sphere, axisGroup);
      disposer.dispose();
    },
  };
}

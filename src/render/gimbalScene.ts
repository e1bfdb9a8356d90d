/**
 * A gimbal (§3.2.2) realising an Euler sequence: three nested rings, each pivoted on a diameter
 * along its rotation axis inside the ring around it, the t fixed inside the innermost. Intrinsic
 * sequences have the first rotation as the outer ring; extrinsic ones the last (M = R3·R2·R1).
 */
import {
  CylinderGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Quaternion,
  TorusGeometry,
  Vector3,
} from 'three';
import type { EulerFrame, EulerOrder, Vec3 } from '../core';
import { AXIS_COLORS, Disposer, arrow, label } from './axes';
import { createT } from './tShape';
import type { View3D } from './view3d';

const UNIT: Record<string, Vector3> = {
  X: new Vector3(1, 0, 0),
  Y: new Vector3(0, 1, 0),
  Z: new Vector3(0, 0, 1),
};
const COLOR: Record<string, string> = { X: AXIS_COLORS.x, Y: AXIS_COLORS.y, Z: AXIS_COLORS.z };
/** The rings' radii, outer to inner. */
export const RING_RADII = [1.95, 1.62, 1.3] as const;

export interface GimbalRing {
  /** Which rotation of the sequence (0, 1, 2) this ring applies. */
  readonly rotation: number;
  readonly mesh: Mesh;
  readonly group: Group;
  readonly material: MeshStandardMaterial;
}

export interface GimbalScene {
  /** Outer to inner. */
  readonly rings: readonly GimbalRing[];
  /** Sets the ring angles (radians, in application order). */
  setAngles(angles: Vec3): void;
  /** Highlights the rings of these rotations (aligned at lock). */
  highlight(rotations: readonly number[]): void;
  dispose(): void;
}

/** Gimbal order, outer ring first: the rotation indices. */
export function ringOrder(frame: EulerFrame): [number, number, number] {
  return frame === 'intrinsic' ? [0, 1, 2] : [2, 1, 0];
}

/**
 * The rings, outer to inner: the rotation each applies (`sequence`), the axis it turns about
 * (`pivots`) and the normal of the plane it lies in at rest (`normals`), as axis letters. Each
 * ring's plane holds its own pivot axis and the next ring's pivot (see module comment). Pure:
 * the build's first picture of the gimbal (scripts/firstPictures3d.ts) draws from it too.
 */
export function ringPlanes(
  order: EulerOrder,
  frame: EulerFrame,
): { sequence: [number, number, number]; pivots: string[]; normals: string[] } {
  const sequence = ringOrder(frame);
  const pivots = sequence.map((i) => order[i]!);
  const other = (a: string, b: string) => ['X', 'Y', 'Z'].find((l) => l !== a && l !== b)!;
  const normals =
    order[0] === order[2]
      ? [0, 1, 2].map(() => other(pivots[0]!, pivots[1]!))
      : [pivots[2]!, pivots[0]!, pivots[1]!];
  return { sequence, pivots, normals };
}

export function createGimbalScene(view: View3D, order: EulerOrder, frame: EulerFrame): GimbalScene {
  const disposer = new Disposer();
  const planes = ringPlanes(order, frame);
  const { sequence } = planes;
  const letters = planes.pivots;
  const normals = planes.normals.map((l) => UNIT[l]!);

  const stand = new Group();
  const pinGeo = disposer.add(new CylinderGeometry(0.035, 0.035, 0.34, 12));
  const standMat = disposer.add(
    new MeshStandardMaterial({ color: '#8d8a82', metalness: 0.3, roughness: 0.6 }),
  );
  for (const s of [1, -1]) {
    const pin = new Mesh(pinGeo, standMat);
    pin.quaternion.setFromUnitVectors(new Vector3(0, 1, 0), UNIT[letters[0]!]!);
    pin.position.copy(UNIT[letters[0]!]!).multiplyScalar(s * (RING_RADII[0]! + 0.18));
    stand.add(pin);
  }
  view.scene.add(stand);
  // The world's axes, fixed while the rings turn, so that "about z" can be seen.
  const worldAxes = new Group();
  for (const [letter, colour] of [
    ['X', AXIS_COLORS.x],
    ['Y', AXIS_COLORS.y],
    ['Z', AXIS_COLORS.z],
  ] as const)
    worldAxes.add(
      arrow(
        UNIT[letter]!.clone(),
        RING_RADII[0]! + 0.5,
        colour,
        letter.toLowerCase(),
        disposer,
        0.012,
        0.7,
      ),
    );
  view.scene.add(worldAxes);
  // A ring is easy to take: an unseen, thicker ring around each one answers the pointer.
  const hitMaterial = disposer.add(
    new MeshBasicMaterial({ transparent: true, opacity: 0, depthWrite: false, colorWrite: false }),
  );

  const rings: GimbalRing[] = [];
  let parent: Group = stand;
  sequence.forEach((rotation, k) => {
    const group = new Group();
    parent.add(group);
    const material = disposer.add(
      new MeshStandardMaterial({ color: COLOR[letters[k]!]!, roughness: 0.45, metalness: 0.15 }),
    );
    const torus = disposer.add(new TorusGeometry(RING_RADII[k]!, 0.055, 14, 96));
    const shown = new Mesh(torus, material);
    shown.quaternion.setFromUnitVectors(new Vector3(0, 0, 1), normals[k]!);
    group.add(shown);
    const mesh = new Mesh(
      disposer.add(new TorusGeometry(RING_RADII[k]!, 0.17, 8, 64)),
      hitMaterial,
    );
    mesh.name = `ring-${rotation}`;
    mesh.quaternion.copy(shown.quaternion);
    group.add(mesh);
    // Pins of the next ring (or the t's mount) on this ring.
    if (k < 2) {
      const nextAxis = UNIT[letters[k + 1]!]!;
      for (const s of [1, -1]) {
        const pin = new Mesh(pinGeo, material);
        pin.quaternion.setFromUnitVectors(new Vector3(0, 1, 0), nextAxis);
        pin.position.copy(nextAxis).multiplyScalar(s * (RING_RADII[k + 1]! + 0.17));
        group.add(pin);
      }
    }
    const tag = label(`${rotation + 1}`, COLOR[letters[k]!]!, disposer, 0.46, true);
    tag.position.copy(
      new Vector3()
        .crossVectors(normals[k]!, UNIT[letters[k]!]!)
        .multiplyScalar(RING_RADII[k]! + 0.22),
    );
    group.add(tag);
    rings.push({ rotation, mesh, group, material });
    parent = group;
  });
  const t = createT();
  disposer.add(t);
  t.group.scale.setScalar(0.62);
  parent.add(t.group);

  const q = new Quaternion();
  return {
    rings,
    setAngles(angles) {
      rings.forEach((ring, k) => {
        ring.group.quaternion.copy(q.setFromAxisAngle(UNIT[letters[k]!]!, angles[ring.rotation]!));
      });
    },
    highlight(rotations) {
      for (const ring of rings) {
        const on = rotations.includes(ring.rotation);
        ring.material.emissive.set(on ? '#ff2bd6' : '#000000');
        ring.material.emissiveIntensity = on ? 0.65 : 0;
      }
    },
    dispose() {
      view.scene.remove(stand);
      view.scene.remove(worldAxes);
      disposer.dispose();
    },
  };
}

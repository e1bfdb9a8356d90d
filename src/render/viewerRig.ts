/**
 * The viewer in the 3-D overview of §2 (Fig 5): the eye at O, the line of sight, the picture
 * plane as a framed pane at distance d, the viewer's horizon plane, and Dürer's strings (Fig 1)
 * from chosen points to the eye, marked where they pierce the pane. Handles: the eye, the aim
 * (a point on the line of sight) and the pane's centre.
 */
import {
  BufferGeometry,
  CircleGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  PlaneGeometry,
  SphereGeometry,
} from 'three';
import type { Vec3 } from '../core';
import { directionFromViewer } from '../core';
import { Disposer } from './axes';
import { toThree } from './worldMeshes';

export interface ViewerRigState {
  readonly eye: Vec3;
  readonly yaw: number; // radians
  readonly pitch: number; // radians
  readonly d: number;
  readonly halfWidth: number; // of the pane, in scene units
  readonly strings: readonly Vec3[];
  /** Two eyes (§1): each with its own strings, red to the left eye and cyan to the right. */
  readonly eyes?: { readonly left: Vec3; readonly right: Vec3 } | null;
}

export interface ViewerRig {
  readonly group: Group;
  readonly eyeHandle: Mesh;
  readonly aimHandle: Mesh;
  readonly paneHandle: Mesh;
  update(s: ViewerRigState): void;
  dispose(): void;
}

/** Distance of the aim handle from the eye. */
export const AIM_DISTANCE = 2.5;

export function createViewerRig(): ViewerRig {
  const d = new Disposer();
  const group = new Group();
  const handle = (color: string, r: number, name: string) => {
    const m = new Mesh(
      d.add(new SphereGeometry(r, 20, 14)),
      d.add(new MeshBasicMaterial({ color })),
    );
    m.name = name;
    return m;
  };
  const eyeHandle = handle('#111111', 0.16, 'eye');
  const aimHandle = handle('#2e9d4a', 0.12, 'aim');
  const paneHandle = handle('#2f6fd6', 0.1, 'pane');
  const pane = new Mesh(
    d.add(new PlaneGeometry(1, 1)),
    d.add(
      new MeshBasicMaterial({
        color: '#9ec1f0',
        transparent: true,
        opacity: 0.28,
        side: DoubleSide,
        depthWrite: false,
      }),
    ),
  );
  const horizon = new Mesh(
    d.add(new CircleGeometry(30, 64)),
    d.add(
      new MeshBasicMaterial({
        color: '#2e9d4a',
        transparent: true,
        opacity: 0.07,
        side: DoubleSide,
        depthWrite: false,
      }),
    ),
  );
  const lineGeo = d.add(new BufferGeometry());
  const lines = new LineSegments(lineGeo, d.add(new LineBasicMaterial({ color: '#333333' })));
  const stringGeo = d.add(new BufferGeometry());
  const strings = new LineSegments(stringGeo, d.add(new LineBasicMaterial({ color: '#d1432f' })));
  const hits = new Group();
  const hitGeo = d.add(new SphereGeometry(0.05, 10, 8));
  const hitMat = d.add(new MeshBasicMaterial({ color: '#d1432f' }));
  // Two eyes: a small ball for each and a string from every point to each eye.
  const eyeBall = (color: string) =>
    new Mesh(d.add(new SphereGeometry(0.06, 16, 12)), d.add(new MeshBasicMaterial({ color })));
  const leftEye = eyeBall('#e0201b');
  const rightEye = eyeBall('#00a8b5');
  const leftGeo = d.add(new BufferGeometry());
  const rightGeo = d.add(new BufferGeometry());
  const leftStrings = new LineSegments(leftGeo, d.add(new LineBasicMaterial({ color: '#e0201b' })));
  const rightStrings = new LineSegments(
    rightGeo,
    d.add(new LineBasicMaterial({ color: '#00a8b5' })),
  );
  leftEye.name = 'left eye';
  rightEye.name = 'right eye';
  const twoEyes = new Group();
  twoEyes.add(leftEye, rightEye, leftStrings, rightStrings);
  group.add(eyeHandle, aimHandle, paneHandle, pane, horizon, lines, strings, hits, twoEyes);

  return {
    group,
    eyeHandle,
    aimHandle,
    paneHandle,
    update(s) {
      const axes = [
        directionFromViewer([1, 0, 0], s.yaw, s.pitch),
        directionFromViewer([0, 1, 0], s.yaw, s.pitch),
        directionFromViewer([0, 0, 1], s.yaw, s.pitch),
      ];
      const at = (x: number, y: number, z: number): Vec3 =>
        [0, 1, 2].map(
          (i) => s.eye[i]! + x * axes[0]![i]! + y * axes[1]![i]! + z * axes[2]![i]!,
        ) as unknown as Vec3;
      eyeHandle.position.copy(toThree(s.eye));
      aimHandle.position.copy(toThree(at(0, 0, AIM_DISTANCE)));
      paneHandle.position.copy(toThree(at(0, 0, s.d)));
      const hw = s.halfWidth;
      const hh = hw * 0.75;
      const corners = [at(-hw, -hh, s.d), at(hw, -hh, s.d), at(hw, hh, s.d), at(-hw, hh, s.d)];
      // The pane: a plane through its centre, facing the eye.
      pane.position.copy(toThree(at(0, 0, s.d)));
      pane.scale.set(2 * hw, 2 * hh, 1);
      pane.lookAt(toThree(s.eye));
      // The horizon plane of the viewer: through the eye, containing the line of sight and x.
      horizon.position.copy(toThree(s.eye));
      horizon.lookAt(toThree(at(0, 1, 0)));
      // The frame, the line of sight, and lines from the eye to the frame's corners.
      const seg: number[] = [];
      const add = (a: Vec3, b: Vec3) => {
        const p = toThree(a);
        const q = toThree(b);
        seg.push(p.x, p.y, p.z, q.x, q.y, q.z);
      };
      for (let i = 0; i < 4; i++) add(corners[i]!, corners[(i + 1) % 4]!);
      for (const c of corners) add(s.eye, c);
      add(s.eye, at(0, 0, AIM_DISTANCE));
      lineGeo.setAttribute('position', new Float32BufferAttribute(seg, 3));
      // Dürer's strings: from each point to the eye, and where they cross the pane.
      const str: number[] = [];
      hits.clear();
      for (const p of s.strings) {
        const q = toThree(p);
        const e = toThree(s.eye);
        str.push(q.x, q.y, q.z, e.x, e.y, e.z);
        const rel: Vec3 = [p[0] - s.eye[0], p[1] - s.eye[1], p[2] - s.eye[2]];
        const along = rel[0] * axes[2]![0] + rel[1] * axes[2]![1] + rel[2] * axes[2]![2];
        if (along > s.d) {
          const t = s.d / along;
          const m = new Mesh(hitGeo, hitMat);
          m.position.copy(
            toThree([s.eye[0] + t * rel[0], s.eye[1] + t * rel[1], s.eye[2] + t * rel[2]]),
          );
          hits.add(m);
        }
      }
      stringGeo.setAttribute('position', new Float32BufferAttribute(str, 3));
      // Two eyes: their strings replace the one eye's.
      twoEyes.visible = !!s.eyes;
      strings.visible = !s.eyes;
      if (s.eyes) {
        leftEye.position.copy(toThree(s.eyes.left));
        rightEye.position.copy(toThree(s.eyes.right));
        const to = (eye: Vec3): number[] =>
          s.strings.flatMap((p) => {
            const q = toThree(p);
            const e = toThree(eye);
            return [q.x, q.y, q.z, e.x, e.y, e.z];
          });
        leftGeo.setAttribute('position', new Float32BufferAttribute(to(s.eyes.left), 3));
        rightGeo.setAttribute('position', new Float32BufferAttribute(to(s.eyes.right), 3));
      }
    },
    dispose: () => d.dispose(),
  };
}

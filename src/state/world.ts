/**
 * What stands in the 3-D world for a state (the `scene` key), in the article's frame, and the
 * viewer's own frame for it. Shared by the picture, the scene overview and the solid views.
 */
import type { Polyline, Quat, SceneCircle, Vec3 } from '../core';
import {
  archesScene,
  directionToViewer,
  figure6Boxes,
  quatRotate,
  tOutlinePoints,
  toViewer,
  wheelScene,
} from '../core';
import type { LabState } from './keys';
import { DEG } from '../core/units';

export interface World {
  readonly lines: Polyline[];
  readonly circles: SceneCircle[];
  /** Named points (Table 1's corners), for tables, rays and highlighting. */
  readonly corners: { readonly id: string; readonly label: string; readonly p: Vec3 }[];
  /** Families of parallel edges, for vanishing points (Eq 3). */
  readonly directions: {
    readonly id: string;
    readonly label: string;
    readonly dir: Vec3;
    readonly color: string;
  }[];
}

/** Where the t stands in the `t` scene, turned by the shared rotation. */
export const T_PLACE: Vec3 = [0, 0, 4];

export function worldOf(state: LabState, rotation: Quat): World {
  switch (state.scene) {
    case 'boxes': {
      const boxes = figure6Boxes();
      const lines: Polyline[] = boxes.flatMap((b) =>
        b.edges.map(([i, j]) => ({
          points: [b.corners[i]!, b.corners[j]!],
          closed: false,
          color: b.color,
          width: 2,
        })),
      );
      const blue = boxes.find((b) => b.name === 'blue')!;
      const corners = blue.corners
        .slice(0, 4)
        .map((p, i) => ({ id: `blue-${i + 1}`, label: `blue top ${i + 1}`, p }));
      const directions = boxes.flatMap((b) =>
        b.directions.map((dir, k) => ({
          id: `${b.name}-${k}`,
          label: `${b.name} ${['right-hand edges', 'left-hand edges', 'verticals'][k]}`,
          dir,
          color: b.color,
        })),
      );
      return { lines, circles: [], corners, directions };
    }
    case 'arches': {
      const a = archesScene();
      return {
        lines: a.lines,
        circles: a.circles,
        corners: [],
        directions: [{ id: 'depth', label: 'receding lines', dir: [0, 0, 1], color: '#8a5a2b' }],
      };
    }
    case 'wheels': {
      const w = wheelScene(state.wheel);
      const axle = w.circles[0]!.normal;
      return {
        lines: w.lines,
        circles: w.circles,
        corners: [],
        directions: [{ id: 'axle', label: 'the axle', dir: axle, color: '#b3261e' }],
      };
    }
    case 't': {
      const outline = tOutlinePoints();
      const depth = 0.28;
      const place = (x: number, y: number, z: number): Vec3 => {
        const r = quatRotate(rotation, [x, y, z]);
        return [r[0] + T_PLACE[0], r[1] + T_PLACE[1], r[2] + T_PLACE[2]];
      };
      const front = outline.map(([x, y]) => place(x, y, depth / 2));
      const back = outline.map(([x, y]) => place(x, y, -depth / 2));
      const lines: Polyline[] = [
        { points: [...front, front[0]!], closed: true, color: '#f08a24', width: 2.5 },
        { points: [...back, back[0]!], closed: true, color: '#6a4fc2', width: 1.5 },
        ...outline
          .filter((_, i) => i % 4 === 0)
          .map((_, k) => ({
            points: [front[k * 4]!, back[k * 4]!],
            closed: false,
            color: '#b8b2a4',
          })),
      ];
      return { lines, circles: [], corners: [], directions: [] };
    }
  }
}

/** The viewer's transform of a state: scene point → viewer frame, and direction → viewer frame. */
export function viewerOf(state: LabState): {
  toView: (p: Vec3) => Vec3;
  dirToView: (d: Vec3) => Vec3;
} {
  const yaw = state.yaw * DEG;
  const pitch = state.pitch * DEG;
  return {
    toView: (p) => toViewer(p, state.eye, yaw, pitch),
    dirToView: (d) => directionToViewer(d, yaw, pitch),
  };
}

/**
 * Where each panel's 3-D view starts: the camera's position, the point it looks at and its
 * vertical field of view in degrees. The panels open their views here (render/view3d.ts), and
 * the build's first pictures of them (scripts/firstPictures3d.ts) are drawn through the same
 * cameras, so a placeholder's picture and the view that replaces it agree.
 */
import type { Vec3 } from '../core';

export interface ViewCamera {
  readonly position: Vec3;
  readonly target: Vec3;
  readonly fov: number;
}

export const VIEW_CAMERAS = {
  // A little further back than View3D's default, so that the label of the world's y axis, the
  // highest thing in the picture, stays inside the view.
  rotation: { position: [2.97, 2.2, 4.4], target: [0, 0, 0], fov: 40 },
  // Far enough back that the world y axis and its label, the highest things, stay in the view.
  gimbal: { position: [4.4, 3.15, 5.9], target: [0, 0, 0], fov: 40 },
  compose: { position: [2.75, 2.35, 4.1], target: [0, 0, 0], fov: 40 },
  // Above and beside the eye, looking down at the boxes ahead of it (three.js's −z).
  scene: { position: [11, 9, 6], target: [0, -0.5, -5], fov: 45 },
} as const satisfies Record<string, ViewCamera>;

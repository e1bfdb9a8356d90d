/**
 * What the 3-D views' first pictures (scripts/firstPictures3d.ts) are made of: arrows for axes,
 * the extruded t, circles in space, and faces shaded by the views' sun; the views' colours.
 */
import type { Quat, Vec3 } from '../src/core';
import { dot, normalize, quatRotate, tOutlinePoints } from '../src/core';
import type { Seen, Vec2, Sketch } from './firstPictureSketch';
import { pathThrough } from './firstPictureSketch';
import { AXIS_COLORS } from '../src/render/axes';
import { T_COLORS } from '../src/render/tShape';

export const W = 400;
export const H = 300;
/** The views' own colours: the axes' and the t's faces'. */
export const AXIS = AXIS_COLORS;
const T = T_COLORS;
/** Where the sun is (render/viewCamera.ts), for the shade of a face. */
const SUN = normalize([3, 5, 4]);

export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];

export type Camera = (p: Vec3) => Seen;

/** A face's fill: its colour, darkened as it turns from the sun (three shades). */
export function shade(hex: string, normal: Vec3): string {
  const light = Math.max(0, dot(normalize(normal), SUN));
  const k = [0.72, 0.86, 1][Math.min(2, Math.floor(light * 3))]!;
  const c = [1, 3, 5].map((i) => Math.round(parseInt(hex.slice(i, i + 2), 16) * k));
  return `#${c.map((x) => x.toString(16).padStart(2, '0')).join('')}`;
}

/**
 * An arrow from the origin along `dir`, `length` long, with its letter just beyond the tip; its
 * shaft drawn from `from` along it (the part nearer the origin hidden inside a shape).
 */
export function arrow(
  sketch: Sketch,
  cam: Camera,
  dir: Vec3,
  length: number,
  color: string,
  letter: string,
  width: number,
  opacity = 1,
  from = 0,
): void {
  const a = cam(scale(dir, from)).at;
  const tip = cam(scale(dir, length)).at;
  const dx = tip[0] - a[0];
  const dy = tip[1] - a[1];
  const n = Math.hypot(dx, dy) || 1;
  const [ux, uy] = [dx / n, dy / n];
  const head = 4 * width + 6;
  const base: Vec2 = [tip[0] - ux * head, tip[1] - uy * head];
  const half = head * 0.38;
  sketch.path(pathThrough([a, base]), { stroke: color, width, opacity });
  sketch.path(
    pathThrough(
      [tip, [base[0] - uy * half, base[1] + ux * half], [base[0] + uy * half, base[1] - ux * half]],
      true,
    ),
    { fill: color, opacity },
  );
  sketch.text(letter, cam(scale(dir, length + 0.2)).at, { fill: color, size: 16, italic: true });
}

/** A flat face as the eye sees it: how far its middle lies, its corners, its shaded fill. */
export interface Face {
  readonly depth: number;
  readonly points: readonly Vec2[];
  readonly fill: string;
}

/** The face with these corners and outward `normal`, in `color`; null when it faces away. */
export function facingFace(
  cam: Camera,
  eye: Vec3,
  corners: readonly Vec3[],
  normal: Vec3,
  color: string,
): Face | null {
  const middle = scale(corners.reduce(add), 1 / corners.length);
  if (dot(normal, sub(eye, middle)) <= 0) return null;
  return {
    depth: cam(middle).depth,
    points: corners.map((c) => cam(c).at),
    fill: shade(color, normal),
  };
}

/** Faces far to near (a painter's order), each stroked in its fill to close the seams. */
export function drawFaces(sketch: Sketch, faces: readonly Face[]): void {
  for (const f of [...faces].sort((a, b) => b.depth - a.depth))
    sketch.path(pathThrough(f.points, true), { fill: f.fill, stroke: f.fill, width: 0.5 });
}

/** The extruded t (render/tShape.ts), turned by `q`, scaled by `size`: sides, then the near lid. */
export function drawT(
  sketch: Sketch,
  cam: Camera,
  eye: Vec3,
  q: Quat,
  size = 1,
  depth = 0.28,
): void {
  const outline = tOutlinePoints();
  const at = (p: readonly [number, number], z: number): Vec3 =>
    quatRotate(q, [p[0] * size, p[1] * size, z * size]);
  const half = depth / 2;
  const faces: Face[] = [];
  outline.forEach((p, i) => {
    const next = outline[(i + 1) % outline.length]!;
    // Counter-clockwise in the t's plane: the outward normal is (dy, −dx).
    const normal = quatRotate(q, [next[1] - p[1], -(next[0] - p[0]), 0]);
    const corners = [at(p, half), at(next, half), at(next, -half), at(p, -half)];
    const face = facingFace(cam, eye, corners, normal, T.side);
    if (face) faces.push(face);
  });
  drawFaces(sketch, faces);
  const front = quatRotate(q, [0, 0, 1]);
  const frontFacing = dot(front, sub(eye, at([0, 0], half))) > 0;
  const lid = outline.map((p) => cam(at(p, frontFacing ? half : -half)).at);
  const color = frontFacing ? T.front : T.back;
  sketch.path(pathThrough(lid, true), {
    fill: shade(color, frontFacing ? front : scale(front, -1)),
  });
}

/** A circle of `radius` about `centre` in the plane spanned by `a` and `b` (unit, orthogonal). */
export function circle3(centre: Vec3, a: Vec3, b: Vec3, radius: number, steps = 72): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i <= steps; i++) {
    const t = (2 * Math.PI * i) / steps;
    out.push(add(centre, add(scale(a, radius * Math.cos(t)), scale(b, radius * Math.sin(t)))));
  }
  return out;
}

/**
 * The article's scenes as pure geometry in the viewer frame of §2 (eye at the origin, x right,
 * y up, z forward). Renderers and the picture panel draw these; tests check their projections
 * against the article's tables.
 */
import type { Vec3 } from './types';

/** A box: its eight corners and its twelve edges as pairs of corner indices. */
export interface Box {
  readonly name: string;
  readonly color: string;
  /** Corners 0–3: the top face, in order; 4–7: the bottom face, below 0–3. */
  readonly corners: readonly Vec3[];
  readonly edges: readonly (readonly [number, number])[];
  /** Unit directions of the box's three families of edges (for vanishing points, Eq 3). */
  readonly directions: readonly Vec3[];
}

const BOX_EDGES: readonly (readonly [number, number])[] = [
  [0, 1],
  [1, 2],
  [2, 3],
  [3, 0],
  [4, 5],
  [5, 6],
  [6, 7],
  [7, 4],
  [0, 4],
  [1, 5],
  [2, 6],
  [3, 7],
];

/**
 * A box standing upright on the horizontal: top face at height `top`, `height` tall, its
 * top face spanned from the corner `corner` (x, z) by `length` along `alongDir` and `width`
 * along `acrossDir` (both horizontal unit vectors).
 */
function uprightBox(
  name: string,
  color: string,
  corner: readonly [number, number],
  top: number,
  height: number,
  along: Vec3,
  length: number,
  across: Vec3,
  width: number,
): Box {
  const [x0, z0] = corner;
  const a: Vec3 = [x0, top, z0];
  const b: Vec3 = [x0 + along[0] * length, top, z0 + along[2] * length];
  const c: Vec3 = [b[0] + across[0] * width, top, b[2] + across[2] * width];
  const d: Vec3 = [x0 + across[0] * width, top, z0 + across[2] * width];
  const topFace = [a, b, c, d];
  const bottom = topFace.map((p): Vec3 => [p[0], top - height, p[2]]);
  return {
    name,
    color,
    corners: [...topFace, ...bottom],
    edges: BOX_EDGES,
    directions: [along, across, [0, 1, 0]],
  };
}

const c30 = Math.cos(Math.PI / 6);
const s30 = Math.sin(Math.PI / 6);

/**
 * The three boxes of Fig 6 (§2.1, W4):
 * - green, face-on (1-point perspective): x from −3 to −1, y from −0.5 to 1, z from 5 to 6;
 * - blue: a 1 m square top 1 m below eye level, 1.5 m tall, turned 30°, nearest vertical
 *   edge at x = 1, z = 4 — its top corners are Table 1's;
 * - red: a 1 m × 0.5 m top, 0.5 m tall, bottom 2 m above eye level, turned 30°, nearest edge
 *   at x = −1, z = 3. The article does not say which way it is turned; here it mirrors the
 *   blue box, its long side receding to the left.
 */
export function figure6Boxes(): Box[] {
  const green: Box = {
    name: 'green',
    color: '#2e9d4a',
    corners: [
      [-3, 1, 5],
      [-1, 1, 5],
      [-1, 1, 6],
      [-3, 1, 6],
      [-3, -0.5, 5],
      [-1, -0.5, 5],
      [-1, -0.5, 6],
      [-3, -0.5, 6],
    ],
    edges: BOX_EDGES,
    directions: [
      [1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
  };
  const blue = uprightBox('blue', '#2f6fd6', [1, 4], -1, 1.5, [c30, 0, s30], 1, [-s30, 0, c30], 1);
  const red = uprightBox(
    'red',
    '#d1432f',
    [-1, 3],
    2.5,
    0.5,
    [-c30, 0, s30],
    1,
    [s30, 0, c30],
    0.5,
  );
  return [green, blue, red];
}

/** A polyline of the scene, to be projected edge by edge. */
export interface Polyline {
  readonly points: readonly Vec3[];
  readonly closed: boolean;
  readonly color: string;
  readonly width?: number;
  /** A name for linking (e.g. a circle to analyse, a box's edge). */
  readonly id?: string;
}

/** A circle of the scene (an arch, an inlay, a wheel): centre, unit normal, radius. */
export interface SceneCircle {
  readonly id: string;
  readonly centre: Vec3;
  readonly normal: Vec3;
  readonly radius: number;
}

/** Points of the circle of radius r about `centre` in the plane with unit normal n, from angle a0 to a1. */
export function circlePoints(
  centre: Vec3,
  n: Vec3,
  r: number,
  a0 = 0,
  a1 = 2 * Math.PI,
  steps = 64,
): Vec3[] {
  const helper: Vec3 = Math.abs(n[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  // e1 ⊥ n, e2 = n × e1.
  let e1: Vec3 = [
    n[1] * helper[2] - n[2] * helper[1],
    n[2] * helper[0] - n[0] * helper[2],
    n[0] * helper[1] - n[1] * helper[0],
  ];
  const l = Math.hypot(...e1);
  e1 = [e1[0] / l, e1[1] / l, e1[2] / l];
  const e2: Vec3 = [
    n[1] * e1[2] - n[2] * e1[1],
    n[2] * e1[0] - n[0] * e1[2],
    n[0] * e1[1] - n[1] * e1[0],
  ];
  const out: Vec3[] = [];
  for (let i = 0; i <= steps; i++) {
    const a = a0 + ((a1 - a0) * i) / steps;
    const c = Math.cos(a);
    const s = Math.sin(a);
    out.push([
      centre[0] + r * (c * e1[0] + s * e2[0]),
      centre[1] + r * (c * e1[1] + s * e2[1]),
      centre[2] + r * (c * e1[2] + s * e2[2]),
    ]);
  }
  return out;
}

/**
 * The arcades of Figs 9 and 23 (W14): two rows of six semicircular arches of 8 units diameter,
 * each circle's centre at eye level (y = 0) in the vertical planes x = ±7, on pillars down to a
 * floor at y = −3, with circular inlays of radius 2.5 on the floor between the rows.
 * Each arch's centre lies in the plane through the eye normal to the arch (y = 0), as the
 * construction of Fig 8 needs.
 */
export function archesScene(): { lines: Polyline[]; circles: SceneCircle[] } {
  const lines: Polyline[] = [];
  const circles: SceneCircle[] = [];
  const floor = -3;
  for (const x of [-7, 7]) {
    for (let k = 0; k < 6; k++) {
      const z = 10 + 8 * k;
      const id = `arch-${x < 0 ? 'L' : 'R'}${k + 1}`;
      // Upper half of the circle in the plane x = const: from the front pillar over the top to the back.
      const pts: Vec3[] = [];
      for (let i = 0; i <= 48; i++) {
        const a = Math.PI - (Math.PI * i) / 48;
        pts.push([x, 4 * Math.sin(a), z + 4 * Math.cos(a)]);
      }
      lines.push({ points: pts, closed: false, color: '#8a5a2b', width: 2, id });
      circles.push({ id, centre: [x, 0, z], normal: [1, 0, 0], radius: 4 });
      lines.push({
        points: [
          [x, 0, z - 4],
          [x, floor, z - 4],
        ],
        closed: false,
        color: '#8a5a2b',
        width: 2,
      });
    }
    lines.push({
      points: [
        [x, 0, 54],
        [x, floor, 54],
      ],
      closed: false,
      color: '#8a5a2b',
      width: 2,
    });
    lines.push({
      points: [
        [x, floor, 6],
        [x, floor, 54],
      ],
      closed: false,
      color: '#9a9386',
    });
  }
  for (let k = 0; k < 6; k++) {
    const centre: Vec3 = [0, floor, 10 + 8 * k];
    const id = `inlay-${k + 1}`;
    lines.push({
      points: circlePoints(centre, [0, 1, 0], 2.5, 0, 2 * Math.PI, 72),
      closed: true,
      color: '#2f6fd6',
      width: 2,
      id,
    });
    circles.push({ id, centre, normal: [0, 1, 0], radius: 2.5 });
  }
  for (const z of [6, 54])
    lines.push({
      points: [
        [-7, floor, z],
        [7, floor, z],
      ],
      closed: false,
      color: '#9a9386',
    });
  return { lines, circles };
}

/** A wheel of radius r on an axle: its placement (degrees): centre x, y, z, axle yaw and tilt. */
export function wheelScene(
  placement: readonly [number, number, number, number, number],
  r = 0.6,
): {
  lines: Polyline[];
  circles: SceneCircle[];
  axle: readonly [Vec3, Vec3];
} {
  const [x, y, z, yawDeg, tiltDeg] = placement;
  const yaw = (yawDeg * Math.PI) / 180;
  const tilt = (tiltDeg * Math.PI) / 180;
  // The axle's direction: horizontal at yaw 0 along +x, turned about the vertical, then tilted up.
  const n: Vec3 = [Math.cos(tilt) * Math.cos(yaw), Math.sin(tilt), Math.cos(tilt) * Math.sin(yaw)];
  const c: Vec3 = [x, y, z];
  const rim = circlePoints(c, n, r, 0, 2 * Math.PI, 96);
  const lines: Polyline[] = [
    { points: rim, closed: true, color: '#222222', width: 2.5, id: 'wheel' },
  ];
  for (let k = 0; k < 6; k++) {
    const p = circlePoints(c, n, r, (k * Math.PI) / 3, (k * Math.PI) / 3, 1)[0]!;
    lines.push({ points: [c, p], closed: false, color: '#777777' });
  }
  const a0: Vec3 = [c[0] - 1.2 * n[0], c[1] - 1.2 * n[1], c[2] - 1.2 * n[2]];
  const a1: Vec3 = [c[0] + 0.25 * n[0], c[1] + 0.25 * n[1], c[2] + 0.25 * n[2]];
  lines.push({ points: [a0, a1], closed: false, color: '#b3261e', width: 3, id: 'axle' });
  return { lines, circles: [{ id: 'wheel', centre: c, normal: n, radius: r }], axle: [a0, a1] };
}

/** The outline of the letter t (Figs 16, 20) in its own x–y plane, counter-clockwise. */
export function tOutlinePoints(): [number, number][] {
  const pts: [number, number][] = [];
  const quad = (
    p0: [number, number],
    c: [number, number],
    p1: [number, number],
    steps = 10,
  ): void => {
    for (let i = 1; i <= steps; i++) {
      const t = i / steps;
      pts.push([
        (1 - t) * (1 - t) * p0[0] + 2 * (1 - t) * t * c[0] + t * t * p1[0],
        (1 - t) * (1 - t) * p0[1] + 2 * (1 - t) * t * c[1] + t * t * p1[1],
      ]);
    }
  };
  pts.push([-0.16, 1.0], [-0.16, 0.6], [-0.46, 0.6], [-0.46, 0.34], [-0.16, 0.34], [-0.16, -0.36]);
  quad([-0.16, -0.36], [-0.16, -0.82], [0.26, -0.82]); // the foot, outside
  quad([0.26, -0.82], [0.52, -0.82], [0.62, -0.56]);
  pts.push([0.42, -0.5]); // its tip
  quad([0.42, -0.5], [0.36, -0.56], [0.26, -0.56]); // the foot, inside
  quad([0.26, -0.56], [0.16, -0.56], [0.16, -0.3]);
  pts.push([0.16, 0.34], [0.5, 0.34], [0.5, 0.6], [0.16, 0.6], [0.16, 0.95]);
  return pts;
}

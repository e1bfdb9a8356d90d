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

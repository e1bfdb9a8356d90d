/**
 * The projective panel's keys (embed-api.md, `panel="projective"`): what the board shows, the
 * six angles of Pascal's or Brianchon's hexagon, Desargues's two triangles, and where the board
 * stands in the world. Each parser throws a RangeError that names its key.
 */
import type { Vec2 } from '../core';
import { desargues } from '../core';
import { choice, fail, numbers, rangeMessage } from './parseValue';

export type ProjectiveFigure = 'pascal' | 'brianchon' | 'desargues' | 'riemann';
export const PROJECTIVE_FIGURES: readonly ProjectiveFigure[] = [
  'pascal',
  'brianchon',
  'desargues',
  'riemann',
];

/** Board coordinates of Desargues's two triangles, twelve numbers: A, B, C, then A′, B′, C′ (x, y each). */
export type Triangles = readonly number[];

/** The board: its centre x, y, z in the world, its yaw about the vertical and its tilt from lying flat (degrees). */
export type Board = readonly [number, number, number, number, number];

/** Two of the hexagon's angles closer than this (degrees, round the circle) are one point. */
export const HEXAGON_GAP = 0.1;

/**
 * Fig 4's Pascal figure: A, B, C on the upper arc (left to right), D, E, F on the lower, joined
 * as its caption says (A to E and F, B to D and F, C to D and E). As a hexagon that is A E C D B F,
 * whose opposite sides AE·DB, EC·BF and CD·FA meet in Fig 4's three points, on a line across
 * the circle between the two arcs.
 */
export const FIG4_HEXAGON: readonly number[] = [150, 265, 35, 210, 85, 320];

/** Desargues's triangles in perspective from the board's centre (A′ = 1.7A, B′ = 1.6B, C′ = 1.8C). */
export const DEFAULT_TRIANGLES: Triangles = [
  -0.45, -0.3, 0.5, -0.25, 0.05, 0.45, -0.765, -0.51, 0.8, -0.4, 0.09, 0.81,
];

/** Lying flat on the ground 1 below the default eye, 2.5 ahead: its circle wholly in view. */
export const DEFAULT_BOARD: Board = [0, -1, 2.5, 0, 0];

export function figureKey(v: unknown): ProjectiveFigure {
  return choice('figure', v, PROJECTIVE_FIGURES);
}

/** The angle between a and b round the circle, in [0, 180]. */
function apart(a: number, b: number): number {
  const d = Math.abs((((a - b) % 360) + 360) % 360);
  return Math.min(d, 360 - d);
}

export function hexagonKey(v: unknown): readonly number[] {
  const t = numbers('hexagon', v, 6);
  for (let i = 0; i < 6; i++)
    for (let j = i + 1; j < 6; j++)
      if (apart(t[i]!, t[j]!) < HEXAGON_GAP)
        fail(
          'hexagon',
          `expected six different angles round the circle (points ${i + 1} and ${j + 1} are one point, so three of the six would be on one line)`,
          v,
        );
  return t;
}

export function trianglesKey(v: unknown): Triangles {
  const t = numbers('triangles', v, 12);
  if (t.some((x) => Math.abs(x) > 100))
    fail('triangles', 'expected coordinates from −100 to 100', v);
  const pt = (i: number): Vec2 => [t[2 * i]!, t[2 * i + 1]!];
  try {
    desargues([pt(0), pt(1), pt(2)], [pt(3), pt(4), pt(5)]);
  } catch (e) {
    fail('triangles', `expected two triangles (${rangeMessage(e)})`, v);
  }
  return t as unknown as Triangles;
}

export function boardKey(v: unknown): Board {
  const b = numbers('board', v, 5);
  if (Math.abs(b[4]!) > 180) fail('board', 'expected the tilt (fifth number) from −180 to 180', v);
  return b as unknown as Board;
}

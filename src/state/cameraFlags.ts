/**
 * Which drawn lines are far from the others of their direction (the camera panel's flags):
 * judged by how far their ends would have to move to pass through the others' vanishing point.
 */
import type { Vec2 } from '../core';
import { vanishingPointOfLines } from '../core';

/** A line by two of its points (a drawn line's fitted ends). */
export interface Segment {
  readonly from: Vec2;
  readonly to: Vec2;
}

/** The distance of the line through a and b from the point p. */
export function distance(line: Segment, p: Vec2): number {
  const du = line.to[0] - line.from[0];
  const dv = line.to[1] - line.from[1];
  return Math.abs(du * (p[1] - line.from[1]) - dv * (p[0] - line.from[0])) / Math.hypot(du, dv);
}

/**
 * How far a line's ends would have to move for it to pass through p: its turn from p (its
 * distance from p over p's distance from its middle) times half its length. Comparable across
 * long and short lines and near and far vanishing points, like the hand's error in placing ends.
 */
function endMiss(line: Segment, p: Vec2): number {
  const mid: Vec2 = [(line.from[0] + line.to[0]) / 2, (line.from[1] + line.to[1]) / 2];
  const half = Math.hypot(line.to[0] - line.from[0], line.to[1] - line.from[1]) / 2;
  return (distance(line, p) / Math.max(1e-12, Math.hypot(mid[0] - p[0], mid[1] - p[1]))) * half;
}

/**
 * Lines far from the others of their direction, judged by how far their ends miss (`endMiss`).
 * Leave each out in turn: the line whose absence lets the others meet best is flagged when its
 * ends miss the others' vanishing point by more than 1.5 % of the frame's half-width and four
 * times the others' own root-mean-square miss; then the rest are looked at again, while three
 * remain. Of three lines any two meet exactly, so there the one that misses most is flagged
 * only if it misses by twice as much as the next.
 */
export function flagsOf(lines: readonly Segment[], halfWidth: number): boolean[] {
  const flags = lines.map(() => false);
  const floor = 0.015 * halfWidth;
  let rest = lines.map((_, i) => i);
  while (rest.length >= 3) {
    const misses = rest.map((i) => {
      const others = rest.filter((k) => k !== i);
      const r = vanishingPointOfLines(others.map((k) => [lines[k]!.from, lines[k]!.to] as const));
      if (!r.point) return { i, miss: 0, spread: 0 };
      const p = r.point;
      const spread = Math.sqrt(
        others.reduce((sum, k) => sum + endMiss(lines[k]!, p) ** 2, 0) / others.length,
      );
      return { i, miss: endMiss(lines[i]!, p), spread };
    });
    let pick: (typeof misses)[number];
    let far: boolean;
    if (rest.length > 3) {
      pick = misses.reduce((a, b) => (b.spread < a.spread ? b : a));
      far = pick.miss > floor && pick.miss > 4 * pick.spread;
    } else {
      const byMiss = [...misses].sort((a, b) => b.miss - a.miss);
      pick = byMiss[0]!;
      far = pick.miss > floor && pick.miss > 2 * byMiss[1]!.miss;
    }
    if (!far) break;
    flags[pick.i] = true;
    rest = rest.filter((k) => k !== pick.i);
  }
  return flags;
}

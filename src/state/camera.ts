/**
 * The camera panel's derived values (embed-api.md, `derived.camera`): the vanishing point of
 * each scene direction's drawn lines, in least squares, and the viewer they give back (§2
 * turned round: Eq 3 and Eq 4), with what stands in the way said in words.
 */
import type { Vec2 } from '../core';
import {
  conicThroughPoints,
  distanceFromCircleImage,
  vanishingPointOfLines,
  viewerFromVanishingPoints,
} from '../core';
import type { CameraLine, LabState, SceneAxis } from './keys';

const DEG = Math.PI / 180;
export const SCENE_AXES: readonly SceneAxis[] = ['x', 'y', 'z'];

/** How one direction's lines meet. */
export type DirectionStatus = 'missing' | 'single' | 'finite' | 'parallel';

export interface CameraDerived {
  /** Each direction's vanishing point; null where its lines are parallel or fewer than two. */
  readonly vanishingPoints: { readonly [A in SceneAxis]: Vec2 | null };
  /** Each direction's root-mean-square distance of its lines from the point (null: fewer than two lines). */
  readonly rms: { readonly [A in SceneAxis]: number | null };
  /** Picture units; null while fewer than two finite vanishing points are known. */
  readonly d: number | null;
  /** Degrees. */
  readonly yaw: number | null;
  readonly pitch: number | null;
  readonly roll: number | null;
  /** The principal point used: the orthocentre of three vanishing points, or the `principal` key. */
  readonly principal: Vec2;
  /** The horizontal field of view of the picture's frame, in degrees. */
  readonly fov: number | null;
  /** Additions: how each direction's lines meet, the unit direction of parallel ones, */
  readonly status: { readonly [A in SceneAxis]: DirectionStatus };
  readonly infinity: { readonly [A in SceneAxis]: Vec2 | null };
  /** each line's distance from its direction's point, and whether it is far from the others, */
  readonly residuals: readonly (number | null)[];
  readonly flagged: readonly boolean[];
  /** the half-width of the frame the lines are drawn in (picture units), */
  readonly halfWidth: number;
  /** d from the reference circle's five points (null without them or without a horizon), */
  readonly circle: {
    readonly d: number | null;
    readonly residual: number | null;
    readonly problem: string | null;
  };
  /** and why no viewer could be recovered, in words (null when one was). */
  readonly problem: string | null;
}

/** Half the width of the group's own picture (the picture panel's linear frame). */
export function ownHalfWidth(state: LabState): number {
  return state.d * Math.tan(Math.min(state.fov / 2, 85) * DEG);
}

/** The distance of the line through a and b from the point p. */
function distance(line: CameraLine, p: Vec2): number {
  const du = line.to[0] - line.from[0];
  const dv = line.to[1] - line.from[1];
  return Math.abs(du * (p[1] - line.from[1]) - dv * (p[0] - line.from[0])) / Math.hypot(du, dv);
}

/**
 * How far a line's ends would have to move for it to pass through p: its turn from p (its
 * distance from p over p's distance from its middle) times half its length. Comparable across
 * long and short lines and near and far vanishing points, like the hand's error in placing ends.
 */
function endMiss(line: CameraLine, p: Vec2): number {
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
function flagsOf(lines: readonly CameraLine[], halfWidth: number): boolean[] {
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

const message = (e: unknown): string => (e instanceof Error ? e.message : String(e));

/** The widest field of view a viewer recovered from lines may have, degrees (a fisheye's). */
export const MAX_LENS_FOV = 175;

/**
 * The camera recovered from a state's drawn lines, in a frame `halfWidth` picture units wide on
 * either side of its centre (the group's own picture unless a photo is open).
 */
export function cameraOf(state: LabState, halfWidth = ownHalfWidth(state)): CameraDerived {
  const byAxis = (a: SceneAxis): { line: CameraLine; index: number }[] =>
    state.lines.map((line, index) => ({ line, index })).filter((l) => l.line.dir === a);
  const vps: Record<SceneAxis, Vec2 | null> = { x: null, y: null, z: null };
  const rms: Record<SceneAxis, number | null> = { x: null, y: null, z: null };
  const status: Record<SceneAxis, DirectionStatus> = { x: 'missing', y: 'missing', z: 'missing' };
  const infinity: Record<SceneAxis, Vec2 | null> = { x: null, y: null, z: null };
  const residuals: (number | null)[] = state.lines.map(() => null);
  const flagged: boolean[] = state.lines.map(() => false);
  for (const a of SCENE_AXES) {
    const mine = byAxis(a);
    if (mine.length === 0) continue;
    if (mine.length === 1) {
      status[a] = 'single';
      continue;
    }
    const r = vanishingPointOfLines(mine.map(({ line }) => [line.from, line.to] as const));
    rms[a] = r.rms;
    if (!r.point) {
      status[a] = 'parallel';
      infinity[a] = r.direction;
      continue;
    }
    status[a] = 'finite';
    vps[a] = r.point;
    const p = r.point;
    const res = mine.map(({ line }) => distance(line, p));
    const flags = flagsOf(
      mine.map(({ line }) => line),
      halfWidth,
    );
    mine.forEach(({ index }, k) => {
      residuals[index] = res[k]!;
      flagged[index] = flags[k]!;
    });
  }
  const finite = SCENE_AXES.filter((a) => vps[a]);
  const given: Vec2 =
    state.principal === 'centre' ? [0, 0] : [state.principal[0], state.principal[1]];
  let viewer: ReturnType<typeof viewerFromVanishingPoints> | null = null;
  let problem: string | null = null;
  if (state.lines.length === 0) {
    problem = 'No lines yet: draw some along the picture’s edges, or trace a box.';
  } else if (finite.length < 2) {
    const why = SCENE_AXES.map((a) =>
      status[a] === 'missing'
        ? `${a} has no lines`
        : status[a] === 'single'
          ? `${a} has one line (it needs two)`
          : status[a] === 'parallel'
            ? `${a}’s lines are parallel in the picture (their vanishing point is at infinity)`
            : `${a} meets`,
    ).filter((w) => !w.endsWith('meets'));
    problem = `Too few vanishing points: the viewer needs two directions whose lines meet; ${why.join('; ')}.`;
  } else {
    try {
      viewer = viewerFromVanishingPoints(vps, { principal: given });
    } catch (e) {
      problem = message(e);
    }
    // Eq 4 gives a viewer for any two vanishing points on opposite sides of the principal point,
    // however close to it one lies; no lens takes in a field of view near 180°.
    const wide = viewer ? (2 * Math.atan(halfWidth / viewer.d)) / DEG : 0;
    if (viewer && !(wide <= MAX_LENS_FOV)) {
      problem = `No lens could take this picture: its lines put the eye ${viewer.d.toPrecision(2)} from the picture plane, a field of view of ${wide.toFixed(1)}° (a real lens stops short of about ${MAX_LENS_FOV}°). A vanishing point lies almost at the principal point: move the lines that meet there.`;
      viewer = null;
    }
  }
  const d = viewer?.d ?? null;
  return Object.freeze({
    vanishingPoints: Object.freeze(vps),
    rms: Object.freeze(rms),
    d,
    yaw: viewer ? viewer.yaw / DEG : null,
    pitch: viewer ? viewer.pitch / DEG : null,
    roll: viewer ? viewer.roll / DEG : null,
    principal: viewer ? viewer.principal : given,
    fov: d === null ? null : (2 * Math.atan(halfWidth / d)) / DEG,
    status: Object.freeze(status),
    infinity: Object.freeze(infinity),
    residuals: Object.freeze(residuals),
    flagged: Object.freeze(flagged),
    halfWidth,
    circle: Object.freeze(circleOf(state, vps, viewer?.principal ?? given)),
    problem,
  });
}

/** d from the reference circle: its five points, the horizon through x's and z's vanishing points. */
function circleOf(
  state: LabState,
  vps: Record<SceneAxis, Vec2 | null>,
  principal: Vec2,
): { d: number | null; residual: number | null; problem: string | null } {
  const c = state.circle;
  if (c.length < 10)
    return {
      d: null,
      residual: null,
      problem: c.length ? `${5 - c.length / 2} more points to place` : null,
    };
  if (!vps.x || !vps.z)
    return {
      d: null,
      residual: null,
      problem: 'The circle needs the horizon: lines for both x and z that meet.',
    };
  try {
    const pts: Vec2[] = [0, 1, 2, 3, 4].map((i) => [c[2 * i]!, c[2 * i + 1]!]);
    const r = distanceFromCircleImage(conicThroughPoints(pts), [vps.x, vps.z], principal);
    return { d: r.d, residual: r.residual, problem: null };
  } catch (e) {
    return { d: null, residual: null, problem: message(e) };
  }
}

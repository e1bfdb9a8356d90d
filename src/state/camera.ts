/**
 * The camera panel's derived values (embed-api.md, `derived.camera`): each drawn line's points
 * corrected for the lens and fitted by a straight line, the vanishing point of each scene
 * direction's lines in least squares, and the viewer they give back (§2 turned round: Eq 3 and
 * Eq 4), with how sure it is and what stands in the way, in words.
 */
import type { Vec2 } from '../core';
import {
  conicThroughPoints,
  distanceFromCircleImage,
  vanishingPointOfLines,
  viewerFromVanishingPoints,
} from '../core';
import { distance, flagsOf } from './cameraFlags';
import type { LensDerived, StraightLine } from './cameraLens';
import { corrected, lensOf, straighten } from './cameraLens';
import type { CameraUncertainty } from './cameraUncertainty';
import { UNKNOWN_UNCERTAINTY, solveCamera, uncertaintyOf } from './cameraUncertainty';
import { offCentreOf, warningsOf } from './cameraWarnings';
import type { LabState, SceneAxis } from './keys';
import { DEG } from '../core/units';

export type { LensDerived, StraightLine } from './cameraLens';
export type { CameraUncertainty } from './cameraUncertainty';
export { OFF_CENTRE } from './cameraWarnings';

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
  /** The lens: the k₁ in use and the corrected points' rms distance from their lines. */
  readonly lens: LensDerived;
  /** One standard deviation of d, yaw, pitch, roll and fov (computed on first read). */
  readonly uncertainty: CameraUncertainty;
  /** Additions: each line's points corrected for the lens and its fitted straight line, */
  readonly straight: readonly StraightLine[];
  /** how each direction's lines meet, the unit direction of parallel ones, */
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
  /**
   * how far d moves if the assumed principal point is off centre by OFF_CENTRE of the frame's
   * width, in any direction (null with three directions, where it is computed, or no viewer),
   */
  readonly offCentre: number | null;
  /** where the answer is fragile, in words, */
  readonly warnings: readonly string[];
  /** and why no viewer could be recovered, in words (null when one was). */
  readonly problem: string | null;
}

/** Half the width of the group's own picture (the picture panel's linear frame). */
export function ownHalfWidth(state: LabState): number {
  return state.d * Math.tan(Math.min(state.fov / 2, 85) * DEG);
}

const message = (e: unknown): string => {
  if (e instanceof RangeError) return e.message;
  throw e;
};

/** The widest field of view a viewer recovered from lines may have, degrees (a fisheye's). */
export const MAX_LENS_FOV = 175;

/**
 * The camera recovered from a state's drawn lines, in a frame `halfWidth` picture units wide on
 * either side of its centre (the group's own picture unless a photo is open).
 */
export function cameraOf(state: LabState, halfWidth = ownHalfWidth(state)): CameraDerived {
  const given: Vec2 =
    state.principal === 'centre' ? [0, 0] : [state.principal[0], state.principal[1]];
  // The lens's centre is the principal point as given (the orthocentre depends on the corrected lines).
  const lens = lensOf(state.lines, state.lens, given);
  const correctedAt = (k1: number): Vec2[][] | null => {
    const out: Vec2[][] = [];
    for (const l of state.lines) {
      const pts = corrected(l, k1, given);
      if (!pts) return null;
      out.push(pts);
    }
    return out;
  };
  const points = correctedAt(lens.k1);
  const straight: StraightLine[] = (points ?? state.lines.map((l) => l.points as Vec2[])).map(
    straighten,
  );
  const { vps, rms, status, infinity, residuals, flagged } = directionsOf(
    state,
    straight,
    halfWidth,
  );
  const finite = SCENE_AXES.filter((a) => vps[a]);
  const { viewer, problem } = points
    ? recoverViewer(state, status, vps, given, halfWidth)
    : { viewer: null, problem: state.lines.length === 0 ? NO_LINES : lens.problem };
  const d = viewer?.d ?? null;
  const principal = viewer ? viewer.principal : given;
  const dirs = state.lines.map((l) => l.dir);
  const along = straight.map((line, i) => ({ dir: dirs[i]!, line }));
  let uncertainty: CameraUncertainty | undefined;
  const out = {
    vanishingPoints: Object.freeze(vps),
    rms: Object.freeze(rms),
    d,
    yaw: viewer ? viewer.yaw / DEG : null,
    pitch: viewer ? viewer.pitch / DEG : null,
    roll: viewer ? viewer.roll / DEG : null,
    principal,
    fov: d === null ? null : (2 * Math.atan(halfWidth / d)) / DEG,
    lens: Object.freeze(lens),
    uncertainty: UNKNOWN_UNCERTAINTY,
    straight: Object.freeze(straight),
    status: Object.freeze(status),
    infinity: Object.freeze(infinity),
    residuals: Object.freeze(residuals),
    flagged: Object.freeze(flagged),
    halfWidth,
    circle: Object.freeze(circleOf(state, vps, principal)),
    offCentre:
      viewer && finite.length < 3
        ? offCentreOf(
            (p) => solveCamera(along, p, halfWidth)?.values[0] ?? null,
            given,
            viewer.d,
            halfWidth,
          )
        : null,
    warnings: Object.freeze(
      viewer ? warningsOf({ vps, principal, halfWidth, straight, dirs, lens }) : [],
    ),
    problem,
  };
  // The uncertainty moves every point in turn: computed only when read.
  Object.defineProperty(out, 'uncertainty', {
    enumerable: true,
    get: () =>
      (uncertainty ??= viewer
        ? uncertaintyOf(
            dirs,
            correctedAt,
            lens.k1,
            lens.fitted && lens.sigma !== null ? lens.sigma : null,
            given,
            halfWidth,
          )
        : UNKNOWN_UNCERTAINTY),
  });
  return Object.freeze(out) as CameraDerived;
}

const NO_LINES = 'No lines yet: draw some along the picture’s edges, or trace a box.';

/** What the lines of each scene direction give: its vanishing point and how well they meet. */
interface Directions {
  readonly vps: Record<SceneAxis, Vec2 | null>;
  /** The lines' rms distance from their vanishing point (null: fewer than two lines). */
  readonly rms: Record<SceneAxis, number | null>;
  readonly status: Record<SceneAxis, DirectionStatus>;
  /** Where parallel lines' vanishing point lies at infinity: their direction in the picture. */
  readonly infinity: Record<SceneAxis, Vec2 | null>;
  /** Each line's distance from its direction's vanishing point, and whether it is an outlier. */
  readonly residuals: (number | null)[];
  readonly flagged: boolean[];
}

/** Each scene direction's vanishing point from its (straightened) lines, by least squares. */
function directionsOf(
  state: LabState,
  straight: readonly StraightLine[],
  halfWidth: number,
): Directions {
  const vps: Record<SceneAxis, Vec2 | null> = { x: null, y: null, z: null };
  const rms: Record<SceneAxis, number | null> = { x: null, y: null, z: null };
  const status: Record<SceneAxis, DirectionStatus> = { x: 'missing', y: 'missing', z: 'missing' };
  const infinity: Record<SceneAxis, Vec2 | null> = { x: null, y: null, z: null };
  const residuals: (number | null)[] = state.lines.map(() => null);
  const flagged: boolean[] = state.lines.map(() => false);
  for (const a of SCENE_AXES) {
    const mine = straight
      .map((line, index) => ({ line, index }))
      .filter(({ index }) => state.lines[index]!.dir === a);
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
    const flags = flagsOf(
      mine.map(({ line }) => line),
      halfWidth,
    );
    mine.forEach(({ line, index }, k) => {
      residuals[index] = distance(line, p);
      flagged[index] = flags[k]!;
    });
  }
  return { vps, rms, status, infinity, residuals, flagged };
}

/**
 * The viewer from two or three finite vanishing points (Eq 4, viewerRecovery.ts), or why there
 * is none: too few directions meet, or the field of view they give is wider than any lens's.
 */
function recoverViewer(
  state: LabState,
  status: Directions['status'],
  vps: Directions['vps'],
  given: Vec2,
  halfWidth: number,
): { viewer: ReturnType<typeof viewerFromVanishingPoints> | null; problem: string | null } {
  if (state.lines.length === 0) return { viewer: null, problem: NO_LINES };
  if (SCENE_AXES.filter((a) => vps[a]).length < 2) {
    const why = SCENE_AXES.map((a) =>
      status[a] === 'missing'
        ? `${a} has no lines`
        : status[a] === 'single'
          ? `${a} has one line (it needs two)`
          : status[a] === 'parallel'
            ? `${a}’s lines are parallel in the picture (their vanishing point is at infinity)`
            : `${a} meets`,
    ).filter((w) => !w.endsWith('meets'));
    return {
      viewer: null,
      problem: `Too few vanishing points: the viewer needs two directions whose lines meet; ${why.join('; ')}.`,
    };
  }
  let viewer: ReturnType<typeof viewerFromVanishingPoints> | null = null;
  let problem: string | null = null;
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
  return { viewer, problem };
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

/**
 * `derived.projective` (embed-api.md, `panel="projective"`): the board's figure in its own
 * plane and in the picture of the group's viewer (Eq 1), with the core's verdict on each —
 * Pascal's line, Brianchon's point, Desargues's centre and axis, the cross-ratio and the kind
 * of conic — and, for `riemann`, the board's grid wrapped onto the Riemann sphere.
 */
import type {
  BrianchonResult,
  ConicKind,
  DesarguesResult,
  PascalResult,
  Vec2,
  Vec3,
} from '../core';
import {
  brianchonPoint,
  conicImage,
  conicKindOf,
  crossRatio,
  desargues,
  directionToViewer,
  meet,
  pascalLine,
  toRiemannSphere,
  toViewer,
} from '../core';
import { cross3, dot3 } from '../core/vec3';
import { DEG } from '../core/units';
import type { LabState } from './keys';
import type { ProjectiveFigure } from './projectiveKeys';

/** The board's circle, u² + v² = 1, as conic coefficients. */
export const UNIT_CIRCLE = [1, 0, 1, 0, 0, -1] as const;

/** The board's frame in the world: its centre, its u and v directions and its normal. */
export interface BoardFrame {
  readonly centre: Vec3;
  readonly u: Vec3;
  readonly v: Vec3;
  readonly normal: Vec3;
}

/**
 * The board of the `board` key: lying flat (tilt 0) its u runs right (+x), its v away from the
 * viewer (+z) and its normal up; tilted by τ about u it stands (τ = 90°) facing the default
 * viewer with v up; then turned by its yaw ψ about the vertical (ψ > 0 towards +x, as the
 * viewer's yaw).
 */
export function boardFrame(board: LabState['board']): BoardFrame {
  const [x, y, z, yaw, tilt] = board;
  const t = tilt * DEG;
  const c = Math.cos(yaw * DEG);
  const s = Math.sin(yaw * DEG);
  const turn = (p: Vec3): Vec3 => [p[0] * c + p[2] * s, p[1], -p[0] * s + p[2] * c];
  return {
    centre: [x, y, z],
    u: turn([1, 0, 0]),
    v: turn([0, Math.sin(t), Math.cos(t)]),
    normal: turn([0, Math.cos(t), -Math.sin(t)]),
  };
}

/** The world point of board coordinates (a, b). */
export function onBoard(f: BoardFrame, p: Vec2): Vec3 {
  return [
    f.centre[0] + p[0] * f.u[0] + p[1] * f.v[0],
    f.centre[1] + p[0] * f.u[1] + p[1] * f.v[1],
    f.centre[2] + p[0] * f.u[2] + p[1] * f.v[2],
  ];
}

/**
 * The figure's points in board coordinates: the hexagon's six on the circle, Desargues's six, or
 * for the grid (`riemann`) P = (1, 0), its centre O and Q = (0, 1).
 */
export function figurePoints(state: LabState): Vec2[] {
  if (state.figure === 'desargues') {
    const t = state.triangles;
    return [0, 1, 2, 3, 4, 5].map((i): Vec2 => [t[2 * i]!, t[2 * i + 1]!]);
  }
  // The grid's centre O with P = (1, 0) and Q = (0, 1): what the picture does to its right angle.
  if (state.figure === 'riemann')
    return [
      [1, 0],
      [0, 0],
      [0, 1],
    ];
  return state.hexagon.map((a): Vec2 => [Math.cos(a * DEG), Math.sin(a * DEG)]);
}

type Theorem =
  | { readonly pascal: PascalResult }
  | { readonly brianchon: BrianchonResult }
  | { readonly desargues: DesarguesResult }
  | Record<string, never>;

export interface ProjectiveSide {
  readonly pascal?: PascalResult;
  readonly brianchon?: BrianchonResult;
  readonly desargues?: DesarguesResult;
  /** (X, Y; Z, W) of Pascal's three points and W = the Pascal line ∩ AD; null where one is at infinity. */
  readonly crossRatio: number | null;
}

export interface ProjectiveDerived {
  readonly figure: ProjectiveFigure;
  readonly world: ProjectiveSide & {
    readonly points: readonly Vec2[];
    readonly points3: readonly Vec3[];
  };
  readonly picture: ProjectiveSide & {
    /** Eq 1 images of `world.points3`; null behind the eye. */
    readonly points: readonly (Vec2 | null)[];
    /**
     * The images by Eq 1's formula for every point off the eye's plane, those behind the eye
     * included (they fall on the conic's other branch): what the theorems are checked on, so
     * that they hold on a hyperbola's two branches. Null on the eye's plane.
     */
    readonly algebraic: readonly (Vec2 | null)[];
    /** What the board's circle became (note 13); `degenerate` when the board is seen edge-on. */
    readonly conicKind: ConicKind;
    /** The circle's image, A u² + B uv + C v² + D u + E v + F = 0; null when seen edge-on. */
    readonly conic: readonly [number, number, number, number, number, number] | null;
  };
  /** Why there is no picture, in words; null when there is one. */
  readonly problem: string | null;
  /** For `riemann`: the board's grid on the Riemann sphere and on the sphere of directions. */
  readonly riemann?: RiemannDerived;
}

export interface RiemannDerived {
  /** The board's grid (lines u = k and v = k, and the circle), each point of the plane with its place on the Riemann sphere. */
  readonly samples: readonly { readonly plane: Vec2; readonly sphere: Vec3 }[];
  /** The same grid as lines: indices into `samples`, with the family (u, v or circle) of each. */
  readonly lines: readonly {
    readonly family: 'u' | 'v' | 'circle';
    readonly from: number;
    readonly to: number;
  }[];
  /**
   * The grid's lines on the sphere of directions round the eye (viewer frame): each line's
   * directions, and the vanishing directions ± of each family of parallels.
   */
  readonly directions: readonly { readonly family: 'u' | 'v'; readonly dirs: readonly Vec3[] }[];
  readonly vanishing: { readonly u: Vec3; readonly v: Vec3 };
}

/** The homogeneous point as a point of the plane, or null at (or very near) infinity. */
function finite(p: Vec3): Vec2 | null {
  const n = Math.hypot(...p);
  return Math.abs(p[2]) > 1e-9 * n ? [p[0] / p[2], p[1] / p[2]] : null;
}

/** The core's verdict on the figure's points, or nothing when they are too degenerate for it. */
function theorem(
  figure: ProjectiveFigure,
  pts: readonly Vec2[],
  conic: readonly number[] | null,
): Theorem {
  try {
    if (figure === 'pascal') return { pascal: pascalLine(pts) };
    if (figure === 'brianchon' && conic) return { brianchon: brianchonPoint(conic as never, pts) };
    if (figure === 'desargues')
      return { desargues: desargues([pts[0]!, pts[1]!, pts[2]!], [pts[3]!, pts[4]!, pts[5]!]) };
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
  }
  return {};
}

/** (X, Y; Z, W) for Pascal's points and W = the Pascal line ∩ AD, or null. */
function pascalCrossRatio(result: PascalResult | undefined, a: Vec2, d: Vec2): number | null {
  if (!result) return null;
  try {
    const ad = cross3([a[0], a[1], 1], [d[0], d[1], 1]);
    const w = finite(meet(result.line, ad));
    const [x, y, z] = result.points.map(finite);
    if (!x || !y || !z || !w) return null;
    return crossRatio(x, y, z, w);
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
    return null;
  }
}

function side(
  figure: ProjectiveFigure,
  pts: readonly (Vec2 | null)[],
  conic: readonly number[] | null,
): ProjectiveSide {
  if (figure === 'riemann' || pts.some((p) => !p)) return { crossRatio: null };
  const ps = pts as Vec2[];
  const t = theorem(figure, ps, conic);
  const pascal = 'pascal' in t ? t.pascal : undefined;
  return { ...t, crossRatio: pascalCrossRatio(pascal, ps[0]!, ps[3]!) };
}

/** How near the eye's plane (relative) a board counts as seen edge-on. */
const EDGE_ON = 1e-9;

/** The projective panel's derived values for a state (computed on first read). */
export function projectiveOf(state: LabState): ProjectiveDerived {
  const frame = boardFrame(state.board);
  const points = figurePoints(state);
  const points3 = points.map((p) => onBoard(frame, p));
  const yaw = state.yaw * DEG;
  const pitch = state.pitch * DEG;
  const d = state.d;
  const inViewer = points3.map((p) => toViewer(p, state.eye, yaw, pitch));
  const picturePoints = inViewer.map((p): Vec2 | null =>
    p[2] > 1e-12 ? [(d * p[0]) / p[2], (d * p[1]) / p[2]] : null,
  );
  const algebraic = inViewer.map((p): Vec2 | null =>
    Math.abs(p[2]) > 1e-12 ? [(d * p[0]) / p[2], (d * p[1]) / p[2]] : null,
  );
  // The board's plane seen from the eye: edge-on when the eye is in it.
  const centreV = toViewer(frame.centre, state.eye, yaw, pitch);
  const normalV = directionToViewer(frame.normal, yaw, pitch);
  const offPlane = dot3(centreV, normalV);
  const edgeOn = Math.abs(offPlane) <= EDGE_ON * Math.max(1, Math.hypot(...centreV));
  let conic: ProjectiveDerived['picture']['conic'] = null;
  let conicKind: ConicKind = 'degenerate';
  if (!edgeOn) {
    conic = conicImage(centreV, normalV, 1, d).coefficients;
    conicKind = conicKindOf(conic);
  }
  // The depths of the circle's nearest and farthest points (viewer frame).
  const reach = Math.hypot(
    directionToViewer(frame.u, yaw, pitch)[2],
    directionToViewer(frame.v, yaw, pitch)[2],
  );
  const behind = centreV[2] + reach <= 0;
  const problem = edgeOn
    ? 'The eye is in the board’s plane: the board is seen edge-on, as one line, so its figure has no picture. Move the eye off the plane (or turn the board).'
    : behind
      ? 'The board is wholly behind the eye (behind the plane through the eye parallel to the picture): none of it is in the picture. Turn the viewer towards it.'
      : state.figure !== 'riemann' && algebraic.some((p) => !p)
        ? 'A point of the figure is exactly level with the eye (on the eye’s plane): its picture is at infinity. Move the eye a little.'
        : null;
  const riemann = state.figure === 'riemann' ? riemannOf(frame, state) : undefined;
  return Object.freeze({
    figure: state.figure,
    world: Object.freeze({ points, points3, ...side(state.figure, points, UNIT_CIRCLE) }),
    picture: Object.freeze({
      points: picturePoints,
      algebraic,
      conicKind,
      conic,
      ...(edgeOn ? { crossRatio: null } : side(state.figure, algebraic, conic)),
    }),
    problem,
    ...(riemann ? { riemann } : {}),
  });
}

/** The grid's lines: u = k and v = k for k = −2…2, sampled out to far along them, and the circle. */
function riemannOf(frame: BoardFrame, state: LabState): RiemannDerived {
  const samples: { plane: Vec2; sphere: Vec3 }[] = [];
  const lines: { family: 'u' | 'v' | 'circle'; from: number; to: number }[] = [];
  const directions: { family: 'u' | 'v'; dirs: Vec3[] }[] = [];
  const along = Array.from({ length: 61 }, (_, i) => Math.tan(((i - 30) / 30.05) * (Math.PI / 2)));
  const add = (family: 'u' | 'v' | 'circle', pts: Vec2[]): void => {
    const from = samples.length;
    for (const plane of pts) samples.push({ plane, sphere: toRiemannSphere(plane) });
    lines.push({ family, from, to: samples.length });
  };
  const yaw = state.yaw * DEG;
  const pitch = state.pitch * DEG;
  for (const k of [-2, -1, 0, 1, 2]) {
    for (const family of ['u', 'v'] as const) {
      const pts = along.map((t): Vec2 => (family === 'u' ? [k, t] : [t, k]));
      add(family, pts);
      // Directions from the eye to the line's points: half a great circle of the sphere of directions.
      directions.push({
        family,
        dirs: pts.map((p) => {
          const w = toViewer(onBoard(frame, p), state.eye, yaw, pitch);
          const n = Math.hypot(...w);
          return n > 0 ? ([w[0] / n, w[1] / n, w[2] / n] as Vec3) : ([0, 0, 1] as Vec3);
        }),
      });
    }
  }
  add(
    'circle',
    Array.from({ length: 73 }, (_, i): Vec2 => [
      Math.cos((i * Math.PI) / 36),
      Math.sin((i * Math.PI) / 36),
    ]),
  );
  // The lines u = k run along v: they vanish towards ±v; the lines v = k towards ±u.
  const vu = directionToViewer(frame.u, yaw, pitch);
  const vv = directionToViewer(frame.v, yaw, pitch);
  return Object.freeze({ samples, lines, directions, vanishing: { u: vv, v: vu } });
}

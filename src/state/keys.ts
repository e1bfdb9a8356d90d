/**
 * The state keys of docs/embed-api.md: one schema for element attributes, URL query
 * parameters and `setState`. Every key has a parser (from the text of an attribute or a URL)
 * and a validator (for typed values); both throw a RangeError that names the key.
 * Angles are in degrees here, as in the contract.
 */
import type { Degrees, EulerFrame, EulerOrder, PictureProjection, Q8Element } from '../core';
import { EULER_ORDERS, PICTURE_PROJECTIONS, Q8_ELEMENTS, q8Parse } from '../core';
import type { CameraLine, CameraLineInput, LensSetting } from './cameraKeys';
import { cameraLines, formatLines, lensSetting } from './cameraKeys';
import { choice, fail, nonZero, numbers, one, rangeMessage } from './parseValue';
import type { Board, ProjectiveFigure, Triangles } from './projectiveKeys';
import {
  DEFAULT_BOARD,
  DEFAULT_TRIANGLES,
  FIG4_HEXAGON,
  boardKey,
  figureKey,
  hexagonKey,
  trianglesKey,
} from './projectiveKeys';

export type { CameraLine, CameraLineInput, LensSetting, SceneAxis } from './cameraKeys';
export type { Board, ProjectiveFigure, Triangles } from './projectiveKeys';
export { MAX_K1, MAX_LINES, MAX_POINTS, cameraLine } from './cameraKeys';
export { rangeMessage, show } from './parseValue';

export type Mode = 'euler' | 'axis' | 'quat';
export type SceneName = 'boxes' | 'arches' | 't' | 'wheels';
/** The picture's map of the sphere of directions (§1, §4): Eq 1, Airy's, and the rest of the family. */
export type ProjectionName = PictureProjection;
/** The family of Airy perturbations: a·sin(nπθ/θmax), or a bump a·16(θ/θmax)²(1 − θ/θmax)². */
export type PerturbShape = 'sine' | 'bump';
export type Triple = readonly [number, number, number];
/** Three angles in degrees (Euler angles, as the fields show them). */
export type DegreeTriple = readonly [Degrees, Degrees, Degrees];
/** Two eyes (§1): one (the article's), a side-by-side pair for parallel or crossed viewing, or a red–cyan anaglyph. */
export type StereoMode = 'off' | 'parallel' | 'cross' | 'anaglyph';
/** The state of a panel group. Angles in degrees. */
export interface LabState {
  readonly mode: Mode;
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  readonly angles: DegreeTriple;
  readonly axis: Triple;
  readonly angle: Degrees;
  readonly quat: readonly [number, number, number, number];
  readonly scene: SceneName;
  readonly eye: Triple;
  readonly yaw: Degrees;
  readonly pitch: Degrees;
  readonly d: number;
  readonly projection: ProjectionName;
  readonly balance: Degrees;
  readonly fov: Degrees;
  readonly thetaMax: Degrees;
  readonly perturb: readonly [number, number];
  /** The wheel of the `wheels` scene (an addition): centre x, y, z, axle yaw and tilt in degrees. */
  readonly wheel: readonly [number, number, number, number, number];
  /** The family of the perturbation (an addition to the contract's keys). */
  readonly perturbShape: PerturbShape;
  /** Compose panel (Fig 18, App 2): the first turn as polar angle θ, azimuth φ of its axis, and its angle. */
  readonly p: Triple;
  /** Compose panel: the second turn, as for `p`. */
  readonly q: Triple;
  /** The q8 panel (Appendix 3): the selected element of the quaternion group. */
  readonly element: Q8Element;
  /** The q8 panel: the right-hand factor of the product shown. */
  readonly times: Q8Element;
  /** Two eyes (§1), for the picture and scene panels. */
  readonly stereo: StereoMode;
  /** The distance between the eyes, in metres (of the scene's units), in (0, 1]. */
  readonly separation: number;
  /** The camera panel: the lines drawn over the picture, each along a scene axis. */
  readonly lines: readonly CameraLine[];
  /** The camera panel: the principal point when fewer than three directions have lines. */
  readonly principal: 'centre' | readonly [number, number];
  /** The camera panel: the photo's radial lens distortion, none, fitted or a given k₁. */
  readonly lens: LensSetting;
  /** The camera panel (an addition): five points on the image of a circle lying flat, or none. */
  readonly circle: readonly number[];
  /** The projective panel (§1, Fig 4): what its board shows. */
  readonly figure: ProjectiveFigure;
  /** The projective panel: the six angles (degrees) of Pascal's hexagon or Brianchon's touching points, in order. */
  readonly hexagon: readonly number[];
  /** The projective panel: Desargues's A, B, C, A′, B′, C′ in board coordinates. */
  readonly triangles: Triangles;
  /** The projective panel: the board's centre in the world, its yaw and its tilt from lying flat (degrees). */
  readonly board: Board;
}

export type StateKey = keyof LabState;

/** A change to the state: typed values or their text forms (as in attributes and URLs). */
export type StateInput = {
  readonly [K in Exclude<StateKey, 'lines'>]?: LabState[K] | string;
} & {
  /** Lines as stored, or typed by their points or their two ends. */
  readonly lines?: readonly (CameraLine | CameraLineInput)[] | string;
  readonly preset?: string;
};

/** The default state: the Eq 9 rotation (W6) and the Fig 6 boxes seen from the origin. */
const DEFAULTS: LabState = {
  mode: 'euler',
  order: 'ZYX',
  frame: 'extrinsic',
  angles: [45, 30, 18],
  axis: [0, 0, 1],
  angle: 0,
  quat: [1, 0, 0, 0],
  scene: 'boxes',
  eye: [0, 0, 0],
  yaw: 0,
  pitch: 0,
  d: 1,
  projection: 'linear',
  balance: 0,
  fov: 90,
  thetaMax: 90,
  perturb: [0, 1],
  perturbShape: 'sine',
  wheel: [0, -1, 4, 35, 0],
  p: [30, 60, 140],
  q: [70, 80, 70],
  element: 'i',
  times: 'j',
  stereo: 'off',
  separation: 0.065,
  lines: [],
  principal: 'centre',
  lens: 'none',
  circle: [],
  figure: 'pascal',
  hexagon: FIG4_HEXAGON,
  triangles: DEFAULT_TRIANGLES,
  board: DEFAULT_BOARD,
};
export const DEFAULT_STATE: LabState = Object.freeze(DEFAULTS);

/** The keys in the order they are written to a URL. */
export const STATE_KEYS: readonly StateKey[] = Object.keys(DEFAULT_STATE) as StateKey[];

/** An element of Q8, in either of its names (`-k` or the article's `A3B`); stored as `-k`. */
function q8Element(key: string, value: unknown): Q8Element {
  if (typeof value !== 'string')
    fail(key, `expected one of ${Q8_ELEMENTS.join(', ')} or I, A, A2, A3, B, AB, A2B, A3B`, value);
  try {
    return q8Parse(value, key);
  } catch (e) {
    rangeMessage(e); // a RangeError (any other error goes on up), said here in the key's words
    return fail(
      key,
      `expected one of ${Q8_ELEMENTS.join(', ')} or I, A, A2, A3, B, AB, A2B, A3B`,
      value,
    );
  }
}

/** Validators: each takes a typed value or its text and returns the value or throws. */
function turn(key: string, value: unknown): Triple {
  const [theta, phi, angle] = numbers(key, value, 3) as [number, number, number];
  if (theta < 0 || theta > 180)
    fail(key, 'expected the polar angle θ (first number) from 0 to 180', value);
  return [theta, phi, angle];
}

export const PARSERS: { readonly [K in StateKey]: (value: unknown) => LabState[K] } = {
  mode: (v) => choice('mode', v, ['euler', 'axis', 'quat'] as const),
  order: (v) => choice('order', typeof v === 'string' ? v.trim().toUpperCase() : v, EULER_ORDERS),
  frame: (v) => choice('frame', v, ['extrinsic', 'intrinsic'] as const),
  angles: (v) => numbers('angles', v, 3) as unknown as Triple,
  axis: (v) => nonZero('axis', numbers('axis', v, 3)) as unknown as Triple,
  angle: (v) => one('angle', v),
  quat: (v) => nonZero('quat', numbers('quat', v, 4)) as unknown as LabState['quat'],
  scene: (v) => choice('scene', v, ['boxes', 'arches', 't', 'wheels'] as const),
  eye: (v) => numbers('eye', v, 3) as unknown as Triple,
  yaw: (v) => one('yaw', v),
  pitch: (v) => one('pitch', v, -90, 90),
  d: (v) => {
    const d = one('d', v, 0, 1000);
    if (!(d > 0)) fail('d', 'expected a number greater than 0', v);
    return d;
  },
  projection: (v) => choice('projection', v, PICTURE_PROJECTIONS),
  balance: (v) => {
    const b = one('balance', v, 0, 180);
    if (!(b < 180)) fail('balance', 'expected a number in [0, 180)', v);
    return b;
  },
  fov: (v) => {
    const f = one('fov', v, 0, 360);
    if (!(f > 0 && f < 360)) fail('fov', 'expected a number in (0, 360)', v);
    return f;
  },
  thetaMax: (v) => {
    const t = one('thetaMax', v, 0, 180);
    if (!(t > 0 && t < 180)) fail('thetaMax', 'expected a number in (0, 180)', v);
    return t;
  },
  perturb: (v) => {
    const [a, n] = numbers('perturb', v, 2) as [number, number];
    if (Math.abs(a) > 1) fail('perturb', 'expected an amplitude a from −1 to 1', v);
    if (!Number.isInteger(n) || n < 1 || n > 50)
      fail('perturb', 'expected a whole number n from 1 to 50', v);
    return [a, n] as const;
  },
  perturbShape: (v) => choice('perturbShape', v, ['sine', 'bump'] as const),
  wheel: (v) => {
    const w = numbers('wheel', v, 5) as [number, number, number, number, number];
    if (Math.abs(w[4]) > 90) fail('wheel', 'expected the tilt (fifth number) from −90 to 90', v);
    return w;
  },
  p: (v) => turn('p', v),
  q: (v) => turn('q', v),
  element: (v) => q8Element('element', v),
  times: (v) => q8Element('times', v),
  stereo: (v) => choice('stereo', v, ['off', 'parallel', 'cross', 'anaglyph'] as const),
  separation: (v) => {
    const b = one('separation', v, 0, 1);
    if (!(b > 0)) fail('separation', 'expected a distance in (0, 1] metres', v);
    return b;
  },
  lines: cameraLines,
  lens: lensSetting,
  principal: (v) => {
    if (typeof v === 'string' && v.trim() === 'centre') return 'centre';
    return numbers('principal', v, 2) as unknown as readonly [number, number];
  },
  circle: (v) => {
    if ((typeof v === 'string' && v.trim() === '') || (Array.isArray(v) && v.length === 0))
      return [];
    const n = typeof v === 'string' ? v.split(',').length : Array.isArray(v) ? v.length : 0;
    if (n % 2 || n > 10)
      fail('circle', 'expected up to five points u,v (an even count of up to 10 numbers)', v);
    return numbers('circle', v, n);
  },
  figure: figureKey,
  hexagon: hexagonKey,
  triangles: trianglesKey,
  board: boardKey,
};

/** True if `key` is one of the state keys. */
export function isStateKey(key: string): key is StateKey {
  return Object.prototype.hasOwnProperty.call(PARSERS, key);
}

/** The text form of a value, as written to attributes and URLs. */
export function formatValue(value: LabState[StateKey]): string {
  if (Array.isArray(value) && value.some((x) => typeof x === 'object'))
    return formatLines(value as readonly CameraLine[], formatNumber);
  if (Array.isArray(value)) return value.map(formatNumber).join(',');
  if (typeof value === 'number') return formatNumber(value);
  return String(value);
}

/** A number in at most 10 significant digits, without trailing zeros. */
export function formatNumber(x: number): string {
  if (x === 0) return '0';
  const s = Number(x.toPrecision(10));
  return String(s);
}

/** Which representation a key belongs to, if any. */
export const REPRESENTATION_OF: Partial<Record<StateKey, Mode>> = {
  angles: 'euler',
  axis: 'axis',
  angle: 'axis',
  quat: 'quat',
};

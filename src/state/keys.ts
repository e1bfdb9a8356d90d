/**
 * The state keys of docs/embed-api.md: one schema for element attributes, URL query
 * parameters and `setState`. Every key has a parser (from the text of an attribute or a URL)
 * and a validator (for typed values); both throw a RangeError that names the key.
 * Angles are in degrees here, as in the contract.
 */
import type { EulerFrame, EulerOrder, Q8Element } from '../core';
import { EULER_ORDERS, Q8_ELEMENTS, q8Parse } from '../core';

export type Mode = 'euler' | 'axis' | 'quat';
export type SceneName = 'boxes' | 'arches' | 't' | 'wheels';
export type ProjectionName = 'linear' | 'airy';
/** The family of Airy perturbations: a·sin(nπθ/θmax), or a bump a·16(θ/θmax)²(1 − θ/θmax)². */
export type PerturbShape = 'sine' | 'bump';
export type Triple = readonly [number, number, number];
/** Two eyes (§1): one (the article's), a side-by-side pair for parallel or crossed viewing, or a red–cyan anaglyph. */
export type StereoMode = 'off' | 'parallel' | 'cross' | 'anaglyph';
/** A scene direction that a drawn line follows (the camera panel). */
export type SceneAxis = 'x' | 'y' | 'z';
/** A line drawn over the picture along an edge parallel to a scene axis, in picture coordinates. */
export interface CameraLine {
  readonly dir: SceneAxis;
  readonly from: readonly [number, number];
  readonly to: readonly [number, number];
}

/** The state of a panel group. Angles in degrees. */
export interface LabState {
  readonly mode: Mode;
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  readonly angles: Triple;
  readonly axis: Triple;
  readonly angle: number;
  readonly quat: readonly [number, number, number, number];
  readonly scene: SceneName;
  readonly eye: Triple;
  readonly yaw: number;
  readonly pitch: number;
  readonly d: number;
  readonly projection: ProjectionName;
  readonly balance: number;
  readonly fov: number;
  readonly thetaMax: number;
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
  /** The camera panel (an addition): five points on the image of a circle lying flat, or none. */
  readonly circle: readonly number[];
}

export type StateKey = keyof LabState;

/** A change to the state: typed values or their text forms (as in attributes and URLs). */
export type StateInput = { readonly [K in StateKey]?: LabState[K] | string } & {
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
  circle: [],
};
export const DEFAULT_STATE: LabState = Object.freeze(DEFAULTS);

/** At most this many lines: enough for any picture, few enough to redraw at once. */
export const MAX_LINES = 60;

/** The keys in the order they are written to a URL. */
export const STATE_KEYS: readonly StateKey[] = Object.keys(DEFAULT_STATE) as StateKey[];

/** Largest magnitude accepted for a coordinate or an angle: beyond it nothing is drawable. */
const MAX_MAGNITUDE = 1e6;

function fail(key: string, what: string, got: unknown): never {
  throw new RangeError(`${key}: ${what}, got ${show(got)}`);
}

/** A safe, short rendering of a bad value for a message (shown as text, never as markup). */
export function show(value: unknown): string {
  if (typeof value === 'string') {
    const s = value.length > 32 ? `${value.slice(0, 32)}…` : value;
    return `"${s}"`;
  }
  if (Array.isArray(value))
    return `[${value.slice(0, 5).map(show).join(', ')}${value.length > 5 ? ', …' : ''}]`;
  if (typeof value === 'number') return Object.is(value, -0) ? '0' : String(value);
  if (value === null || value === undefined) return String(value);
  return typeof value;
}

/** Parses one number written by a person: "45", " -1.5 ", "1e-3"; not "", "1,5" or "0x1". */
function parseNumber(key: string, text: string): number {
  const t = text.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) fail(key, 'expected a number', text);
  return Number(t);
}

function checkNumber(
  key: string,
  value: unknown,
  min = -MAX_MAGNITUDE,
  max = MAX_MAGNITUDE,
): number {
  if (typeof value !== 'number' || !Number.isFinite(value))
    fail(key, 'expected a finite number', value);
  if (value < min || value > max) fail(key, `expected a number from ${min} to ${max}`, value);
  return value === 0 ? 0 : value; // no −0 in the state
}

function numbers(key: string, value: unknown, count: number): number[] {
  let list: unknown[];
  if (typeof value === 'string') {
    const parts = value.split(',');
    if (parts.length !== count) fail(key, `expected ${count} numbers separated by commas`, value);
    list = parts.map((p) => parseNumber(key, p));
  } else if (Array.isArray(value)) {
    if (value.length !== count) fail(key, `expected ${count} numbers`, value);
    list = value;
  } else {
    fail(key, `expected ${count} numbers`, value);
  }
  return list.map((x) => checkNumber(key, x));
}

function one(key: string, value: unknown, min?: number, max?: number): number {
  const x = typeof value === 'string' ? parseNumber(key, value) : value;
  return checkNumber(key, x, min, max);
}

function choice<T extends string>(key: string, value: unknown, options: readonly T[]): T {
  const v = typeof value === 'string' ? value.trim() : value;
  if (typeof v !== 'string' || !(options as readonly string[]).includes(v)) {
    fail(key, `expected one of ${options.join(', ')}`, value);
  }
  return v as T;
}

function nonZero(key: string, v: number[]): number[] {
  if (v.every((x) => x === 0)) fail(key, 'must not be all zeros', v.join(','));
  const n = Math.hypot(...v);
  if (!(n > 1e-12)) fail(key, 'is too short to give a direction', v.join(','));
  return v;
}

/** An element of Q8, in either of its names (`-k` or the article's `A3B`); stored as `-k`. */
function q8Element(key: string, value: unknown): Q8Element {
  if (typeof value !== 'string')
    fail(key, `expected one of ${Q8_ELEMENTS.join(', ')} or I, A, A2, A3, B, AB, A2B, A3B`, value);
  try {
    return q8Parse(value, key);
  } catch {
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

/** `x:u1,v1,u2,v2;z:…`, or typed lines; a line's two ends must differ. */
function cameraLines(value: unknown): readonly CameraLine[] {
  const key = 'lines';
  let raw: { dir: unknown; nums: unknown[] }[];
  if (typeof value === 'string') {
    const t = value.trim();
    raw =
      t === ''
        ? []
        : t.split(';').map((part, i) => {
            const m = /^\s*([a-zA-Z]*)\s*:(.*)$/.exec(part);
            if (!m)
              fail(
                key,
                `line ${i + 1}: expected a direction and four numbers, x:u1,v1,u2,v2`,
                part,
              );
            const nums = m[2]!.split(',');
            if (nums.length !== 4)
              fail(key, `line ${i + 1}: expected four numbers u1,v1,u2,v2`, part);
            return { dir: m[1]!.toLowerCase(), nums: nums.map((n) => parseNumber(key, n)) };
          });
  } else if (Array.isArray(value)) {
    raw = value.map((l: unknown, i) => {
      const line = l as Partial<CameraLine> | null;
      if (!line || typeof line !== 'object' || !Array.isArray(line.from) || !Array.isArray(line.to))
        fail(key, `line ${i + 1}: expected { dir, from: [u, v], to: [u, v] }`, l);
      if (line.from.length !== 2 || line.to.length !== 2)
        fail(key, `line ${i + 1}: expected two numbers at each end`, l);
      return { dir: line.dir, nums: [...line.from, ...line.to] };
    });
  } else {
    return fail(key, 'expected lines x:u1,v1,u2,v2;…', value);
  }
  if (raw.length > MAX_LINES)
    fail(key, `expected at most ${MAX_LINES} lines`, `${raw.length} lines`);
  return Object.freeze(
    raw.map(({ dir, nums }, i) => {
      if (dir !== 'x' && dir !== 'y' && dir !== 'z')
        fail(key, `line ${i + 1}: expected the direction x, y or z`, dir);
      const [u1, v1, u2, v2] = nums.map((x) => checkNumber(key, x)) as [
        number,
        number,
        number,
        number,
      ];
      if (u1 === u2 && v1 === v2)
        fail(key, `line ${i + 1} has two equal ends: a line needs two points`, `${u1},${v1}`);
      return Object.freeze({
        dir,
        from: Object.freeze([u1, v1] as const),
        to: Object.freeze([u2, v2] as const),
      });
    }),
  );
}

/** The text form of drawn lines, as in a URL. */
export function formatLines(lines: readonly CameraLine[]): string {
  return lines.map((l) => `${l.dir}:${[...l.from, ...l.to].map(formatNumber).join(',')}`).join(';');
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
  projection: (v) => choice('projection', v, ['linear', 'airy'] as const),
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
};

/** True if `key` is one of the state keys. */
export function isStateKey(key: string): key is StateKey {
  return Object.prototype.hasOwnProperty.call(PARSERS, key);
}

/** The text form of a value, as written to attributes and URLs. */
export function formatValue(value: LabState[StateKey]): string {
  if (Array.isArray(value) && value.some((x) => typeof x === 'object'))
    return formatLines(value as readonly CameraLine[]);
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

/**
 * The camera panel's own state keys (embed-api.md, `panel="camera"`): the drawn lines, each
 * two or more points along one straight edge of the scene, and the lens (`none`, `fit` or a
 * k₁). Parsers take the text of an attribute or a URL, or typed values, and throw a RangeError
 * that names the key.
 */
import { checkNumber, fail, one, parseNumber } from './parseValue';

/** A scene direction that a drawn line follows (the camera panel). */
export type SceneAxis = 'x' | 'y' | 'z';

/**
 * A line drawn over the picture along an edge parallel to a scene axis, in picture coordinates:
 * two or more points along the edge (`points`), `from` and `to` its first and last.
 */
export interface CameraLine {
  readonly dir: SceneAxis;
  readonly from: readonly [number, number];
  readonly to: readonly [number, number];
  readonly points: readonly (readonly [number, number])[];
}

/** A line as a host may type it: its points, or its two ends. */
export type CameraLineInput =
  | { readonly dir: SceneAxis; readonly points: readonly (readonly [number, number])[] }
  | {
      readonly dir: SceneAxis;
      readonly from: readonly [number, number];
      readonly to: readonly [number, number];
    };

/** The photo's radial lens distortion: none (k₁ = 0), fitted from the lines, or a given k₁. */
export type LensSetting = 'none' | 'fit' | number;

/** At most this many lines: enough for any picture, few enough to redraw at once. */
export const MAX_LINES = 60;
/** At most this many points on one line: far more than an edge needs to show its curve. */
export const MAX_POINTS = 24;
/** The largest |k₁| accepted, in picture units: beyond it no lens draws a usable picture. */
export const MAX_K1 = 5;

type Point = readonly [number, number];

/** A frozen line of the given points (two or more, not all at one place). */
export function cameraLine(dir: SceneAxis, points: readonly Point[]): CameraLine {
  const pts = Object.freeze(points.map((p) => Object.freeze([p[0], p[1]] as const)));
  return Object.freeze({ dir, from: pts[0]!, to: pts[pts.length - 1]!, points: pts });
}

/** `x:u1,v1,u2,v2[,u3,v3…];z:…`, or typed lines; a line's points must not all coincide. */
export function cameraLines(value: unknown): readonly CameraLine[] {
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
                `line ${i + 1}: expected a direction and two or more points, x:u1,v1,u2,v2`,
                part,
              );
            const nums = m[2]!.split(',');
            if (nums.length < 4 || nums.length % 2)
              fail(
                key,
                `line ${i + 1}: expected two or more points u,v (an even count of numbers, at least four)`,
                part,
              );
            return { dir: m[1]!.toLowerCase(), nums: nums.map((n) => parseNumber(key, n)) };
          });
  } else if (Array.isArray(value)) {
    raw = value.map((l: unknown, i) => {
      const line = l as Partial<CameraLine> | null;
      if (!line || typeof line !== 'object')
        fail(key, `line ${i + 1}: expected { dir, points: [[u, v], …] } or { dir, from, to }`, l);
      if (Array.isArray(line.points)) {
        if (line.points.length < 2) fail(key, `line ${i + 1}: expected two or more points`, l);
        const pts = line.points.map((p: unknown) => {
          if (!Array.isArray(p) || p.length !== 2)
            fail(key, `line ${i + 1}: expected two numbers at each point`, p);
          return p as unknown[];
        });
        // `from` and `to`, when given beside the points, are its first and last (so that
        // `{ ...line, from: p }` moves the first point).
        for (const [end, at] of [
          ['from', 0],
          ['to', pts.length - 1],
        ] as const) {
          const e = line[end] as unknown;
          if (e === undefined) continue;
          if (!Array.isArray(e) || e.length !== 2)
            fail(key, `line ${i + 1}: expected two numbers at each end`, l);
          pts[at] = e as unknown[];
        }
        return { dir: line.dir, nums: pts.flat() };
      }
      if (!Array.isArray(line.from) || !Array.isArray(line.to))
        fail(key, `line ${i + 1}: expected { dir, points: [[u, v], …] } or { dir, from, to }`, l);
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
      const xs = nums.map((x) => checkNumber(key, x));
      const points: Point[] = [];
      for (let k = 0; k + 1 < xs.length; k += 2) points.push([xs[k]!, xs[k + 1]!]);
      if (points.length > MAX_POINTS)
        fail(
          key,
          `line ${i + 1}: expected at most ${MAX_POINTS} points`,
          `${points.length} points`,
        );
      const [u1, v1] = points[0]!;
      if (points.every(([u, v]) => u === u1 && v === v1))
        fail(
          key,
          points.length === 2
            ? `line ${i + 1} has two equal ends: a line needs two points`
            : `line ${i + 1} has all its points at one place: a line needs two`,
          `${u1},${v1}`,
        );
      return cameraLine(dir, points);
    }),
  );
}

/** The text form of drawn lines, as in a URL. */
export function formatLines(lines: readonly CameraLine[], format: (x: number) => string): string {
  return lines.map((l) => `${l.dir}:${l.points.flat().map(format).join(',')}`).join(';');
}

/** `none`, `fit`, or a number k₁ with |k₁| ≤ MAX_K1 (picture units). */
export function lensSetting(value: unknown): LensSetting {
  const key = 'lens';
  const t = typeof value === 'string' ? value.trim() : value;
  if (t === 'none' || t === 'fit') return t;
  if (typeof t === 'string' && !/^[+\-\d.]/.test(t))
    fail(key, 'expected none, fit or a number k₁', value);
  return one(key, t, -MAX_K1, MAX_K1);
}

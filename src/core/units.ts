/**
 * Angles and their units. The core works in radians; the state, the URL and the fields hold
 * degrees. Both are numbers marked with their unit (after excalidraw's `packages/math` types):
 * a plain number is accepted as either, so callers of the core pass numbers as before, but a
 * value typed in one unit is a type error where the other is asked for — degrees from the
 * state handed to `rotationX` without `radians()`, say.
 */

/** A number of radians (the core's unit). */
export type Radians = number & { readonly __unit?: 'radians' };

/** A number of degrees (the state's, the URL's and the fields' unit). */
export type Degrees = number & { readonly __unit?: 'degrees' };

/** π/180: radians in one degree. */
export const DEG = Math.PI / 180;

/** Degrees to radians. Any finite number in, its value times π/180 out; NaN stays NaN. */
export function radians(angle: Degrees): Radians {
  return angle * DEG;
}

/** Radians to degrees. Any finite number in, its value times 180/π out; NaN stays NaN. */
export function degrees(angle: Radians): Degrees {
  return angle / DEG;
}

/**
 * `x` with −0 made +0, anything else as it is (NaN included): the state, the URL and the page
 * never show "−0", which arithmetic produces (−1 × 0) though it is the same number as 0.
 */
export function withoutNegativeZero(x: number): number {
  return x === 0 ? 0 : x;
}

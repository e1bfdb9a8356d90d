/**
 * The state in words, for screen readers: numbers as a person would read them aloud, degrees
 * said as degrees, minus signs as "minus". Used by the panels' live summaries and their 3-D
 * views' descriptions.
 */
import type { Derived, LabState } from '../state';

/** A number to `digits` decimals, without trailing zeros, "minus" for a negative sign. */
export function spoken(x: number, digits = 1): string {
  const v = Number(x.toFixed(digits));
  const s = String(Math.abs(v)); // −0 too: its sign is not spoken
  return v < 0 ? `minus ${s}` : s;
}

/** A phrase as the start of a sentence. */
export const sentence = (s: string): string => s.charAt(0).toUpperCase() + s.slice(1);

export const degrees = (x: number, digits = 1): string => `${spoken(x, digits)} degrees`;

export const triple = (v: readonly number[], digits = 2): string =>
  v.map((x) => spoken(x, digits)).join(', ');

/** "the t is turned 60 degrees about 0.47, 0.36, 0.8" */
export function rotationWords(d: Derived): string {
  const q = d.quat;
  // The turn the matrix makes, in [0°, 180°] (the state's angle may be any).
  const turn = (2 * Math.acos(Math.min(1, Math.abs(q[0]))) * 180) / Math.PI;
  if (turn < 1e-9) return 'the t is not turned';
  const sign = Math.sign(q[0]) || 1;
  const u = [q[1] * sign, q[2] * sign, q[3] * sign];
  const m = Math.hypot(...u) || 1;
  return `the t is turned ${degrees(turn)} about ${triple(u.map((x) => x / m))}`;
}

/** "eye at 0, 0, 0, turned 25 degrees right, looking 15 degrees down, picture plane at 1.3" */
export function viewerWords(s: LabState): string {
  const turn =
    s.yaw === 0
      ? 'facing straight ahead'
      : `turned ${degrees(Math.abs(s.yaw))} ${s.yaw > 0 ? 'right' : 'left'}`;
  const look =
    s.pitch === 0
      ? 'looking level'
      : `looking ${degrees(Math.abs(s.pitch))} ${s.pitch > 0 ? 'up' : 'down'}`;
  return `the eye at ${triple(s.eye)}, ${turn}, ${look}, the picture plane at ${spoken(s.d, 2)}`;
}

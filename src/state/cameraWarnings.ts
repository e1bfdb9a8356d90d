/**
 * Where a camera recovered from lines is fragile, said in words (issue 28): a vanishing point
 * far outside the frame, two directions that run nearly the same way in the picture, a lens
 * fitted from too few points; and what an off-centre principal point would do to d.
 */
import type { Vec2 } from '../core';
import type { SceneAxis } from './cameraKeys';
import type { LensDerived, StraightLine } from './cameraLens';
import { DEG } from '../core/units';

const AXES: readonly SceneAxis[] = ['x', 'y', 'z'];

/** A vanishing point farther than this many half-widths from the principal point is fragile. */
export const FAR_VANISHING_POINT = 10;
/** Two directions whose lines run closer than this in the picture (degrees) are hard to tell apart. */
export const NEAR_PARALLEL_DEGREES = 10;
/** How far off centre a photo's principal point may be, as a fraction of its width (a phone's few per cent). */
export const OFF_CENTRE = 0.035;
/** A fitted k₁ is fragile with fewer points beyond the lines' two ends than this. */
export const FEW_LENS_POINTS = 4;

/** The mean direction of some lines in the picture, in degrees in [0, 180) (doubled angles averaged). */
function meanDirection(lines: readonly StraightLine[]): number | null {
  let c = 0;
  let s = 0;
  for (const l of lines) {
    const a = Math.atan2(l.to[1] - l.from[1], l.to[0] - l.from[0]);
    const w = Math.hypot(l.to[0] - l.from[0], l.to[1] - l.from[1]);
    c += w * Math.cos(2 * a);
    s += w * Math.sin(2 * a);
  }
  if (!(Math.hypot(c, s) > 0)) return null;
  return (((Math.atan2(s, c) / 2 / DEG) % 180) + 180) % 180;
}

export function warningsOf(input: {
  readonly vps: { readonly [A in SceneAxis]: Vec2 | null };
  readonly principal: Vec2;
  readonly halfWidth: number;
  readonly straight: readonly StraightLine[];
  readonly dirs: readonly SceneAxis[];
  readonly lens: LensDerived;
}): string[] {
  const { vps, principal, halfWidth, straight, dirs, lens } = input;
  const out: string[] = [];
  for (const a of AXES) {
    const vp = vps[a];
    if (!vp) continue;
    const far = Math.hypot(vp[0] - principal[0], vp[1] - principal[1]) / halfWidth;
    if (far > FAR_VANISHING_POINT)
      out.push(
        `The ${a} vanishing point is ${far.toFixed(0)} half-widths from the principal point: ${a}’s edges are nearly parallel to the picture, so a small error in them moves it far, and d and the angles with it.`,
      );
  }
  const mean = AXES.map((a) => meanDirection(straight.filter((_, i) => dirs[i] === a)));
  for (let i = 0; i < 3; i++)
    for (let j = i + 1; j < 3; j++) {
      const [p, q] = [mean[i], mean[j]];
      if (p === null || q === null || p === undefined || q === undefined) continue;
      const apart = Math.min(Math.abs(p - q), 180 - Math.abs(p - q));
      // Lines that converge steeply tell their families apart however alike their mean
      // directions; only families of nearly parallel lines that run alike are confusable.
      const vp = (a: SceneAxis): number => {
        const v = vps[a];
        return v ? Math.hypot(v[0] - principal[0], v[1] - principal[1]) / halfWidth : Infinity;
      };
      if (apart < NEAR_PARALLEL_DEGREES && vp(AXES[i]!) > 3 && vp(AXES[j]!) > 3)
        out.push(
          `The ${AXES[i]} and ${AXES[j]} lines run nearly the same way in the picture (${apart.toFixed(1)}° apart): each family’s lines nearly parallel too, so which is which hangs on small differences, and a small error moves both vanishing points far.`,
        );
    }
  if (lens.fitted && lens.sigma !== null && Number.isFinite(lens.sigma)) {
    const spare = straight.reduce(
      (n, l) => n + (l.points.length >= 3 ? l.points.length - 2 : 0),
      0,
    );
    if (spare < FEW_LENS_POINTS)
      out.push(
        `Only ${spare} point${spare === 1 ? '' : 's'} beyond the lines’ ends tell${spare === 1 ? 's' : ''} the lens: add points along the edges, nearest the picture’s sides, for a surer k₁.`,
      );
  }
  return out;
}

/**
 * The largest change of d when the assumed principal point moves OFF_CENTRE of the frame's
 * width (2·halfWidth) in any of eight directions; `dAt` recovers d for a principal point.
 */
export function offCentreOf(
  dAt: (principal: Vec2) => number | null,
  principal: Vec2,
  d: number,
  halfWidth: number,
): number | null {
  const r = OFF_CENTRE * 2 * halfWidth;
  let worst = 0;
  for (let k = 0; k < 8; k++) {
    const a = (k * Math.PI) / 4;
    const other = dAt([principal[0] + r * Math.cos(a), principal[1] + r * Math.sin(a)]);
    if (other === null) return null;
    worst = Math.max(worst, Math.abs(other - d));
  }
  return worst;
}

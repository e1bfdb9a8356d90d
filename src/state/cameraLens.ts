/**
 * The camera panel's lens (embed-api.md, `lens` and `derived.camera.lens`): each drawn line's
 * points corrected for the lens's radial distortion (§1's barrel and pincushion), and the
 * straight line through them that the vanishing points are found from. The k₁ is none (0),
 * given, or fitted by the plumb-line method (core `fitRadialDistortion`) from the lines of three
 * or more points.
 */
import type { Vec2 } from '../core';
import { fitLine, fitRadialDistortion, undistortPoint } from '../core';
import type { CameraLine, LensSetting } from './cameraKeys';

/** A drawn line, its points corrected, and the straight line that fits them best. */
export interface StraightLine {
  /** The corrected points, in the drawn order. */
  readonly points: readonly Vec2[];
  /** The fitted line's ends: the outermost corrected points carried onto it. */
  readonly from: Vec2;
  readonly to: Vec2;
  /** Each corrected point's perpendicular distance from the fitted line. */
  readonly residuals: readonly number[];
}

/**
 * The total-least-squares line through two or more points (not all at one place): its ends are
 * the outermost points carried onto it, so that a two-point line is itself.
 */
export function straighten(points: readonly Vec2[]): StraightLine {
  if (points.length === 2) return { points, from: points[0]!, to: points[1]!, residuals: [0, 0] };
  const { centre, direction, residuals } = fitLine(points);
  let lo = Infinity;
  let hi = -Infinity;
  for (const [u, v] of points) {
    const t = (u - centre[0]) * direction[0] + (v - centre[1]) * direction[1];
    lo = Math.min(lo, t);
    hi = Math.max(hi, t);
  }
  return {
    points,
    from: [centre[0] + lo * direction[0], centre[1] + lo * direction[1]],
    to: [centre[0] + hi * direction[0], centre[1] + hi * direction[1]],
    residuals,
  };
}

/** The lens in use: `derived.camera.lens`. */
export interface LensDerived {
  /** The k₁ in use (0 for `none`), picture units. */
  readonly k1: number;
  /** The corrected points' rms distance from their lines (lines of three or more points; null without one). */
  readonly rms: number | null;
  /** Additions: one standard deviation of a fitted k₁ (null when given; Infinity when the edges cannot tell), */
  readonly sigma: number | null;
  /** whether it was fitted, */
  readonly fitted: boolean;
  /** the lens's centre (the principal point as given: the orthocentre would depend on k₁), */
  readonly centre: Vec2;
  /** and why no k₁ could be fitted, or why a given one does not suit the points, in words. */
  readonly problem: string | null;
}

/** A line's points corrected by k₁ about the principal point; null where one lies past a barrel lens's fold. */
export function corrected(line: CameraLine, k1: number, principal: Vec2): Vec2[] | null {
  if (k1 === 0) return line.points.map((p) => [p[0], p[1]]);
  try {
    return line.points.map((p) => undistortPoint(p, k1, principal));
  } catch (e) {
    if (e instanceof RangeError) return null;
    throw e;
  }
}

/** The k₁ of a `lens` setting for these lines, fitted when asked, about the principal point. */
export function lensOf(
  lines: readonly CameraLine[],
  setting: LensSetting,
  principal: Vec2,
): LensDerived {
  const long = lines.filter((l) => l.points.length >= 3);
  const rmsAt = (k1: number): number | null => {
    if (!long.length) return null;
    let sum = 0;
    let count = 0;
    for (const l of long) {
      const pts = corrected(l, k1, principal);
      if (!pts) return null;
      for (const r of straighten(pts).residuals) sum += r * r;
      count += pts.length;
    }
    return Math.sqrt(sum / count);
  };
  if (setting === 'none')
    return { k1: 0, rms: rmsAt(0), sigma: null, fitted: false, centre: principal, problem: null };
  if (typeof setting === 'number') {
    const bad = lines.findIndex((l) => !corrected(l, setting, principal));
    return {
      k1: setting,
      rms: bad < 0 ? rmsAt(setting) : null,
      sigma: null,
      fitted: false,
      centre: principal,
      problem:
        bad < 0
          ? null
          : `Line ${bad + 1} has a point beyond the edge of what a barrel lens of k₁ = ${setting} shows (its fold): no straight edge could appear there. Is k₁ too strongly negative?`,
    };
  }
  if (!long.length)
    return {
      k1: 0,
      rms: null,
      sigma: null,
      fitted: true,
      centre: principal,
      problem:
        'The lens is fitted from lines of three or more points along one edge: add points along an edge (click along it) to see how it bends.',
    };
  const fit = fitRadialDistortion(
    long.map((l) => l.points),
    principal,
  );
  const spare = long.reduce((n, l) => n + l.points.length - 2, 0);
  return {
    k1: fit.k1,
    rms: fit.rms,
    sigma: fit.sigma,
    fitted: true,
    centre: principal,
    problem: Number.isFinite(fit.sigma)
      ? null
      : spare < 2
        ? 'One point beyond two on the lines cannot tell the lens: add points along the edges.'
        : 'These edges cannot tell the lens: they all run through the principal point, where a radial distortion leaves a line straight. Trace edges nearer the picture’s sides.',
  };
}

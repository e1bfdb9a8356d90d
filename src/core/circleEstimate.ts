/**
 * A second, independent way to d (§2.2 turned round): a circle lying flat projects to an
 * ellipse (§2.2, Appendix 1), and where that ellipse would meet the horizon — at two complex
 * points, the images of the plane's "circular points" — the picture must satisfy
 * (u − p_u)² + (v − p_v)² + d² = 0, p the principal point. So five points on the image of a
 * circle, the horizon through two vanishing points and the principal point give d, with no use
 * of the right angles that the vanishing points' d rests on (Eq 4).
 */
import { checkPoint } from './validate';
import type { Vec2 } from './types';

/** A u² + B uv + C v² + D u + E v + F = 0, as in `conicImage`. */
export type ConicCoefficients = readonly [number, number, number, number, number, number];

/** The determinant of a square matrix by Gaussian elimination with partial pivoting. */
function det(m: number[][]): number {
  const a = m.map((r) => [...r]);
  const n = a.length;
  let out = 1;
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(a[r]![c]!) > Math.abs(a[p]![c]!)) p = r;
    if (a[p]![c] === 0) return 0;
    if (p !== c) {
      [a[p], a[c]] = [a[c]!, a[p]!];
      out = -out;
    }
    out *= a[c]![c]!;
    for (let r = c + 1; r < n; r++) {
      const f = a[r]![c]! / a[c]![c]!;
      for (let k = c; k < n; k++) a[r]![k]! -= f * a[c]![k]!;
    }
  }
  return out;
}

/**
 * The conic through five points of the picture, scaled so that its largest |coefficient| is 1.
 * The points are first moved to their centroid and scaled to a mean distance of √2 (Hartley's
 * normalisation), so the answer holds its precision for points far from the origin.
 * Not exactly five points, a non-finite coordinate, two equal points or four on one line (no
 * single conic passes through them, or a pair of lines does) is a RangeError.
 */
export function conicThroughPoints(points: readonly Vec2[]): ConicCoefficients {
  if (!Array.isArray(points) || points.length !== 5)
    throw new RangeError('points must be exactly five points [u, v]');
  const ps = points.map((p, i) => checkPoint(p, `points[${i}]`));
  const cu = ps.reduce((s, p) => s + p[0], 0) / 5;
  const cv = ps.reduce((s, p) => s + p[1], 0) / 5;
  const mean = ps.reduce((s, p) => s + Math.hypot(p[0] - cu, p[1] - cv), 0) / 5;
  if (!(mean > 0)) throw new RangeError('points: five equal points give no conic');
  const s = Math.SQRT2 / mean;
  for (let i = 0; i < 5; i++)
    for (let j = i + 1; j < 5; j++)
      if (Math.hypot(ps[i]![0] - ps[j]![0], ps[i]![1] - ps[j]![1]) * s < 1e-9)
        throw new RangeError(`points[${i}] and points[${j}] are the same point`);
  const rows = ps.map(([u, v]) => {
    const x = (u - cu) * s;
    const y = (v - cv) * s;
    return [x * x, x * y, y * y, x, y, 1];
  });
  // The null vector of the 5 × 6 system: signed 5 × 5 minors.
  const n = [0, 1, 2, 3, 4, 5].map(
    (j) => (j % 2 ? -1 : 1) * det(rows.map((r) => r.filter((_, k) => k !== j))),
  );
  const size = Math.max(...n.map(Math.abs));
  if (!(size > 1e-12))
    throw new RangeError('points: no single conic passes through them (four lie on one line)');
  const [a, b, c, d, e, f] = n.map((x) => x / size) as [
    number,
    number,
    number,
    number,
    number,
    number,
  ];
  // A degenerate conic (a pair of lines) has a zero 3 × 3 determinant; judged where the points
  // are normalised, so that the test does not depend on where or how large the ellipse is.
  const m = [
    [a, b / 2, d / 2],
    [b / 2, c, e / 2],
    [d / 2, e / 2, f],
  ];
  if (Math.abs(det(m)) < 1e-10)
    throw new RangeError('points: they lie on a pair of lines, not on an ellipse');
  // Back to picture coordinates: x = s(u − cu), y = s(v − cv).
  const A = a * s * s;
  const B = b * s * s;
  const C = c * s * s;
  const D = -2 * A * cu - B * cv + d * s;
  const E = -2 * C * cv - B * cu + e * s;
  const F = A * cu * cu + B * cu * cv + C * cv * cv - d * s * cu - e * s * cv + f;
  const out = [A, B, C, D, E, F];
  const big = Math.max(...out.map(Math.abs));
  return out.map((x) => x / big + 0) as unknown as ConicCoefficients;
}

/**
 * d from the image of a circle that lies in a plane whose vanishing line (the horizon, for a
 * circle lying flat) passes through `horizon[0]` and `horizon[1]`, for the principal point
 * `principal` (the foot of the line of sight). The conic meets that line at two complex
 * conjugate points; for either, (u − p_u)² + (v − p_v)² = −d². `d` comes from its real part;
 * `residual` is |imaginary part| / |value|, 0 for a perfect circle and a measure of how far the
 * five points are from one. A conic that is not an ellipse, two equal horizon points, a horizon
 * that meets the ellipse, or points that give no real d is a RangeError.
 */
export function distanceFromCircleImage(
  conic: ConicCoefficients,
  horizon: readonly [Vec2, Vec2],
  principal: Vec2,
): { d: number; residual: number } {
  if (
    !Array.isArray(conic) ||
    conic.length !== 6 ||
    !conic.every((x) => typeof x === 'number' && Number.isFinite(x))
  )
    throw new RangeError('conic must be six finite coefficients [A, B, C, D, E, F]');
  if (!Array.isArray(horizon) || horizon.length !== 2)
    throw new RangeError('horizon must be two points [[u1, v1], [u2, v2]]');
  const h0 = checkPoint(horizon[0], 'horizon[0]');
  const h1 = checkPoint(horizon[1], 'horizon[1]');
  const p = checkPoint(principal, 'principal');
  const [A, B, C, D, E, F] = conic;
  if (!(B * B - 4 * A * C < 0))
    throw new RangeError('conic: the five points are not on an ellipse');
  const du = h1[0] - h0[0];
  const dv = h1[1] - h0[1];
  const len = Math.hypot(du, dv);
  if (!(len > 0)) throw new RangeError('horizon: its two points are the same');
  // Along the horizon, x(t) = h0 + t·(du, dv)/len: the conic is a quadratic in t.
  const tu = du / len;
  const tv = dv / len;
  const q = (u: number, v: number): number => A * u * u + B * u * v + C * v * v + D * u + E * v + F;
  const a2 = A * tu * tu + B * tu * tv + C * tv * tv;
  const a1 =
    2 * A * h0[0] * tu + B * (h0[0] * tv + h0[1] * tu) + 2 * C * h0[1] * tv + D * tu + E * tv;
  const a0 = q(h0[0], h0[1]);
  const disc = a1 * a1 - 4 * a2 * a0;
  if (!(disc < 0))
    throw new RangeError(
      'horizon: it meets the ellipse, so the ellipse is not a circle lying flat below or above the eye',
    );
  // t = α + iβ
  const alpha = -a1 / (2 * a2);
  const beta = Math.sqrt(-disc) / (2 * Math.abs(a2));
  // x − p and y − p as complex numbers: (xr + i xi), (yr + i yi).
  const xr = h0[0] + alpha * tu - p[0];
  const xi = beta * tu;
  const yr = h0[1] + alpha * tv - p[1];
  const yi = beta * tv;
  const re = xr * xr - xi * xi + yr * yr - yi * yi;
  const im = 2 * (xr * xi + yr * yi);
  if (!(-re > 0)) throw new RangeError('conic: these points give no real d');
  return { d: Math.sqrt(-re), residual: Math.abs(im) / Math.hypot(re, im) };
}

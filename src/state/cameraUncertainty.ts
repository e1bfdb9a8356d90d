/**
 * How sure the recovered camera is (embed-api.md, `derived.camera.uncertainty`): one standard
 * deviation of d, yaw, pitch, roll and the field of view, by first-order propagation. The
 * points' scatter σ is estimated from how far they lie from lines through their direction's
 * vanishing point (per degree of freedom left: each vanishing point takes two, each line one,
 * a fitted k₁ one); each point's pull on the answer is found by moving it across its line; a
 * fitted k₁ adds its own standard deviation's share. First order: right while the scatter is
 * small beside the lines' lengths, an overstatement for far larger scatter. Where nothing is left over to estimate σ
 * from (two lines of two points in each of two directions determine the camera exactly), the
 * uncertainty is null.
 */
import type { Vec2 } from '../core';
import { vanishingPointOfLines, viewerFromVanishingPoints } from '../core';
import type { SceneAxis } from './cameraKeys';
import type { StraightLine } from './cameraLens';
import { straighten } from './cameraLens';
import { DEG } from '../core/units';

const AXES: readonly SceneAxis[] = ['x', 'y', 'z'];

/** One standard deviation of each of the camera's numbers (degrees for the angles); null: not known. */
export interface CameraUncertainty {
  readonly d: number | null;
  readonly yaw: number | null;
  readonly pitch: number | null;
  readonly roll: number | null;
  readonly fov: number | null;
}

export const UNKNOWN_UNCERTAINTY: CameraUncertainty = Object.freeze({
  d: null,
  yaw: null,
  pitch: null,
  roll: null,
  fov: null,
});

type Values = readonly [number, number, number, number, number];

/** d, yaw, pitch, roll, fov (degrees) from straight lines, or null where no camera follows. */
export function solveCamera(
  lines: readonly { readonly dir: SceneAxis; readonly line: StraightLine }[],
  principal: Vec2,
  halfWidth: number,
): { values: Values; vps: Partial<Record<SceneAxis, Vec2>> } | null {
  const vps: Partial<Record<SceneAxis, Vec2>> = {};
  for (const a of AXES) {
    const mine = lines.filter((l) => l.dir === a);
    if (mine.length < 2) continue;
    try {
      const r = vanishingPointOfLines(mine.map(({ line }) => [line.from, line.to] as const));
      if (r.point) vps[a] = r.point;
    } catch (e) {
      if (!(e instanceof RangeError)) throw e;
    }
  }
  if (Object.keys(vps).length < 2) return null;
  try {
    const v = viewerFromVanishingPoints(vps, { principal });
    const fov = (2 * Math.atan(halfWidth / v.d)) / DEG;
    return { values: [v.d, v.yaw / DEG, v.pitch / DEG, v.roll / DEG, fov], vps };
  } catch (e) {
    if (e instanceof RangeError) return null;
    throw e;
  }
}

/**
 * The sum of squared distances of points from the best line through p: the line along the
 * scatter matrix's larger eigenvector, the distances summed directly (the smaller eigenvalue as
 * a difference of large numbers would lose them to rounding when the points lie far from p).
 */
function scatterThrough(points: readonly Vec2[], p: Vec2): number {
  let suu = 0;
  let svv = 0;
  let suv = 0;
  for (const [u, v] of points) {
    suu += (u - p[0]) ** 2;
    svv += (v - p[1]) ** 2;
    suv += (u - p[0]) * (v - p[1]);
  }
  const angle = 0.5 * Math.atan2(2 * suv, suu - svv);
  const [nu, nv] = [-Math.sin(angle), Math.cos(angle)];
  let sum = 0;
  for (const [u, v] of points) sum += ((u - p[0]) * nu + (v - p[1]) * nv) ** 2;
  return sum;
}

/** a − b for angles in degrees, the short way round. */
const angleDiff = (a: number, b: number): number => ((((a - b + 180) % 360) + 360) % 360) - 180;
const diff = (a: Values, b: Values): number[] =>
  a.map((x, i) => (i >= 1 && i <= 3 ? angleDiff(x, b[i]!) : x - b[i]!));

/**
 * The camera's uncertainty from lines already corrected by k₁ (`corrected(k1)` gives them again
 * for another k₁, for a fitted k₁'s share; `k1Sigma` its standard deviation, null when given).
 */
export function uncertaintyOf(
  dirs: readonly SceneAxis[],
  correctedAt: (k1: number) => readonly (readonly Vec2[])[] | null,
  k1: number,
  k1Sigma: number | null,
  principal: Vec2,
  halfWidth: number,
): CameraUncertainty {
  const points = correctedAt(k1);
  if (!points) return UNKNOWN_UNCERTAINTY;
  const straight = points.map((p, i) => ({ dir: dirs[i]!, line: straighten(p) }));
  const base = solveCamera(straight, principal, halfWidth);
  if (!base) return UNKNOWN_UNCERTAINTY;
  // The scatter left once each line runs through its direction's vanishing point.
  let sum = 0;
  let count = 0;
  let params = 0;
  const used = straight.map((l) => l.dir in base.vps);
  for (const a of AXES) if (base.vps[a]) params += 2;
  straight.forEach((l, i) => {
    if (!used[i]) return;
    sum += scatterThrough(l.line.points, base.vps[l.dir]!);
    count += l.line.points.length;
    params += 1;
  });
  if (k1Sigma !== null) params += 1;
  const freedom = count - params;
  if (freedom <= 0) return UNKNOWN_UNCERTAINTY;
  const sigma2 = sum / freedom;

  const variance = [0, 0, 0, 0, 0];
  const h = 1e-5 * halfWidth;
  let lost = false;
  straight.forEach((l, i) => {
    if (!used[i] || lost) return;
    const { from, to } = l.line;
    const len = Math.hypot(to[0] - from[0], to[1] - from[1]);
    const n: Vec2 = [-(to[1] - from[1]) / len, (to[0] - from[0]) / len];
    l.line.points.forEach((p, k) => {
      if (lost) return;
      const at = (s: number): Values | null => {
        const moved = l.line.points.map((q, j): Vec2 =>
          j === k ? [p[0] + s * n[0], p[1] + s * n[1]] : q,
        );
        const lines = straight.map((m, j) =>
          j === i ? { dir: m.dir, line: straighten(moved) } : m,
        );
        return solveCamera(lines, principal, halfWidth)?.values ?? null;
      };
      const plus = at(h);
      const minus = at(-h);
      if (!plus || !minus) return void (lost = true);
      diff(plus, minus).forEach((g, c) => (variance[c]! += sigma2 * (g / (2 * h)) ** 2));
    });
  });
  if (lost) return UNKNOWN_UNCERTAINTY;
  if (k1Sigma !== null) {
    if (!Number.isFinite(k1Sigma)) return UNKNOWN_UNCERTAINTY;
    const hk = 1e-3 * Math.max(k1Sigma, 1e-6);
    const valuesAt = (k: number): Values | null => {
      const pts = correctedAt(k);
      if (!pts) return null;
      const lines = pts.map((p, i) => ({ dir: dirs[i]!, line: straighten(p) }));
      return solveCamera(lines, principal, halfWidth)?.values ?? null;
    };
    const plus = valuesAt(k1 + hk);
    const minus = valuesAt(k1 - hk);
    if (!plus || !minus) return UNKNOWN_UNCERTAINTY;
    diff(plus, minus).forEach((g, c) => (variance[c]! += ((k1Sigma * g) / (2 * hk)) ** 2));
  }
  const [d, yaw, pitch, roll, fov] = variance.map(Math.sqrt) as unknown as Values;
  return Object.freeze({ d, yaw, pitch, roll, fov });
}

/**
 * Adding and removing the points of a drawn line (a line of many points along one straight edge,
 * embed-api.md `lines`): a new point goes where it lies along the line, so the points stay in
 * order from one end to the other.
 */
import type { Vec2 } from '../../core';
import type { CameraLine } from '../../state';
import { cameraLine } from '../../state';

/** The line with `p` added in its place along the line (before the first, after the last, or between). */
export function withPoint(line: CameraLine, p: Vec2): CameraLine {
  const [a, b] = [line.from, line.to];
  const du = b[0] - a[0];
  const dv = b[1] - a[1];
  const len2 = du * du + dv * dv;
  const t = (q: readonly [number, number] | Vec2): number =>
    len2 > 0 ? ((q[0] - a[0]) * du + (q[1] - a[1]) * dv) / len2 : 0;
  const tp = t(p);
  const at = line.points.findIndex((q) => t(q) > tp);
  const points = [...line.points];
  points.splice(at < 0 ? points.length : at, 0, [p[0], p[1]]);
  return cameraLine(line.dir, points);
}

/** The line without its k-th point; a line keeps at least two. */
export function withoutPoint(line: CameraLine, k: number): CameraLine {
  if (line.points.length <= 2) return line;
  return cameraLine(
    line.dir,
    line.points.filter((_, j) => j !== k),
  );
}

/**
 * The group's own picture in the camera panel (a first try that needs nothing): the group's
 * scene as its viewer sees it in linear perspective, with a round plate lying on the floor of
 * the boxes scene, and lines and points traced on it exactly — along a box's edges, on the
 * plate's image — to start from, or shaken a little to look hand-drawn.
 */
import type { Vec2, Vec3 } from '../../core';
import { circlePoints, clipPolylines, projectLinear } from '../../core';
import type { CameraLine, LabState, SceneAxis } from '../../state';
import { cameraLine, rotationOf, viewerOf, worldOf } from '../../state';
import { svgEl } from '../panel';
import { pictureFrame, scenePaths } from '../picture/svg';
import type { CameraFrame } from './frame';

/** A round plate lying on the floor of the boxes scene: the own picture's reference circle. */
export const PLATE = { centre: [-0.4, -2, 4.5] as Vec3, radius: 0.6 };

/** The state as the camera panel draws it: one eye, linear perspective (Eq 1). */
const linear = (s: LabState): LabState => ({ ...s, projection: 'linear', stereo: 'off' });

/** A point kept to 12 significant digits: exact enough, and a short link. */
export const roundPoint = (p: Vec2): [number, number] => [
  Number(p[0].toPrecision(12)),
  Number(p[1].toPrecision(12)),
];

/** The plate's image (empty if any of it is behind the eye). */
export function platePoints(state: LabState, count = 96): Vec2[] {
  const s = linear(state);
  const { toView } = viewerOf(s);
  const out: Vec2[] = [];
  for (const p of circlePoints(PLATE.centre, [0, 1, 0], PLATE.radius, 0, 2 * Math.PI, count)) {
    const q = projectLinear(toView(p), s.d);
    if (!q) return [];
    out.push(q);
  }
  return out;
}

/** Draws the group's scene into `layer` at the camera frame's scale (and the plate, for boxes). */
export function drawOwnPicture(layer: SVGGElement, state: LabState, f: CameraFrame): void {
  const s = linear(state);
  const world = worldOf(s, rotationOf(s));
  const paths = scenePaths({ ...pictureFrame(s, world), k: f.k, X: f.X, Y: f.Y }, f);
  layer.replaceChildren(svgEl('path', { d: paths.horizon, class: 'horizon' }));
  for (const l of paths.lines)
    layer.append(svgEl('path', { d: l.d, stroke: l.color, 'stroke-width': l.width, fill: 'none' }));
  if (s.scene !== 'boxes') return;
  const pts = platePoints(s);
  if (!pts.length) return;
  const d = pts.map((p, i) => `${i ? 'L' : 'M'}${f.X(p[0]).toFixed(2)},${f.Y(p[1]).toFixed(2)}`);
  layer.append(svgEl('path', { d: `${d.join('')}Z`, class: 'plate' }));
}

/**
 * Lines along the edges of one of Fig 6's boxes as the group's viewer sees them, each labelled
 * by its direction (the box's along, across and vertical edges are x, z and y), cut to what the
 * frame shows so that every end can be seen and reached. Throws a RangeError for another scene.
 */
export function traceBox(state: LabState, f: CameraFrame, name: 'green' | 'blue'): CameraLine[] {
  if (state.scene !== 'boxes') throw new RangeError('Tracing needs the boxes scene (scene=boxes)');
  const s = linear(state);
  const world = worldOf(s, rotationOf(s));
  const { toView } = viewerOf(s);
  const box = world.directions.filter((d) => d.id.startsWith(name));
  const axesOfBox: readonly SceneAxis[] = ['x', 'z', 'y'];
  const colour = box[0]?.color;
  const inset = 8 / f.k;
  const clip = {
    minX: -f.width / 2 / f.k + inset,
    maxX: f.width / 2 / f.k - inset,
    minY: -f.height / 2 / f.k + inset,
    maxY: f.height / 2 / f.k - inset,
  };
  const lines: CameraLine[] = [];
  for (const l of world.lines) {
    if (l.color !== colour || l.points.length !== 2) continue;
    const [a, b] = l.points as [Vec3, Vec3];
    const dir: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const len = Math.hypot(...dir);
    const k = box.findIndex(
      (d) => Math.abs(d.dir[0] * dir[0] + d.dir[1] * dir[1] + d.dir[2] * dir[2]) > 0.999 * len,
    );
    const pa = projectLinear(toView(a), s.d);
    const pb = projectLinear(toView(b), s.d);
    if (k < 0 || !pa || !pb) continue;
    const seen = clipPolylines([[pa, pb]], clip)[0];
    if (!seen || seen.length < 2) continue;
    const [from, to] = [seen[0]!, seen[seen.length - 1]!];
    // Too short to place by hand or to give a direction.
    if (Math.hypot(to[0] - from[0], to[1] - from[1]) * f.k < 12) continue;
    lines.push(cameraLine(axesOfBox[k]!, [roundPoint(from), roundPoint(to)]));
  }
  return lines;
}

/** Five points spread round the plate's image, as `u1,v1,…,u5,v5`. */
export function platePicks(state: LabState): number[] {
  if (state.scene !== 'boxes')
    throw new RangeError('The plate stands in the boxes scene (scene=boxes)');
  const pts = platePoints(state, 100);
  if (!pts.length) throw new RangeError('The plate is behind the eye: turn the viewer to see it');
  return [3, 23, 43, 63, 83].flatMap((i) => roundPoint(pts[i]!));
}

/** Every point moved by up to ±0.4 % of the frame's half-width, the same way each time: hand-drawn lines. */
export function shaken(lines: readonly CameraLine[], halfWidth: number): CameraLine[] {
  let seed = 12345 + lines.length;
  const rand = (): number => {
    seed = (seed * 16807) % 2147483647;
    return (seed / 2147483647 - 0.5) * 0.008 * halfWidth;
  };
  return lines.map((l) =>
    cameraLine(
      l.dir,
      l.points.map((p) => roundPoint([p[0] + rand(), p[1] + rand()])),
    ),
  );
}

/** A new line of direction `dir` near the centre, placed apart from the others of its kind. */
export function lineToAdd(
  dir: SceneAxis,
  lines: readonly CameraLine[],
  f: CameraFrame,
): CameraLine {
  const n = lines.filter((l) => l.dir === dir).length;
  const off = ((n % 5) - 2) * 0.15 * f.halfHeight;
  const w = 0.3 * f.halfWidth;
  const ends: Record<SceneAxis, [Vec2, Vec2]> = {
    x: [
      [-w, off],
      [w, off + 0.02],
    ],
    y: [
      [off, -w],
      [off + 0.02, w],
    ],
    z: [
      [-w, off - 0.1],
      [w, off + 0.1],
    ],
  };
  const [from, to] = ends[dir];
  return cameraLine(dir, [roundPoint(from), roundPoint(to)]);
}

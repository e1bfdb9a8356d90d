/**
 * The first pictures of the panels with a 3-D view (rotation and q8, gimbal, compose, scene),
 * drawn from the core and the default state through each view's first camera
 * (src/panels/viewCameras.ts): the shapes as a line drawing with
 * flat faces, far parts first (firstPictureShapes.ts).
 */
import type { Quat, Vec3 } from '../src/core';
import {
  cross,
  dot,
  figure6Boxes,
  normalize,
  quatFromAxisAngle,
  quatMultiply,
  quatRotate,
} from '../src/core';
import { DEFAULT_STATE, derive, reconcile } from '../src/state';
import { composition } from '../src/panels/compose/composition';
import { RING_RADII, ringPlanes } from '../src/render/gimbalScene';
import { VIEW_CAMERAS } from '../src/panels/viewCameras';
import type { FirstPicture } from '../src/panels/firstPicture';
import { INK } from '../src/panels/firstPicture';
import type { Vec2 } from './firstPictureSketch';
import { Sketch, circlePath, pathThrough, pinhole } from './firstPictureSketch';
import type { Face } from './firstPictureShapes';
import {
  AXIS,
  H,
  W,
  add,
  arrow,
  circle3,
  drawFaces,
  drawT,
  facingFace,
  scale,
  shade,
  sub,
} from './firstPictureShapes';

/** The rotation panel's view (and the q8 panel's, which shows the same rotation at first). */
export function rotationPicture(): FirstPicture {
  const eye = VIEW_CAMERAS.rotation.position;
  const cam = pinhole(VIEW_CAMERAS.rotation, W, H);
  const sketch = new Sketch(W, H, 'view', 'The t turned by the rotation of Eq 9, in 3-D');
  const first = reconcile(DEFAULT_STATE);
  const { quat, axisAngle } = derive(first);
  const sphere = { stroke: '#7a8fb8', width: 0.7, opacity: 0.45 };
  const X: Vec3 = [1, 0, 0];
  const Y: Vec3 = [0, 1, 0];
  const Z: Vec3 = [0, 0, 1];
  const rings = [circle3([0, 0, 0], X, Z, 1)];
  for (const turn of [0, Math.PI / 3, (2 * Math.PI) / 3])
    rings.push(circle3([0, 0, 0], [Math.cos(turn), 0, -Math.sin(turn)], Y, 1));
  for (const y of [-Math.SQRT1_2, Math.SQRT1_2]) rings.push(circle3([0, y, 0], X, Z, Math.SQRT1_2));
  sketch.path(rings.map((r) => pathThrough(r.map((p) => cam(p).at))).join(''), sphere);
  arrow(sketch, cam, X, 1.7, AXIS.x, 'x', 1.6);
  arrow(sketch, cam, Y, 1.7, AXIS.y, 'y', 1.6);
  arrow(sketch, cam, Z, 1.7, AXIS.z, 'z', 1.6);
  // The t's own axes start inside it: each is drawn from where it leaves the t (u past the
  // stem, v past its top, w past the lid that faces the eye; w under the t if it points away).
  const body: [Vec3, string, string, number][] = [
    [X, AXIS.x, 'u', 0.16],
    [Y, AXIS.y, 'v', 1],
    [Z, AXIS.z, 'w', 0.14],
  ];
  const away = dot(quatRotate(quat, Z), eye) < 0;
  if (away) arrow(sketch, cam, quatRotate(quat, Z), 1.25, AXIS.z, 'w', 2.6, 0.85);
  drawT(sketch, cam, eye, quat);
  for (const [dir, color, letter, from] of body)
    if (!(away && letter === 'w'))
      arrow(sketch, cam, quatRotate(quat, dir), 1.25, color, letter, 2.6, 0.85, from);
  if (axisAngle.angle !== 0 || first.mode === 'axis') {
    const o = cam([0, 0, 0]).at;
    const handle = cam(normalize(axisAngle.axis)).at;
    sketch.path(pathThrough([o, handle]), { stroke: '#1e8449', width: 2.2, opacity: 0.8 });
    sketch.path(circlePath(handle, 5.5), { fill: '#1e8449' });
  }
  return sketch.done();
}

/** The gimbal panel's view (render/gimbalScene.ts): the rings, outer to inner, and the t. */
export function gimbalPicture(): FirstPicture {
  const eye = VIEW_CAMERAS.gimbal.position;
  const cam = pinhole(VIEW_CAMERAS.gimbal, W, H);
  const sketch = new Sketch(W, H, 'view', 'A gimbal: three nested rings with the t inside');
  const { order, frame, angles } = DEFAULT_STATE;
  const unit: Record<string, Vec3> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
  const color: Record<string, string> = { X: AXIS.x, Y: AXIS.y, Z: AXIS.z };
  const planes = ringPlanes(order, frame);
  const { sequence } = planes;
  const letters = planes.pivots;
  const normals = planes.normals.map((l) => unit[l]!);
  const radii = RING_RADII;
  for (const [k, dir] of (['x', 'y', 'z'] as const).entries())
    arrow(sketch, cam, Object.values(unit)[k]!, 2.5, AXIS[dir], dir, 0.9, 0.7);
  let q: Quat = [1, 0, 0, 0];
  const backs: string[] = [];
  const fronts: { d: string; color: string }[] = [];
  const tags: { at: Vec2; text: string; color: string }[] = [];
  letters.forEach((letter, k) => {
    const turn = angles[sequence[k]!]! * (Math.PI / 180);
    q = quatMultiply(q, quatFromAxisAngle(unit[letter]!, turn));
    const n = normals[k]!;
    const a = unit[letter]!;
    const b = cross(n, a);
    const ring = circle3([0, 0, 0], quatRotate(q, a), quatRotate(q, b), radii[k]!, 96);
    // The half of the ring nearer the eye is drawn over the t, the other half under it.
    const near = (p: Vec3): boolean => dot(p, normalize(eye)) > 0;
    const halves: Vec3[][] = [[]];
    let side = near(ring[0]!);
    for (const p of ring) {
      if (near(p) !== side) {
        halves[halves.length - 1]!.push(p);
        halves.push([p]);
        side = !side;
      } else halves[halves.length - 1]!.push(p);
    }
    let nearNow = near(ring[0]!);
    for (const h of halves) {
      const d = pathThrough(h.map((p) => cam(p).at));
      if (nearNow) fronts.push({ d, color: color[letter]! });
      else backs.push(d, color[letter]!);
      nearNow = !nearNow;
    }
    tags.push({
      at: cam(quatRotate(q, scale(b, radii[k]! + 0.22))).at,
      text: String(sequence[k]! + 1),
      color: color[letter]!,
    });
  });
  for (let i = 0; i < backs.length; i += 2)
    sketch.path(backs[i]!, { stroke: shade(backs[i + 1]!, [0, -1, 0]), width: 5 });
  drawT(sketch, cam, eye, q, 0.62);
  for (const f of fronts) sketch.path(f.d, { stroke: f.color, width: 5 });
  for (const t of tags) {
    sketch.path(circlePath(t.at, 10), { fill: '#ffffff', stroke: t.color, width: 2.4 });
    sketch.text(t.text, t.at, { fill: '#444444', size: 14 });
  }
  return sketch.done();
}

/** The compose panel's view (render/composeScene.ts): the sphere, P, Q, R, S and the arcs. */
export function composePicture(): FirstPicture {
  const eye = VIEW_CAMERAS.compose.position;
  const cam = pinhole(VIEW_CAMERAS.compose, W, H);
  const sketch = new Sketch(
    W,
    H,
    'view',
    'The unit sphere with the poles P, Q, R, S and the triangle PQR',
  );
  const { p, q, r, s } = composition(DEFAULT_STATE.p, DEFAULT_STATE.q);
  const unit: Vec3[] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  // The sphere's outline: the circle where the lines from the eye touch it.
  const D = Math.hypot(...eye);
  const towards = normalize(eye);
  const a = normalize(cross(towards, [0, 1, 0]));
  const b = cross(a, towards);
  const rim = circle3(scale(towards, 1 / D), a, b, Math.sqrt(1 - 1 / (D * D)), 96);
  sketch.path(
    pathThrough(
      rim.map((x) => cam(x).at),
      true,
    ),
    { fill: '#dfe6f2', stroke: '#b9c3d4', width: 1 },
  );
  for (const [k, dir] of (['x', 'y', 'z'] as const).entries()) {
    const u = unit[k]!;
    sketch.path(pathThrough([cam([0, 0, 0]).at, cam(u).at]), {
      stroke: AXIS[dir],
      width: 1.2,
      opacity: 0.45,
    });
    arrow(sketch, cam, u, 1.45, AXIS[dir], dir, 1.4);
  }
  const arc = (from: Vec3, to: Vec3): Vec2[] => {
    const out: Vec2[] = [];
    const angle = Math.acos(Math.max(-1, Math.min(1, dot(from, to))));
    for (let i = 0; i <= 32; i++) {
      const t = i / 32;
      const k0 = Math.sin((1 - t) * angle) / Math.sin(angle);
      const k1 = Math.sin(t * angle) / Math.sin(angle);
      out.push(cam(scale(add(scale(from, k0), scale(to, k1)), 1.006)).at);
    }
    return out;
  };
  const edges: [Vec3, Vec3, string][] = [
    [p, q, '#333333'],
    [p, r, '#c0392b'],
    [q, r, '#1f6fb2'],
    [p, s, '#c0392b'],
    [q, s, '#1f6fb2'],
  ];
  for (const [from, to, c] of edges)
    sketch.path(pathThrough(arc(from, to)), { stroke: c, width: 2.2 });
  const marks: [Vec3, string, string][] = [
    [p, '#c0392b', 'P'],
    [q, '#1f6fb2', 'Q'],
    [r, '#1e8449', 'R'],
    [s, '#7d3c98', 'S'],
  ];
  for (const [v, c, letter] of marks) {
    sketch.path(circlePath(cam(v).at, 4.5), { fill: c });
    sketch.text(letter, cam(scale(v, 1.16)).at, { fill: c, size: 16, italic: true });
  }
  return sketch.done();
}

/** The scene panel's view (panels/scene): the boxes of Fig 6, the eye, its pane and strings. */
export function scenePicture(): FirstPicture {
  const eye = VIEW_CAMERAS.scene.position;
  const cam = pinhole(VIEW_CAMERAS.scene, W, H);
  const sketch = new Sketch(
    W,
    H,
    'view',
    'The scene from outside: the eye, the picture plane and the boxes of Fig 6',
  );
  // The article's (x, y, z), z ahead of the eye, is three.js's (x, y, −z).
  const three = (v: Vec3): Vec3 => [v[0], v[1], -v[2]];
  const faces: Face[] = [];
  for (const box of figure6Boxes()) {
    const c = box.corners.map(three);
    const middle = scale(c.reduce(add), 1 / 8);
    const quads = [
      [0, 1, 2, 3],
      [4, 5, 6, 7],
      ...[0, 1, 2, 3].map((i) => [i, (i + 1) % 4, ((i + 1) % 4) + 4, i + 4]),
    ];
    for (const quad of quads) {
      const pts = quad.map((i) => c[i]!);
      const centre = scale(pts.reduce(add), 1 / 4);
      let normal = cross(sub(pts[1]!, pts[0]!), sub(pts[2]!, pts[1]!));
      if (dot(normal, sub(centre, middle)) < 0) normal = scale(normal, -1);
      const face = facingFace(cam, eye, pts, normal, box.color);
      if (face) faces.push(face);
    }
  }
  drawFaces(sketch, faces);
  const { d } = DEFAULT_STATE;
  const pane = [
    [-1, 0.79],
    [1, 0.79],
    [1, -0.79],
    [-1, -0.79],
  ].map(([x, y]) => cam(three([x! * d, y! * d, d])).at);
  sketch.path(pathThrough(pane, true), {
    fill: '#cfe0ee',
    stroke: '#333333',
    width: 0.8,
    opacity: 0.7,
  });
  const blue = figure6Boxes().find((x) => x.name === 'blue')!;
  const o = cam([0, 0, 0]).at;
  sketch.path(
    blue.corners
      .slice(0, 4)
      .map((k) => pathThrough([o, cam(three(k)).at]))
      .join(''),
    {
      stroke: '#d1432f',
      width: 0.7,
      opacity: 0.8,
    },
  );
  sketch.path(circlePath(o, 4.5), { fill: INK });
  return sketch.done();
}

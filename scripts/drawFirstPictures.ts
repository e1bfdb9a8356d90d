/**
 * `npm run first-pictures`: draws each panel kind's first picture (src/panels/firstPicture.ts)
 * from the core and the default state, and writes them to src/panels/firstPictures/<kind>.ts.
 * The 3-D views' pictures are in firstPictures3d.ts; the SVG figures' (the picture, the camera's
 * own picture, Airy's r(θ)) are here, from the very functions the panels draw with.
 * tests/scripts/firstPictures.test.ts fails when the files written differ from what this draws.
 */
import { writeFileSync } from 'node:fs';
import { airyRadius } from '../src/core';
import { DEFAULT_STATE, rotationOf, worldOf } from '../src/state';
import { ownFrame } from '../src/panels/camera/frame';
import { platePoints } from '../src/panels/camera/ownPicture';
import type { FirstPicture } from '../src/panels/firstPicture';
import { INK } from '../src/panels/firstPicture';
import type { PictureFrame } from '../src/panels/picture/svg';
import { H, W, pictureFrame, scenePaths } from '../src/panels/picture/svg';
import type { Vec2 } from './firstPictureSketch';
import { Sketch, pathThrough } from './firstPictureSketch';
import { composePicture, gimbalPicture, rotationPicture, scenePicture } from './firstPictures3d';
import { projectivePicture } from './firstPictureProjective';

/** The panels' greens and purples (styles.css --green, --purple in the light theme). */
const GREEN = '#1e8449';
const PURPLE = '#8e44ad';

/** A path's numbers rounded to a tenth (the panels write hundredths). */
const tenths = (d: string): string =>
  d.replace(/-?\d+(\.\d+)?/g, (x) => String(Math.round(Number(x) * 10) / 10)).replace(/,/g, ' ');

/** The boxes of Fig 6 as the picture panel draws them first, and its horizon. */
function boxesDrawing(
  sketch: Sketch,
  frame: PictureFrame,
  pane?: { width: number; height: number },
): void {
  const paths = scenePaths(frame, pane);
  sketch.path(tenths(paths.horizon), { stroke: GREEN, width: 1.2, dash: '6 4' });
  for (const line of paths.lines)
    sketch.path(tenths(line.d), { stroke: line.color, width: line.width });
}

export function picturePicture(): FirstPicture {
  const s = DEFAULT_STATE;
  const sketch = new Sketch(
    W,
    H,
    'sheet',
    'The picture the artist draws: the boxes of Fig 6 in linear perspective',
  );
  const world = worldOf(s, rotationOf(s));
  const frame = pictureFrame(s, world);
  boxesDrawing(sketch, frame);
  return sketch.done();
}

export function cameraPicture(): FirstPicture {
  const s = DEFAULT_STATE;
  const world = worldOf(s, rotationOf(s));
  const base = pictureFrame(s, world);
  const f = ownFrame(base.extent);
  const sketch = new Sketch(
    f.width,
    f.height,
    'sheet',
    'The group’s own picture of the boxes of Fig 6, to draw lines on',
  );
  sketch.path(
    pathThrough(
      [
        [20, 20],
        [f.width - 20, 20],
        [f.width - 20, f.height - 20],
        [20, f.height - 20],
      ],
      true,
    ),
    {
      stroke: '#b8b3a8',
      width: 1.5,
    },
  );
  boxesDrawing(sketch, { ...base, k: f.k, X: f.X, Y: f.Y }, f);
  const plate = platePoints(s).map((p): Vec2 => [f.X(p[0]), f.Y(p[1])]);
  sketch.path(pathThrough(plate, true), { stroke: PURPLE, width: 1.5, dash: '5 3' });
  return sketch.done();
}

/** Airy's r(θ) against tan θ and θ: the first of the airy panel's plots (Fig 22, left). */
export function airyPicture(): FirstPicture {
  const [w, h] = [400, 250];
  const sketch = new Sketch(
    w,
    h,
    'sheet',
    'r(θ): Airy’s (Eq 26) against linear perspective (tan θ) and the equidistant map (θ)',
  );
  const box = { left: 44, right: w - 14, top: 14, bottom: h - 40 };
  const X = (t: number): number => box.left + (t / 2.7) * (box.right - box.left);
  const Y = (r: number): number => box.bottom - (r / 4.2) * (box.bottom - box.top);
  const curve = (f: (t: number) => number): string => {
    const pts: Vec2[] = [];
    for (let i = 0; i <= 90; i++) {
      const t = (2.7 * i) / 90;
      const r = f(t);
      if (!(r <= 4.2)) break;
      pts.push([X(t), Y(r)]);
    }
    return pathThrough(pts);
  };
  const ticks: string[] = [];
  for (let t = 0; t <= 2.5; t += 0.5)
    ticks.push(
      pathThrough([
        [X(t), box.bottom],
        [X(t), box.bottom + 5],
      ]),
    );
  for (let r = 0; r <= 4; r++)
    ticks.push(
      pathThrough([
        [box.left - 5, Y(r)],
        [box.left, Y(r)],
      ]),
    );
  sketch.path(
    pathThrough([
      [box.left, box.top],
      [box.left, box.bottom],
      [box.right, box.bottom],
    ]) + ticks.join(''),
    {
      stroke: INK,
      width: 1,
      opacity: 0.7,
    },
  );
  sketch.path(
    curve((t) => t),
    { stroke: '#8a8a8a', width: 1.6, dash: '2 4' },
  );
  sketch.path(
    curve((t) => (t < Math.PI / 2 - 0.02 ? Math.tan(t) : NaN)),
    { stroke: '#d1432f', width: 1.6, dash: '6 4' },
  );
  sketch.path(
    curve((t) => airyRadius(t)),
    { stroke: '#2f6fd6', width: 2 },
  );
  const label = { size: 12, opacity: 0.8 };
  for (let t = 0; t <= 2.5; t += 0.5) sketch.text(t.toFixed(1), [X(t), box.bottom + 16], label);
  for (let r = 0; r <= 4; r++) sketch.text(String(r), [box.left - 14, Y(r)], label);
  sketch.text('θ (radians)', [(box.left + box.right) / 2, h - 6], label);
  sketch.text('r', [12, (box.top + box.bottom) / 2], { ...label, italic: true });
  return sketch.done();
}

/** Every kind's picture (q8's is the rotation's: its view shows the same turn at first). */
export function firstPictures(): Record<string, FirstPicture> {
  return {
    rotation: rotationPicture(),
    gimbal: gimbalPicture(),
    compose: composePicture(),
    scene: scenePicture(),
    picture: picturePicture(),
    camera: cameraPicture(),
    airy: airyPicture(),
    projective: projectivePicture(),
  };
}

/** The text of src/panels/firstPictures/<kind>.ts for a picture. */
export function moduleText(picture: FirstPicture): string {
  return [
    '// Generated by `npm run first-pictures` (scripts/drawFirstPictures.ts): do not edit by hand.',
    "import type { FirstPicture } from '../firstPicture';",
    '',
    `const picture: FirstPicture = ${JSON.stringify(picture)};`,
    'export default picture;',
    '',
  ].join('\n');
}

export function main(): void {
  for (const [kind, picture] of Object.entries(firstPictures())) {
    const file = `src/panels/firstPictures/${kind}.ts`;
    writeFileSync(file, moduleText(picture));
    console.log(`${file}: ${picture.paths.length} paths, ${moduleText(picture).length} characters`);
  }
}

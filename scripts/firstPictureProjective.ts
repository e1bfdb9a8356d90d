/**
 * The projective panel's first picture: Pascal's hexagon on the board's circle as the group's
 * default viewer sees it (Eq 1), the three points of Fig 4 on their line, drawn by the very
 * functions the panel draws with (figureData.ts, drawingFrame.ts).
 */
import { DEFAULT_STATE } from '../src/state';
import { projectiveOf } from '../src/state/projective';
import { INK } from '../src/panels/firstPicture';
import type { FirstPicture } from '../src/panels/firstPicture';
import { drawingFrame, lineInFrame, pathOf } from '../src/panels/projective/drawingFrame';
import { pictureData, pictureHalfWidth } from '../src/panels/projective/figureData';
import { Sketch, circlePath, pathThrough } from './firstPictureSketch';

/** The picture's size, as the panel's own (400 × 300). */
const [W, H] = [400, 300];
/** The panel's red (the axes' x, styles.css --x) and blue (--z). */
const RED = '#d1432f';
const BLUE = '#2f6fd6';

const tenths = (d: string): string =>
  d.replace(/-?\d+(\.\d+)?/g, (x) => String(Math.round(Number(x) * 10) / 10));

export function projectivePicture(): FirstPicture {
  const s = DEFAULT_STATE;
  const p = projectiveOf(s);
  const data = pictureData(s, p);
  const hw = s.d * Math.tan(((s.fov / 2) * Math.PI) / 180);
  const frame = drawingFrame(W, H, pictureHalfWidth(data, hw));
  const sketch = new Sketch(
    W,
    H,
    'sheet',
    'Pascal’s hexagon on the board’s circle, in the viewer’s picture: its three points on one line (Fig 4)',
  );
  sketch.path(tenths(pathOf(frame, data.conic)), { stroke: INK, width: 2 });
  sketch.path(tenths(pathOf(frame, data.edges)), { stroke: INK, width: 1.3, opacity: 0.8 });
  const pascal = data.pascal!;
  const seg = lineInFrame(frame, pascal.line);
  if (seg)
    sketch.path(tenths(pathThrough(seg.map((q) => [frame.x(q[0]), frame.y(q[1])] as const))), {
      stroke: RED,
      width: 2.4,
    });
  const dots = pascal.points
    .filter((q) => Math.abs(q[2]) > 1e-9)
    .map((q) => circlePath([frame.x(q[0] / q[2]), frame.y(q[1] / q[2])], 4));
  sketch.path(tenths(dots.join('')), { fill: BLUE });
  return sketch.done();
}

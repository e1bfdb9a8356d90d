/**
 * The projective panel's two drawings of the board's figure: square-on on the board (its true
 * shape, with the points to drag) and in the picture of the group's viewer (Eq 1), on a sheet of
 * the picture plane wider than the field of view (dotted) so that the theorem's points can be
 * seen when they leave it, with the board's vanishing line (dashed).
 */
import { directionToViewer } from '../../core';
import { DEG } from '../../core/units';
import type { LabState, LabStore } from '../../state';
import type { ProjectiveDerived } from '../../state/projective';
import { boardFrame } from '../../state/projective';
import { svgEl } from '../panel';
import { followUnit } from '../svgUnit';
import { createBoardHandles } from './boardHandles';
import type { DrawingFrame } from './drawingFrame';
import { drawingFrame, lineInFrame } from './drawingFrame';
import { boardData, boardHalfWidth, pictureData, pictureHalfWidth } from './figureData';
import { drawFigure } from './figureDrawing';

/** The board drawing's and the picture's SVG sizes. */
const BOARD = { w: 320, h: 320 };
const PICTURE = { w: 400, h: 300 };

export interface Drawing {
  readonly svg: SVGSVGElement;
  update(s: LabState, p: ProjectiveDerived): void;
  destroy(): void;
}

/** The board square-on, with its draggable points. */
export function createBoardDrawing(store: LabStore, report: (m: string | null) => void): Drawing {
  const svg = svgEl('svg', {
    class: 'board-svg',
    viewBox: `0 0 ${BOARD.w} ${BOARD.h}`,
    role: 'group',
    'aria-label': 'The board, square-on: the figure in its true shape',
  });
  const figure = svgEl('g');
  const handles = createBoardHandles(store, () => svg, report);
  svg.append(
    svgEl('rect', {
      class: 'board-rim',
      x: 1,
      y: 1,
      width: BOARD.w - 2,
      height: BOARD.h - 2,
      rx: 6,
    }),
    figure,
    handles.element,
  );
  // Labels sized in screen pixels however narrow the column (svgUnit.ts).
  const stopUnit = followUnit(svg);
  return {
    svg,
    update(s, p) {
      const frame = drawingFrame(BOARD.w, BOARD.h, boardHalfWidth(p));
      drawFigure(figure, frame, boardData(p));
      handles.update(s, frame);
    },
    destroy() {
      stopUnit();
      handles.destroy();
    },
  };
}

/** The board's vanishing line in the picture: where its parallels meet, n·(u, v, d) = 0 for its normal n. */
function drawVanishingLine(line: SVGLineElement, frame: DrawingFrame, s: LabState): void {
  const n = directionToViewer(boardFrame(s.board).normal, s.yaw * DEG, s.pitch * DEG);
  const seg = lineInFrame(frame, [n[0], n[1], n[2] * s.d]);
  line.toggleAttribute('hidden', !seg);
  if (!seg) return;
  line.setAttribute('x1', frame.x(seg[0][0]).toFixed(1));
  line.setAttribute('y1', frame.y(seg[0][1]).toFixed(1));
  line.setAttribute('x2', frame.x(seg[1][0]).toFixed(1));
  line.setAttribute('y2', frame.y(seg[1][1]).toFixed(1));
}

/** The picture panel's frame (its field of view), drawn inside this larger sheet of the picture plane. */
function drawFieldOfView(rect: SVGRectElement, frame: DrawingFrame, hw: number): void {
  const hh = hw * 0.75;
  rect.setAttribute('x', frame.x(-hw).toFixed(1));
  rect.setAttribute('y', frame.y(hh).toFixed(1));
  rect.setAttribute('width', (frame.x(hw) - frame.x(-hw)).toFixed(1));
  rect.setAttribute('height', (frame.y(-hh) - frame.y(hh)).toFixed(1));
}

/** The figure in the viewer's picture. */
export function createPictureDrawing(): Drawing {
  const svg = svgEl('svg', {
    class: 'projective-picture',
    viewBox: `0 0 ${PICTURE.w} ${PICTURE.h}`,
    role: 'img',
  });
  const figure = svgEl('g');
  const horizon = svgEl('line', { class: 'horizon' });
  const fieldOfView = svgEl('rect', { class: 'field-of-view' });
  svg.append(
    svgEl('rect', { class: 'pane', x: 1, y: 1, width: PICTURE.w - 2, height: PICTURE.h - 2 }),
    fieldOfView,
    horizon,
    figure,
  );
  const stopUnit = followUnit(svg);
  return {
    svg,
    update(s, p) {
      const hw = Math.max(0.2, s.d * Math.tan((Math.min(s.fov, 170) / 2) * DEG));
      const data = pictureData(s, p);
      const frame = drawingFrame(PICTURE.w, PICTURE.h, pictureHalfWidth(data, hw));
      drawFieldOfView(fieldOfView, frame, hw);
      drawFigure(figure, frame, data);
      drawVanishingLine(horizon, frame, s);
    },
    destroy: stopUnit,
  };
}

/**
 * The `projective` panel (§1, Fig 4): what a change of view keeps. A figure on a flat board in
 * the group's world — Pascal's hexagon, Brianchon's, Desargues's triangles, or the board's grid
 * for the Riemann sphere — drawn square-on and in the picture of the group's viewer (Eq 1), side
 * by side, with the viewer's controls beside them and a live table of what changed and what
 * stayed: Klein's definition of a geometry by what its transformations leave alone.
 */
import type { LabState } from '../../state';
import type { ProjectiveFigure } from '../../state/projectiveKeys';
import { FIG4_HEXAGON } from '../../state/projectiveKeys';
import { attempt, numberField, segmented } from '../controls';
import { downloadButtons } from '../downloads';
import { adoptOwnStyles } from '../ownStyles';
import projectiveCss from './projective.css?inline';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary, setText, svgEl } from '../panel';
import { createBoardHandles } from './boardHandles';
import type { DrawingFrame } from './drawingFrame';
import { drawingFrame, lineInFrame } from './drawingFrame';
import { directionToViewer } from '../../core';
import { DEG } from '../../core/units';
import { boardFrame } from '../../state/projective';
import { boardData, boardHalfWidth, pictureData, pictureHalfWidth } from './figureData';
import { drawFigure } from './figureDrawing';
import { createKeptTable } from './keptTable';
import { createSphereViews } from './riemannViews';
import { followUnit } from '../svgUnit';
import { projectiveWords } from './projectiveWords';

/** The board drawing's and the picture's SVG sizes. */
const BOARD = { w: 320, h: 320 };
const PICTURE = { w: 400, h: 300 };

const FIGURES: readonly (readonly [ProjectiveFigure, string])[] = [
  ['pascal', 'Pascal'],
  ['brianchon', 'Brianchon'],
  ['desargues', 'Desargues'],
  ['riemann', 'The Riemann sphere'],
];

const LEADS: Record<ProjectiveFigure, string> = {
  pascal:
    'Six points on the board’s circle, joined in order, make a hexagon. Pascal: its three pairs of opposite sides meet in three points X, Y, Z on one straight line. Drag a point along the circle (or focus it and use the arrow keys), then move the viewer: the picture’s lengths and angles change, its three points stay on one line. Fig 4’s figure is the preset: its A, B, C on one arc are A, E, C here, its D, E, F are D, B, F.',
  brianchon:
    'Six tangents to the board’s circle, touching it at T₁…T₆, make a hexagon round it. Brianchon: its three long diagonals pass through one point P. This is Pascal’s theorem read through pole and polar: each point of the circle has its tangent as polar line, so “points on one line” becomes “lines through one point”.',
  desargues:
    'Two triangles in perspective from a point O (AA′, BB′, CC′ through O) are in perspective from a line: their corresponding sides meet in X, Y, Z on one line. Slide A′, B′ or C′ along its ray and the line holds; move A, B or C off its ray and the point and the line break together.',
  riemann:
    'The board’s plane with its grid, and the two ways §1 adds points at infinity. On the Riemann sphere every line ends at one point N; in the picture each family of parallels meets at its own vanishing point (V for the lines along v, U for those along u), and those points make a line, the board’s horizon (note 14).',
};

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

export function createProjectivePanel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  const set = (input: Parameters<typeof store.setState>[0]): void => {
    attempt(() => store.setState(input), report);
  };

  const figure = segmented<ProjectiveFigure>({
    label: 'What the board shows',
    name: 'figure',
    options: FIGURES,
    get: () => st().figure,
    set: (v) => store.setState({ figure: v }),
    report,
  });
  const viewerFields = [
    numberField({
      label: 'yaw',
      name: 'projective-yaw',
      get: () => st().yaw,
      set: (x) => store.setState({ yaw: x }),
      slider: { min: -90, max: 90, step: 1 },
      unit: '°',
    }),
    numberField({
      label: 'pitch',
      name: 'projective-pitch',
      get: () => st().pitch,
      set: (x) => store.setState({ pitch: x }),
      slider: { min: -90, max: 90, step: 1 },
      unit: '°',
    }),
    numberField({
      label: 'eye height y',
      name: 'projective-eye-y',
      get: () => st().eye[1],
      set: (x) => store.setState({ eye: [st().eye[0], Number(x), st().eye[2]] }),
      slider: { min: -3, max: 3, step: 0.05 },
    }),
    numberField({
      label: 'd',
      name: 'projective-d',
      get: () => st().d,
      set: (x) => store.setState({ d: x }),
      slider: { min: 0.2, max: 3, step: 0.05 },
    }),
  ];
  const boardFields = [
    numberField({
      label: 'board tilt',
      name: 'board-tilt',
      get: () => st().board[4],
      set: (x) =>
        store.setState({
          board: [...st().board.slice(0, 4), Number(x)] as unknown as LabState['board'],
        }),
      slider: { min: -90, max: 90, step: 1 },
      unit: '°',
    }),
  ];
  const button = (text: string, action: string, run: () => void): HTMLButtonElement => {
    const b = h('button', { type: 'button', 'data-action': action }, text);
    b.addEventListener('click', run);
    return b;
  };
  const buttons = h(
    'div',
    { class: 'buttons' },
    button('Fig 4’s hexagon', 'fig4', () => set({ figure: 'pascal', hexagon: FIG4_HEXAGON })),
    button('Stand over the board: the eye’s plane cuts the circle', 'hyperbola', () =>
      set({ eye: [0, 0, 2.5], pitch: -35, yaw: 0, d: 1 }),
    ),
    button('Look straight ahead', 'ahead', () => set({ pitch: 0, yaw: 0, eye: [0, 0, 0], d: 1 })),
  );

  const boardSvg = svgEl('svg', {
    class: 'board-svg',
    viewBox: `0 0 ${BOARD.w} ${BOARD.h}`,
    role: 'group',
    'aria-label': 'The board, square-on: the figure in its true shape',
  });
  const boardFigure = svgEl('g');
  const handles = createBoardHandles(store, () => boardSvg, report);
  boardSvg.append(
    svgEl('rect', {
      class: 'board-rim',
      x: 1,
      y: 1,
      width: BOARD.w - 2,
      height: BOARD.h - 2,
      rx: 6,
    }),
    boardFigure,
    handles.element,
  );
  const pictureSvg = svgEl('svg', {
    class: 'projective-picture',
    viewBox: `0 0 ${PICTURE.w} ${PICTURE.h}`,
    role: 'img',
  });
  const pictureFigure = svgEl('g');
  const horizon = svgEl('line', { class: 'horizon' });
  const fieldOfView = svgEl('rect', { class: 'field-of-view' });
  pictureSvg.append(
    svgEl('rect', { class: 'pane', x: 1, y: 1, width: PICTURE.w - 2, height: PICTURE.h - 2 }),
    fieldOfView,
    horizon,
    pictureFigure,
  );
  const problem = h('p', {
    class: 'problem',
    role: 'status',
    'data-readout': 'projective-problem',
  });
  const verdict = h('p', { class: 'readout-text', 'data-readout': 'projective-verdict' });
  const kind = h('p', { class: 'readout-text', 'data-readout': 'conic-kind' });
  const kept = createKeptTable();
  const spheres = createSphereViews();
  const lead = h('p', { class: 'lead' });
  const note13 = h(
    'p',
    { class: 'erratum', 'data-readout': 'note13' },
    '§1 says an ellipse always appears as an ellipse in perspective. Only while it lies wholly in front of the eye’s plane (the plane through the eye parallel to the picture): a circle that touches that plane is drawn as a parabola, one that crosses it as a hyperbola — the part behind the eye (dashed) is the other branch, which the eye does not see. Every conic’s picture is a conic, which is §1’s “essentially the same object” (note 13).',
  );

  /** The worksheet: the table as CSV or LaTeX, the two drawings as SVG (loaded when asked for). */
  const worksheet = (): HTMLElement =>
    downloadButtons(
      'The figure for a worksheet',
      [
        [
          'Table as CSV',
          'kept-csv',
          async () => {
            const w = await import('../worksheet');
            w.download('what-a-view-keeps.csv', w.tableToCsv(kept.text()), 'text/csv');
          },
        ],
        [
          'as LaTeX',
          'kept-latex',
          async () => {
            const w = await import('../worksheet');
            w.download('what-a-view-keeps.tex', w.tableToLatex(kept.text()), 'application/x-tex');
          },
        ],
        [
          'Board as SVG',
          'board-svg',
          async () => {
            const w = await import('../worksheet');
            w.download('board.svg', w.standaloneSvg(boardSvg), 'image/svg+xml');
          },
        ],
        [
          'Picture as SVG',
          'projective-picture-svg',
          async () => {
            const w = await import('../worksheet');
            w.download('picture.svg', w.standaloneSvg(pictureSvg), 'image/svg+xml');
          },
        ],
      ],
      report,
    );
  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel projective-panel' },
    summary.element,
    h('header', { class: 'panel-head' }, h('h2', {}, 'What a change of view keeps (§1, Fig 4)')),
    lead,
    h('div', { class: 'controls' }, figure.element, buttons),
    h(
      'div',
      { class: 'projective-main' },
      h(
        'figure',
        { class: 'board-view' },
        boardSvg,
        h('figcaption', { class: 'hint' }, 'On the board, square-on: its true shape.'),
      ),
      h(
        'figure',
        { class: 'picture-view' },
        pictureSvg,
        h('figcaption', { class: 'hint' }, 'In the viewer’s picture (Eq 1).'),
      ),
      h(
        'div',
        { class: 'controls viewer-controls' },
        h('h3', {}, 'The viewer'),
        ...viewerFields.map((f) => f.element),
        ...boardFields.map((f) => f.element),
      ),
    ),
    problem,
    verdict,
    spheres.element,
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'Klein (1872): a geometry is what its changes keep'),
      kept.element,
      h(
        'p',
        { class: 'hint' },
        'A change of view (a central projection, Eq 1) changes lengths, angles and their ratios, so it is no Euclidean motion. It keeps which points lie on which lines, the cross-ratio of four points on a line, and that a curve is a conic: these are projective geometry’s facts, the ones §1 says stay true from any position.',
      ),
    ),
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'Ellipse, parabola, hyperbola: one object'),
      kind,
      note13,
    ),
    worksheet(),
  );
  // Its rules come with its code: a page without this panel never loads them.
  const dropStyles = adoptOwnStyles(container, projectiveCss);
  container.append(root);
  // Labels sized in screen pixels however narrow the column (svgUnit.ts).
  const stopUnits = [followUnit(boardSvg), followUnit(pictureSvg)];
  // The board stands in the group's scene panel too, while this panel is here.
  const hideBoard = store.showBoard();

  const fields = [...viewerFields, ...boardFields];
  const mine = changeGate(store, ['viewer', 'figure']);
  return {
    update() {
      if (!mine()) return;
      const s = st();
      const p = store.derived.projective;
      figure.update();
      fields.forEach((f) => f.update());
      setText(lead, LEADS[s.figure]);
      const bf = drawingFrame(BOARD.w, BOARD.h, boardHalfWidth(p));
      drawFigure(boardFigure, bf, boardData(p));
      handles.update(s, bf);
      const hw = Math.max(0.2, s.d * Math.tan((Math.min(s.fov, 170) / 2) * (Math.PI / 180)));
      const data = pictureData(s, p);
      const pf = drawingFrame(PICTURE.w, PICTURE.h, pictureHalfWidth(data, hw));
      drawFieldOfView(fieldOfView, pf, hw);
      drawFigure(pictureFigure, pf, data);
      drawVanishingLine(horizon, pf, s);
      setText(problem, p.problem ?? '');
      problem.hidden = !p.problem;
      spheres.element.hidden = s.figure !== 'riemann';
      if (p.riemann) spheres.draw(p.riemann);
      kept.update(p);
      const words = projectiveWords(p);
      setText(verdict, words.verdict);
      setText(kind, words.kind);
      pictureSvg.setAttribute('aria-label', `The viewer’s picture of the board. ${words.verdict}`);
      summary.say(words.verdict);
    },
    destroy() {
      summary.destroy();
      handles.destroy();
      spheres.destroy();
      stopUnits.forEach((stop) => stop());
      hideBoard();
      dropStyles();
      root.remove();
    },
  };
}

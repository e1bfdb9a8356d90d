/**
 * The `projective` panel (§1, Fig 4): what a change of view keeps. A figure on a flat board in
 * the group's world — Pascal's hexagon, Brianchon's, Desargues's triangles, or the board's grid
 * for the Riemann sphere — drawn square-on and in the picture of the group's viewer (Eq 1), side
 * by side, with the viewer's controls beside them and a live table of what changed and what
 * stayed: Klein's definition of a geometry by what its transformations leave alone.
 */
import type { ProjectiveFigure } from '../../state/projectiveKeys';
import { adoptOwnStyles } from '../ownStyles';
import projectiveCss from './projective.css?inline';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary, setText } from '../panel';
import { createProjectiveControls } from './projectiveControls';
import { createBoardDrawing, createPictureDrawing } from './projectiveDrawings';
import { createKeptTable } from './keptTable';
import { createSphereViews } from './riemannViews';
import { projectiveWords } from './projectiveWords';
import { projectiveWorksheet } from './projectiveWorksheet';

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

const NOTE_13 =
  '§1 says an ellipse always appears as an ellipse in perspective. Only while it lies wholly in front of the eye’s plane (the plane through the eye parallel to the picture): a circle that touches that plane is drawn as a parabola, one that crosses it as a hyperbola — the part behind the eye (dashed) is the other branch, which the eye does not see. Every conic’s picture is a conic, which is §1’s “essentially the same object” (note 13).';

const KLEIN =
  'A change of view (a central projection, Eq 1) changes lengths, angles and their ratios, so it is no Euclidean motion. It keeps which points lie on which lines, the cross-ratio of four points on a line, and that a curve is a conic: these are projective geometry’s facts, the ones §1 says stay true from any position.';

export function createProjectivePanel({ store, container, report }: PanelContext): Panel {
  const controls = createProjectiveControls(store, report);
  const board = createBoardDrawing(store, report);
  const picture = createPictureDrawing();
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
  const section = (title: string, ...children: (Node | string)[]): HTMLElement =>
    h('section', { class: 'readout' }, h('h3', {}, title), ...children);
  const figure = (svg: SVGSVGElement, cls: string, caption: string): HTMLElement =>
    h('figure', { class: cls }, svg, h('figcaption', { class: 'hint' }, caption));

  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel projective-panel' },
    summary.element,
    h('header', { class: 'panel-head' }, h('h2', {}, 'What a change of view keeps (§1, Fig 4)')),
    lead,
    controls.top,
    h(
      'div',
      { class: 'projective-main' },
      figure(board.svg, 'board-view', 'On the board, square-on: its true shape.'),
      figure(picture.svg, 'picture-view', 'In the viewer’s picture (Eq 1).'),
      controls.viewer,
    ),
    problem,
    verdict,
    spheres.element,
    section(
      'Klein (1872): a geometry is what its changes keep',
      kept.element,
      h('p', { class: 'hint' }, KLEIN),
    ),
    section(
      'Ellipse, parabola, hyperbola: one object',
      kind,
      h('p', { class: 'erratum', 'data-readout': 'note13' }, NOTE_13),
    ),
    projectiveWorksheet(kept, board.svg, picture.svg, report),
  );
  // Its rules come with its code: a page without this panel never loads them.
  const dropStyles = adoptOwnStyles(container, projectiveCss);
  container.append(root);
  // The board stands in the group's scene panel too, while this panel is here.
  const hideBoard = store.showBoard();

  const mine = changeGate(store, ['viewer', 'figure']);
  return {
    update() {
      if (!mine()) return;
      const s = store.state;
      const p = store.derived.projective;
      controls.update();
      setText(lead, LEADS[s.figure]);
      board.update(s, p);
      picture.update(s, p);
      setText(problem, p.problem ?? '');
      problem.hidden = !p.problem;
      spheres.element.hidden = s.figure !== 'riemann';
      if (p.riemann) spheres.draw(p.riemann);
      kept.update(p);
      const words = projectiveWords(p);
      setText(verdict, words.verdict);
      setText(kind, words.kind);
      picture.svg.setAttribute('aria-label', `The viewer’s picture of the board. ${words.verdict}`);
      summary.say(words.verdict);
    },
    destroy() {
      summary.destroy();
      board.destroy();
      picture.destroy();
      spheres.destroy();
      hideBoard();
      dropStyles();
      root.remove();
    },
  };
}

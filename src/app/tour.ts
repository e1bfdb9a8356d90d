/**
 * The guided tour: the article's worked examples W1–W15 in order, with the family of maps of the
 * picture sphere after W14 (issue 29), then §1's projective geometry: Pascal, the conics, the
 * Riemann sphere (issue 40). Each step loads a preset,
 * says in two or three sentences what to look at, and points at it.
 */
import type { StateInput } from '../state';
import { DEFAULT_STATE, PRESETS } from '../state';

export interface TourStep {
  readonly id: string;
  readonly title: string;
  readonly text: string;
  /** State keys (and a preset) to load, over the default state (see `stepState`). */
  readonly state: StateInput;
  /** What to point at, inside the lab's shadow root. */
  readonly target: string;
  /** What else of the target's part its slide shows, in presentation mode (the target always). */
  readonly slide?: readonly string[];
  /** A button inside the lab to press when the teacher presses Space (an animation). */
  readonly play?: string;
  /** A figure gallery to open first, if any. */
  readonly before?: string;
}

export const TOUR: readonly TourStep[] = [
  {
    id: 'W1',
    title: 'Table 1: corners projected by Eq 1',
    text: 'Each corner (x, y, z) lands on the picture at (x/z, y/z) when the picture plane is at d = 1. The first row is at z = 4 — the printed −4 would put it behind the eye.',
    state: { preset: 'table1' },
    target: '.picture-panel .table1-section',
  },
  {
    id: 'W2',
    title: 'Vanishing points and the reciprocal rule (Eq 3, 4)',
    text: 'Parallel edges meet at (bx/bz, by/bz). The blue box’s two families of horizontal edges vanish at u = √3 and u = −1/√3 on the horizon: perpendicular directions give u_g = −1/u_b.',
    state: { preset: 'table1' },
    target: '.picture-panel [data-readout="vanishing"]',
    slide: ['.picture-panel .picture-svg'],
  },
  {
    id: 'W3',
    title: 'Three-point perspective (Fig 7, Eq 5)',
    text: 'Lower the eye by 3 m and look up 30°: Table 1 now shows Eq 5 for each corner — (1.866, −1, 4.5) turns to (1.866, −0.518, 4.90) and is drawn at (0.381, −0.106). The verticals now vanish too, at (0, √3).',
    state: { preset: 'fig7' },
    target: '.picture-panel .table1-section',
  },
  {
    id: 'W4',
    title: 'The three boxes of Fig 6, from outside',
    text: 'The green box faces us (one vanishing point), the blue and red boxes are turned 30° (two). The red strings are Dürer’s: from each corner of Table 1 to the eye, through the pane.',
    state: { preset: 'table1' },
    target: '.scene-panel [data-readout="boxes"]',
    slide: ['.scene-panel .view3d'],
  },
  {
    id: 'W5',
    title: 'A circle becomes an ellipse (§2.2, Fig 8)',
    text: 'A horizontal circle straight ahead projects to an ellipse whose centre is not the image of the circle’s centre. Step through Fig 8 (the ▶ button, or Space) to build it as the article does: the side view A, the view from above B, then the picture; r, y₀, z₀ and d can be changed.',
    state: { preset: 'fig8' },
    target: '.picture-panel [data-section="fig8"]',
    play: '[data-action="fig8-step"]',
  },
  {
    id: 'W6',
    title: 'Three turns about the global axes (Eq 8, 9)',
    text: '45° about z, then 30° about y, then 18° about x. The matrix is the product of the three, last first; its axis is the eigenvector (0.475, 0.357, 0.805) and its angle 60.025° comes from the trace.',
    state: { preset: 'eq9' },
    target: '.rotation-panel [data-readout="matrix"]',
    slide: ['.rotation-panel .rotation-view'],
  },
  {
    id: 'W7',
    title: 'The direction-cosine sudoku (Eq 10–12)',
    text: 'Three direction cosines leave four proper rotations; Eq 11 and Eq 12 are two of them, reached by quite different Euler angles.',
    state: { preset: 'eq11' },
    target: '.rotation-panel details.figures',
    before: 'sudoku',
  },
  {
    id: 'W8',
    title: 'Turns do not commute (Fig 16)',
    text: '90° about x then 90° about z leaves the face pointing along +x; the other order leaves it along −y.',
    state: { preset: 'fig16' },
    target: '.rotation-panel details.figures',
    before: 'fig16',
  },
  {
    id: 'W9',
    title: 'Two turns are one turn (Fig 20)',
    text: 'Each of those composites is a single 120° turn about a body diagonal: (1, 1, 1)/√3 for one order, (1, −1, 1)/√3 for the other. All eight diagonals are shown.',
    state: { preset: 'fig20' },
    target: '.rotation-panel details.figures',
    before: 'fig20',
  },
  {
    id: 'W10',
    title: 'Rodrigues’ construction (Appendix 2)',
    text: '+140° about p, then +70° about q, is one turn of 193.5° about r = (0.5806, 0.4882, 0.6516); the angle of the triangle at R is 83.3°. The quaternion product agrees.',
    state: { preset: 'app2' },
    target: '.compose-panel [data-readout="compose-eq17"]',
    slide: ['.compose-panel .view3d'],
  },
  {
    id: 'W11',
    title: 'Eq 21b rotates a vector',
    text: 'The quaternion of Rx90 takes the face normal (0, 0, 0, 1) to (0, 0, −1, 0); that of Rz90 takes it on to (0, 1, 0, 0). Each step is worked below, and q₂q₁ does both at once.',
    state: { preset: 'fig16' },
    target: '.rotation-panel [data-readout="quat-chain"]',
  },
  {
    id: 'W12',
    title: 'Airy’s r(θ) (Eq 26, Fig 22)',
    text: 'Airy’s radius grows like θ + θ³/48 near the centre: r(1) = 1.0244, and r = 1 at θ = 0.9774. Linear perspective’s tan θ runs away long before 90°.',
    state: { preset: 'table2' },
    target: '.airy-panel figure.plot',
  },
  {
    id: 'W13',
    title: 'Table 2, live',
    text: 'Every perturbation that vanishes at both ends raises the misrepresentation: the curve’s minimum is at a = 0. Drag on the h(θ) plot to try your own.',
    state: { preset: 'table2' },
    target: '.airy-panel table.table2',
  },
  {
    id: 'W14',
    title: 'The arches in Airy’s projection (Figs 9, 23)',
    text: 'The same arcade through a 160° field of view: linear perspective squeezes it into the middle, Airy’s projection bends straight lines but keeps shapes and areas in balance.',
    state: { preset: 'fig23' },
    target: '.picture-panel .solid-views',
  },
  {
    id: 'maps',
    title: 'Every map of the sphere, and which balances best (§1, §4, note 12)',
    text: 'The same arcade through Lambert’s equal-area map: §1’s sphere of directions can be ironed flat in many ways, and linear perspective and Airy’s are two of them. Choose another under “Map of the sphere”, and turn on Tissot’s indicatrices to see how each stretches the sphere. On Airy’s own measure the equal-area and equidistant maps misrepresent less than Eq 26, and Airy’s 1861 form balanced over the whole picture least of all (the airy panel’s comparison).',
    state: { preset: 'fig23', projection: 'equal-area' },
    target: '.picture-panel .picture-svg',
    slide: ['.picture-panel [data-readout="picture-map"]'],
  },
  {
    id: 'W15',
    title: 'The cone of rays (Appendix 1) and Wootton’s wheels',
    text: 'The rays from the eye to a flat ellipse form an elliptical cone: tan α = a/√(z0² − b²) across, and A1.2 and A1.3 give its axis and semi-angle from the rays to the nearest and farthest points — change a, b, y0, z0 below. A wheel at the centre of the picture has the major axis of its ellipse exactly at right angles to the axle.',
    state: { preset: 'fig12' },
    target: '.picture-panel [data-section="appendix1"]',
  },
  {
    id: 'pascal',
    title: 'What a change of view keeps: Pascal’s line (§1, Fig 4)',
    text: 'Predict first: the eye moves, and every length and angle of the hexagon changes in the picture — will its three points X, Y, Z still be on one line? Move the yaw or pitch beside the picture and watch the table under it: a length, an angle and a ratio change; three on a line, the cross-ratio and “a conic” stay. That is Klein’s definition of a geometry.',
    state: { figure: 'pascal', yaw: 12, pitch: -8, eye: [0.3, 0.4, 0] },
    target: '.projective-panel .projective-main',
    slide: ['.projective-panel .kept-table'],
  },
  {
    id: 'conics',
    title: 'Ellipse, parabola, hyperbola: one object (§1, note 13)',
    text: 'Predict first: standing over the board and looking down, is the circle still drawn as an ellipse? Here the eye’s plane cuts it: the picture is a hyperbola, and Pascal’s line still holds on it. Lower the pitch slowly and find where it turns into a parabola, then an ellipse.',
    state: { figure: 'pascal', eye: [0, 0, 2.5], pitch: -35 },
    target: '.projective-panel [data-readout="conic-kind"]',
    slide: ['.projective-panel .projective-picture'],
  },
  {
    id: 'riemann',
    title: 'One point at infinity, or a line of them (§1, note 14)',
    text: 'Predict first: where do two parallel lines of the board meet? On the Riemann sphere every line, whatever its direction, runs to the one north pole N. In the picture, and on the sphere of directions, each family of parallels meets at its own vanishing point — a whole line of them, the horizon. Turn the spheres with the arrow keys.',
    state: { figure: 'riemann', yaw: 10, pitch: -10 },
    target: '.projective-panel .spheres',
  },
];

/**
 * The whole state a step shows: the default state, then its preset, then its own keys, so that
 * a step reached from another (by the step menu, or ← →) shows what its own link shows, and
 * nothing of the step before (W14's 160° field of view under W3's boxes, say).
 */
export function stepState(step: TourStep): StateInput {
  const { preset, ...own } = step.state;
  return { ...DEFAULT_STATE, ...(preset ? PRESETS[preset]?.state : {}), ...own };
}

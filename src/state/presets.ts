/**
 * The article's worked examples as presets (embed-api.md, notes W1–W15). A preset is applied
 * first; explicit keys given with it override it. It is not kept in the state.
 */
import type { Mat3, Vec3 } from '../core';
import { composeAxisAngle, matrixToEuler, rotationsFromDirectionCosines } from '../core';
import type { LabState, Triple } from './keys';
import { DEG } from '../core/units';
import { DEFAULT_BOARD, FIG4_HEXAGON } from './projectiveKeys';

/**
 * §3.2.1's "sudoku": u at 70° from x, w at 30° from x and 80° from z. Of the four proper
 * rotations that fit, Eq 11 has c32 > 0 and c13 > 0, Eq 12 has c32 < 0 and c13 < 0.
 */
function sudoku(which: 'eq11' | 'eq12'): Triple {
  const all = rotationsFromDirectionCosines(
    Math.cos(70 * DEG),
    Math.cos(30 * DEG),
    Math.cos(80 * DEG),
  );
  const sign = which === 'eq11' ? 1 : -1;
  const m = all.find((r: Mat3) => r[2][1] * sign > 0 && r[0][2] * sign > 0)!;
  const [g, b, a] = matrixToEuler(m, 'ZYX', 'extrinsic').solutions[0]!;
  return [g / DEG, b / DEG, a / DEG];
}

/** A point of the unit sphere from its polar angle θ and azimuth φ (degrees), as in Appendix 2. */
export function spherical(thetaDeg: number, phiDeg: number): Vec3 {
  const t = thetaDeg * DEG;
  const p = phiDeg * DEG;
  return [Math.sin(t) * Math.cos(p), Math.sin(t) * Math.sin(p), Math.cos(t)];
}

/** Appendix 2 (W10): +140° about p, then +70° about q, composed by Eq 17. */
function appendix2(): { axis: Triple; angle: number } {
  const r = composeAxisAngle(
    { axis: spherical(30, 60), angle: 140 * DEG },
    { axis: spherical(70, 80), angle: 70 * DEG },
  );
  return { axis: r.axis, angle: r.angle / DEG };
}

/** The wheels scene seen from the origin, straight ahead, in linear perspective. */
function wheelView(wheel: LabState['wheel'], fov: number): Partial<LabState> {
  return { scene: 'wheels', eye: [0, 0, 0], yaw: 0, pitch: 0, projection: 'linear', wheel, fov };
}

export interface Preset {
  /** What it shows, in our words, citing the article. */
  readonly title: string;
  readonly state: Partial<LabState>;
}

export const PRESETS: Readonly<Record<string, Preset>> = {
  table1: {
    title: 'Fig 6 and Table 1: three boxes from the origin, picture plane at d = 1 (W1, W2, W4)',
    state: {
      scene: 'boxes',
      eye: [0, 0, 0],
      yaw: 0,
      pitch: 0,
      d: 1,
      projection: 'linear',
      // Wide enough for the red box's top (v = 2.5/3): Fig 6 whole in the 4:3 picture.
      fov: 100,
    },
  },
  fig7: {
    title: 'Fig 7: the same boxes from 3 m lower, looking up 30° — three-point perspective (W3)',
    state: { scene: 'boxes', eye: [0, -3, 0], yaw: 0, pitch: 30, d: 1, projection: 'linear' },
  },
  fig23: {
    title: "Figs 9 and 23: rows of arches with circular floor inlays in Airy's projection (W14)",
    state: {
      scene: 'arches',
      eye: [0, 0, 0],
      yaw: 0,
      pitch: 0,
      d: 1,
      projection: 'airy',
      fov: 160,
    },
  },
  fig16: {
    title: 'Fig 16: 90° about x, then 90° about z — the face turns from +z to −y to +x (W8)',
    state: { mode: 'euler', order: 'XYZ', frame: 'extrinsic', angles: [90, 0, 90] },
  },
  fig20: {
    title: 'Fig 20: 120° about (1, 1, 1)/√3, "ppp" — the composite of Fig 16 (W9)',
    state: { mode: 'axis', axis: [1, 1, 1], angle: 120 },
  },
  eq9: {
    title: 'Eq 9: 45° about z, then 30° about y, then 18° about x, global axes (W6)',
    state: { mode: 'euler', order: 'ZYX', frame: 'extrinsic', angles: [45, 30, 18] },
  },
  eq11: {
    title: 'Eq 11: one completion of the direction-cosine "sudoku" of §3.2.1 (W7)',
    state: {
      mode: 'euler',
      order: 'ZYX',
      frame: 'extrinsic',
      angles: sudoku('eq11'),
    },
  },
  eq12: {
    title: 'Eq 12: the other completion of the "sudoku" with β in (−90°, 90°) (W7)',
    state: {
      mode: 'euler',
      order: 'ZYX',
      frame: 'extrinsic',
      angles: sudoku('eq12'),
    },
  },
  app2: {
    title:
      'Appendix 2 and Fig 24: +140° about p (θ 30°, φ 60°), then +70° about q (θ 70°, φ 80°) (W10)',
    state: { mode: 'axis', ...appendix2(), p: [30, 60, 140], q: [70, 80, 70] },
  },
  table2: {
    title: "Table 2: Airy's misrepresentation out to θmax = 90° (W13)",
    state: { thetaMax: 90, balance: 0, perturb: [0, 2] },
  },
  fig8: {
    title:
      'Fig 8: the arches straight ahead, a floor inlay’s circle becoming an ellipse (§2.2, W5)',
    state: {
      scene: 'arches',
      eye: [0, 0, 0],
      yaw: 0,
      pitch: 0,
      projection: 'linear',
      fov: 90,
      d: 1,
    },
  },
  fig12: {
    title: 'Fig 12: a wheel at the centre of the picture, its axle turned 35° (§2.3, W15)',
    state: wheelView([0, 0, 4, 35, 20], 60),
  },
  fig13: {
    title:
      'Fig 13: the same wheel to the side of the picture, where Wootton’s right angle drifts (§2.3)',
    state: wheelView([2.5, -0.5, 5, 35, 0], 90),
  },
  // The family of maps on Airy's measure at Table 2's three edges (note 12, issue 29).
  'compare-1': {
    title: 'Every map on Airy’s measure at θmax = 1 radian, Table 2’s first column (note 12)',
    state: { thetaMax: 180 / Math.PI, balance: 0, perturb: [0, 2] },
  },
  'compare-90': {
    title: 'Every map on Airy’s measure at θmax = π/2, Table 2’s second column (note 12)',
    state: { thetaMax: 90, balance: 0, perturb: [0, 2] },
  },
  'compare-135': {
    title: 'Every map on Airy’s measure at θmax = 3π/4, Table 2’s third column (note 12)',
    state: { thetaMax: 135, balance: 0, perturb: [0, 2] },
  },
  // §1's projective geometry (issue 40).
  fig4: {
    title:
      'Fig 4: Pascal’s hexagon, A, B, C on one arc joined to D, E, F on the other, on a board lying flat before the eye (§1)',
    state: {
      figure: 'pascal',
      hexagon: FIG4_HEXAGON,
      board: DEFAULT_BOARD,
      eye: [0, 0, 0],
      yaw: 0,
      pitch: 0,
      d: 1,
      projection: 'linear',
    },
  },
};

export const PRESET_NAMES = Object.keys(PRESETS);

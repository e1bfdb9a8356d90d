/**
 * What the panels display, computed from the state by the core (embed-api.md, `derived`).
 * Angles in degrees; matrices as three rows.
 */
import type {
  AzimuthalProjection,
  Complex2x2,
  Mat3,
  Q8ArticleName,
  Q8Element,
  Quat,
  Vec3,
} from '../core';
import {
  AZIMUTHAL_PROJECTIONS,
  airyMisrepresentation,
  projectionMisrepresentation,
  cycleNotation,
  directionFromViewer,
  gimbalLockMeasure,
  matrixToEuler,
  q8ArticleName,
  q8Inverse,
  q8Matrix,
  q8Multiply,
  q8Order,
  q8Permutation,
  q8Rotation,
  quatToMatrix,
} from '../core';
import type { LabState, ProjectionName, Triple } from './keys';
import { rotationOf } from './rotation';
import type { CameraDerived } from './camera';
import { cameraOf } from './camera';
import type { ProjectiveDerived } from './projective';
import { projectiveOf } from './projective';

export { DEG } from '../core/units';
import { DEG } from '../core/units';

export interface Derived {
  readonly matrix: Mat3;
  readonly quat: Quat;
  readonly axisAngle: { readonly axis: Vec3; readonly angle: number };
  readonly euler: { readonly solutions: readonly Triple[]; readonly gimbalLock: boolean };
  readonly gimbalLockMeasure: number;
  readonly viewer: {
    readonly eye: Triple;
    readonly yaw: number;
    readonly pitch: number;
    readonly d: number;
  };
  readonly projection: ProjectionName;
  readonly balance: number;
  /** Table 2's integral for the current balance, thetaMax and perturbation (computed on first read). */
  readonly misrepresentation: number;
  /** The q8 panel (embed-api.md "More panels"): the selected element of the quaternion group. */
  readonly q8: Q8Derived;
  /** The two eyes (§1): `eye ∓ (separation/2)·r`, r the viewer's right-hand direction. */
  readonly stereo: { readonly left: Triple; readonly right: Triple };
  /** The camera panel: the viewer recovered from the drawn lines (computed on first read). */
  readonly camera: CameraDerived;
  /**
   * The airy panel: Airy's measure (Table 2's integral) of every azimuthal map at the panel's
   * θmax, and of Airy's form balanced at β = θmax (computed on first read).
   */
  readonly comparison: readonly ComparisonRow[];
  /**
   * The projective panel (§1, Fig 4): the board's figure square-on and in the viewer's picture,
   * with what the core finds in each (computed on first read).
   */
  readonly projective: ProjectiveDerived;
}

/** One map of the picture sphere on Airy's measure: null where its r(θ) diverges inside the cap. */
export interface ComparisonRow {
  readonly projection: AzimuthalProjection | 'airy-balanced';
  readonly total: number | null;
}

export interface Q8Derived {
  readonly element: Q8Element;
  readonly article: Q8ArticleName;
  readonly order: 1 | 2 | 4;
  readonly inverse: Q8Element;
  /** element·times */
  readonly product: Q8Element;
  /** Rows of [re, im] pairs. */
  readonly matrix: Complex2x2;
  /** Cycle notation, as Appendix 3 prints it: `(1546)(2873)`; the identity is `()`. */
  readonly permutation: string;
  /** The turn of the unit quaternion, in degrees (±1: 0 or 360). */
  readonly rotation: { readonly axis: Triple; readonly angle: number };
}

/** The q8 panel's derived values for a state. */
export function q8Of(state: LabState): Q8Derived {
  const x = state.element;
  const r = q8Rotation(x);
  return Object.freeze({
    element: x,
    article: q8ArticleName(x),
    order: q8Order(x),
    inverse: q8Inverse(x),
    product: q8Multiply(x, state.times),
    matrix: q8Matrix(x),
    permutation: cycleNotation(q8Permutation(x)),
    rotation: Object.freeze({
      axis: Object.freeze([...r.axis]) as unknown as Triple,
      angle: r.angle / DEG,
    }),
  });
}

/** The two eyes (§1), `separation` apart across the viewer's line of sight. */
export function eyesOf(state: LabState): { readonly left: Triple; readonly right: Triple } {
  const right = directionFromViewer([1, 0, 0], state.yaw * DEG, state.pitch * DEG);
  const h = state.separation / 2;
  const at = (s: number) =>
    Object.freeze(state.eye.map((e, i) => e + s * h * right[i]!)) as unknown as Triple;
  return Object.freeze({ left: at(-1), right: at(1) });
}

/**
 * The perturbation h(θ) of the `perturb` key (θ in radians): a·sin(nπθ/θmax), or with
 * `perturbShape: 'bump'` the bump a·16(θ/θmax)²(1 − θ/θmax)², which peaks at a mid-way. Both
 * vanish at 0 and at θmax.
 */
export function perturbation(state: LabState): ((theta: number) => number) | undefined {
  const [a, n] = state.perturb;
  if (a === 0) return undefined;
  const tm = state.thetaMax * DEG;
  if (state.perturbShape === 'bump') {
    return (t) => {
      const x = t / tm;
      return a * 16 * x * x * (1 - x) * (1 - x);
    };
  }
  return (t) => a * Math.sin((n * Math.PI * t) / tm);
}

/** Table 2's integral for a state. */
export function misrepresentationOf(state: LabState): number {
  const h = perturbation(state);
  return airyMisrepresentation(state.thetaMax * DEG, {
    balanceRadius: state.balance * DEG,
    ...(h ? { perturbation: h } : {}),
  });
}

/**
 * Every azimuthal map's ∫₀^θmax Q sin θ dθ at the state's θmax (`airy` with the state's balance
 * radius), then Airy's form balanced over the whole cap (β = θmax); null where r diverges
 * inside the cap (linear perspective at θmax ≥ 90°) or the map ends before it (orthographic
 * beyond 90°).
 */
export function comparisonOf(state: LabState): readonly ComparisonRow[] {
  const tm = state.thetaMax * DEG;
  const total = (kind: AzimuthalProjection, beta: number): number | null => {
    if (kind === 'orthographic' && tm > Math.PI / 2) return null;
    const v = projectionMisrepresentation(kind, tm, beta);
    return Number.isFinite(v) ? v : null;
  };
  const rows: ComparisonRow[] = AZIMUTHAL_PROJECTIONS.map((projection) =>
    Object.freeze({
      projection,
      total: total(projection, projection === 'airy' ? state.balance * DEG : 0),
    }),
  );
  rows.push(Object.freeze({ projection: 'airy-balanced' as const, total: total('airy', tm) }));
  return Object.freeze(rows);
}

/**
 * What the panels display for a state. `cameraHalfWidth` is the half-width, in picture units, of
 * the frame the camera panel's lines are drawn in (1 for a photo; by default the group's own
 * picture).
 */
export function derive(state: LabState, cameraHalfWidth?: number | null): Derived {
  const q = rotationOf(state);
  const matrix = quatToMatrix(q);
  const euler = matrixToEuler(matrix, state.order, state.frame);
  const toDeg = (v: Vec3): Triple => Object.freeze([v[0] / DEG, v[1] / DEG, v[2] / DEG]) as Triple;
  let misrepresentation: number | undefined;
  let camera: CameraDerived | undefined;
  let q8: Q8Derived | undefined;
  let stereo: ReturnType<typeof eyesOf> | undefined;
  let comparison: readonly ComparisonRow[] | undefined;
  let projective: ProjectiveDerived | undefined;
  const out = {
    matrix: freezeMatrix(matrix),
    quat: Object.freeze([...q]) as unknown as Quat,
    axisAngle: Object.freeze({
      axis: Object.freeze([...state.axis]) as unknown as Vec3,
      angle: state.angle,
    }),
    euler: Object.freeze({
      solutions: Object.freeze(euler.solutions.map(toDeg)),
      gimbalLock: euler.gimbalLock,
    }),
    gimbalLockMeasure: gimbalLockMeasure(
      [state.angles[0] * DEG, state.angles[1] * DEG, state.angles[2] * DEG],
      state.order,
      state.frame,
    ),
    viewer: Object.freeze({ eye: state.eye, yaw: state.yaw, pitch: state.pitch, d: state.d }),
    projection: state.projection,
    balance: state.balance,
  };
  // Worked out when a panel first reads them: a drag changes the state every frame, and most
  // panels read only a few of these.
  Object.defineProperty(out, 'q8', {
    enumerable: true,
    get: () => (q8 ??= q8Of(state)),
  });
  Object.defineProperty(out, 'stereo', {
    enumerable: true,
    get: () => (stereo ??= eyesOf(state)),
  });
  Object.defineProperty(out, 'misrepresentation', {
    enumerable: true,
    get: () => (misrepresentation ??= misrepresentationOf(state)),
  });
  Object.defineProperty(out, 'comparison', {
    enumerable: true,
    get: () => (comparison ??= comparisonOf(state)),
  });
  Object.defineProperty(out, 'projective', {
    enumerable: true,
    get: () => (projective ??= projectiveOf(state)),
  });
  Object.defineProperty(out, 'camera', {
    enumerable: true,
    get: () => (camera ??= cameraOf(state, cameraHalfWidth ?? undefined)),
  });
  return Object.freeze(out) as Derived;
}

function freezeMatrix(m: Mat3): Mat3 {
  return Object.freeze(m.map((row) => Object.freeze([...row]))) as unknown as Mat3;
}

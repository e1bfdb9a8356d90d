/**
 * What each kind of drawing is drawn from, named once. A part of a panel says which of these
 * it shows (`changeGate` in panels/panel.ts) and is drawn again only when one of them changed:
 * a drag of the t need not redraw Airy's plots. A new state key joins the input whose drawings
 * it changes, here, and every part that shows that input follows it; `tests/state/inputs.test.ts`
 * fails for a key that is in none.
 */
import type { Derived } from './derived';
import type { LabState } from './keys';

type Inputs = (s: LabState, d: Derived) => readonly unknown[];

export const INPUTS = {
  /** The turn of the t, whichever way it was given (Euler angles, axis and angle, quaternion). */
  turn: (s, d) => [d.quat, s.mode, s.order, s.frame],
  /** The scene and what is in it (the t's turn, when the scene is the t). */
  world: (s, d) => [s.scene, s.wheel, s.scene === 't' ? d.quat : 0],
  /** Where the eye is and how it looks: its aim, the picture plane's distance, the field of view. */
  viewer: (s) => [s.eye, s.yaw, s.pitch, s.d, s.fov],
  /** The map of the picture sphere, and the balance of Airy's. */
  map: (s) => [s.projection, s.balance],
  /** One eye or two, and how far apart. */
  stereo: (s) => [s.stereo, s.separation],
  /** Airy's measure (§4, Table 2): the cap, the balance, the perturbation, the field of view. */
  measure: (s) => [s.thetaMax, s.balance, s.perturb, s.perturbShape, s.fov],
  /** The camera panel's photograph: its lines, principal point, lens and circle. */
  photo: (s) => [s.lines, s.principal, s.lens, s.circle],
  /** The quaternion group's element and the one it is multiplied by. */
  group: (s) => [s.element, s.times],
  /** The two rotations composed (§3.2.2). */
  compose: (s) => [s.p, s.q],
  /** The projective panel's board and its figure (§1, Fig 4). */
  figure: (s) => [s.figure, s.hexagon, s.triangles, s.board],
} satisfies Record<string, Inputs>;

export type InputName = keyof typeof INPUTS;

/** The values of the named inputs now, in order (compared by value: see `changeGate`). */
export function inputValues(
  state: LabState,
  derived: Derived,
  names: readonly InputName[],
): unknown[] {
  return names.flatMap((name): readonly unknown[] => INPUTS[name](state, derived));
}

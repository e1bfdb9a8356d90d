/**
 * The rotation a state describes, and the rewriting of the other representations from the
 * one being edited (embed-api.md: the mode's own keys are the source of truth).
 */
import type { Quat } from '../core';
import {
  matrixToAxisAngle,
  matrixToEuler,
  quatFromAxisAngle,
  quatFromEuler,
  quatFromMatrix,
  quatNormalize,
  quatToAxisAngle,
  quatToMatrix,
} from '../core';
import type { LabState, Mode, Triple } from './keys';
import { DEG } from '../core/units';

/** The unit quaternion of the rotation defined by the mode's own keys. */
export function rotationOf(state: LabState): Quat {
  switch (state.mode) {
    case 'euler':
      return quatFromEuler(
        [state.angles[0] * DEG, state.angles[1] * DEG, state.angles[2] * DEG],
        state.order,
        state.frame,
      );
    case 'axis':
      return quatFromAxisAngle(state.axis, state.angle * DEG);
    case 'quat':
      return quatNormalize(state.quat);
  }
}

const tidy = (x: number): number => (Math.abs(x) < 1e-13 ? 0 : x);
const tidy3 = (v: readonly number[]): Triple => Object.freeze(v.map(tidy)) as unknown as Triple;

/**
 * The state with every representation other than `mode`'s rewritten from the rotation, so that
 * all of them describe the same rotation. The edited one keeps exactly what was given.
 */
export function reconcile(state: LabState): LabState {
  const mode: Mode = state.mode;
  const q = rotationOf(state);
  const m = quatToMatrix(q);
  const next = { ...state };
  if (mode !== 'euler') {
    const [first] = matrixToEuler(m, state.order, state.frame).solutions;
    next.angles = tidy3(first!.map((a) => a / DEG));
  }
  if (mode === 'euler') {
    const aa = matrixToAxisAngle(m);
    next.axis = tidy3(aa.axis);
    next.angle = tidy(aa.angle / DEG);
    next.quat = Object.freeze(quatFromMatrix(m).map(tidy)) as unknown as LabState['quat'];
  } else if (mode === 'axis') {
    next.quat = Object.freeze(q.map(tidy)) as unknown as LabState['quat'];
  } else {
    const aa = quatToAxisAngle(q);
    next.axis = tidy3(aa.axis);
    next.angle = tidy(aa.angle / DEG);
  }
  return next;
}

/**
 * The mode and the mode's own keys, as given: `setState` with them puts the rotation back exactly
 * as it was (a drag undone, say), every other representation rewritten from them.
 */
export function rotationKeys(
  state: LabState,
): Pick<LabState, 'mode'> &
  Partial<Pick<LabState, 'angles' | 'order' | 'frame' | 'axis' | 'angle' | 'quat'>> {
  switch (state.mode) {
    case 'euler':
      return { mode: 'euler', angles: state.angles, order: state.order, frame: state.frame };
    case 'axis':
      return { mode: 'axis', axis: state.axis, angle: state.angle };
    case 'quat':
      return { mode: 'quat', quat: state.quat };
  }
}

/**
 * Turning a new rotation into the keys of the representation being edited, continuously:
 * while the learner drags, Euler angles never jump to the other solution, the axis never flips,
 * and the quaternion never changes sign.
 */
import type { Mat3, Quat } from '../core';
import { eulerToMatrix, matrixToEuler, quatToAxisAngle, quatToMatrix } from '../core';
import type { LabState, StateInput, Triple } from './keys';
import { DEG } from '../core/units';

/** x + 360k for the whole k that brings it nearest to `near`. */
export function unwrapNear(x: number, near: number): number {
  return x + 360 * Math.round((near - x) / 360);
}

function distance(m: Mat3, deg: readonly number[], state: LabState): number {
  const e = eulerToMatrix([deg[0]! * DEG, deg[1]! * DEG, deg[2]! * DEG], state.order, state.frame);
  let worst = 0;
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) worst = Math.max(worst, Math.abs(e[i]![j]! - m[i]![j]!));
  return worst;
}

/** The Euler triple of q nearest (as unwrapped angles, degrees) to the state's current one. */
export function nearestEuler(state: LabState, q: Quat): Triple {
  const m = quatToMatrix(q);
  const { solutions, gimbalLock } = matrixToEuler(m, state.order, state.frame);
  const current = state.angles;
  const candidates: number[][] = [];
  for (const s of solutions) {
    const deg = s.map((a, i) => unwrapNear(a / DEG, current[i]!));
    candidates.push(deg);
    if (gimbalLock) {
      // A one-parameter family (first and third axes aligned): keep the third angle where it
      // was and fold the difference into the first, with whichever sign rebuilds the matrix.
      const c = current[2];
      for (const sign of [1, -1]) {
        const a = unwrapNear(deg[0]! - sign * c, current[0]);
        const candidate = [a, deg[1]!, c];
        if (distance(m, candidate, state) < 1e-6) candidates.push(candidate);
      }
    }
  }
  let best = candidates[0]!;
  let bestCost = Infinity;
  for (const c of candidates) {
    const cost = c.reduce((acc, a, i) => acc + (a - current[i]!) ** 2, 0);
    if (cost < bestCost) {
      bestCost = cost;
      best = c;
    }
  }
  return best as unknown as Triple;
}

/** The keys that set rotation q in the state's own mode, continuously with its current values. */
export function inputForRotation(state: LabState, q: Quat): StateInput {
  switch (state.mode) {
    case 'euler':
      return { angles: nearestEuler(state, q) };
    case 'axis': {
      const aa = quatToAxisAngle(q);
      const n = Math.hypot(...state.axis);
      const flip = aa.axis.reduce((acc, x, i) => acc + (x * state.axis[i]!) / n, 0) < 0;
      const axis = aa.axis.map((x) => (flip ? -x : x)) as unknown as Triple;
      const angle = (flip ? -aa.angle : aa.angle) / DEG;
      return { axis, angle: unwrapNear(angle, state.angle) };
    }
    case 'quat': {
      const n = Math.hypot(...state.quat);
      const dot = q.reduce((acc, x, i) => acc + x * state.quat[i]!, 0);
      const s = (dot < 0 ? -1 : 1) * n;
      return { quat: q.map((x) => x * s) as unknown as LabState['quat'] };
    }
  }
}

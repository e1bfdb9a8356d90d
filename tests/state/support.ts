import type { LabState } from '../../src/state';
import { axisAngleToMatrix, eulerToMatrix, quatToMatrix } from '../../src/core';

const DEG = Math.PI / 180;

/** The largest entry-wise difference between the matrices of the three representations. */
export function rotationError(s: LabState): number {
  const e = eulerToMatrix(
    [s.angles[0] * DEG, s.angles[1] * DEG, s.angles[2] * DEG],
    s.order,
    s.frame,
  );
  const a = axisAngleToMatrix(s.axis, s.angle * DEG);
  const q = quatToMatrix(s.quat);
  let worst = 0;
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) {
      worst = Math.max(worst, Math.abs(e[i]![j]! - a[i]![j]!), Math.abs(e[i]![j]! - q[i]![j]!));
    }
  return worst;
}

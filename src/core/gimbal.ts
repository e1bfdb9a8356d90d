/**
 * What gimbal lock takes away (§3.2.2): at lock two ring axes are parallel and one direction of
 * turning cannot be reached by any small change of the three angles.
 */
import type { EulerFrame, EulerOrder, Vec3 } from './types';
import { axesOfGimbal } from './euler';
import { cross3, length3 } from './vec3';
import { checkFrame, checkOrder, checkVec3 } from './validate';

/**
 * The direction of turning that the gimbal reaches least easily for these angles: the unit
 * normal to the two ring axes that are furthest from parallel. At gimbal lock it is
 * perpendicular to all three ring axes — the "lost" axis. Also returns which two rotations'
 * rings are most nearly aligned.
 */
export function gimbalLostAxis(
  angles: Vec3,
  order: EulerOrder,
  frame: EulerFrame,
): { axis: Vec3; aligned: [number, number] } {
  checkVec3(angles, 'angles');
  checkOrder(order);
  checkFrame(frame);
  const g = axesOfGimbal(angles, order, frame);
  const pairs: [number, number][] = [
    [0, 1],
    [1, 2],
    [0, 2],
  ];
  const crosses = pairs.map(([a, b]) => cross3(g[a]!, g[b]!));
  const sizes = crosses.map(length3);
  let widest = 0;
  let narrowest = 0;
  for (let k = 1; k < 3; k++) {
    if (sizes[k]! > sizes[widest]!) widest = k;
    if (sizes[k]! < sizes[narrowest]!) narrowest = k;
  }
  const c = crosses[widest]!;
  const n = sizes[widest]!;
  return { axis: [c[0] / n, c[1] / n, c[2] / n], aligned: pairs[narrowest]! };
}

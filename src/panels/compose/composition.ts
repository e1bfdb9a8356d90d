/**
 * The compose panel's numbers (§3.3, Eq 14 and 17, Appendix 2): two turns given as (θ, φ, angle)
 * in degrees, their poles P and Q on the unit sphere, the pole R and angle γ of the one turn they
 * make, the image S of R under the first turn, and the same composite by the quaternion product
 * (Eq 21b) as a check. Pure: the panel and the build's first picture (scripts/firstPictures3d.ts)
 * both draw from it.
 */
import {
  composeAxisAngle,
  quatFromAxisAngle,
  quatMultiply,
  quatRotate,
  quatToAxisAngle,
} from '../../core';
import { spherical } from '../../state';
import type { Triple } from '../../state';
import { DEG } from '../../core/units';

export function composition(pTurn: Triple, qTurn: Triple) {
  const p = spherical(pTurn[0], pTurn[1]);
  const q = spherical(qTurn[0], qTurn[1]);
  const alpha = pTurn[2] * DEG;
  const beta = qTurn[2] * DEG;
  const composite = composeAxisAngle({ axis: p, angle: alpha }, { axis: q, angle: beta });
  const viaQuat = quatToAxisAngle(
    quatMultiply(quatFromAxisAngle(q, beta), quatFromAxisAngle(p, alpha)),
  );
  const r = composite.axis;
  const s = quatRotate(quatFromAxisAngle(p, alpha), r);
  return { p, q, alpha, beta, r, s, gamma: composite.angle, viaQuat };
}

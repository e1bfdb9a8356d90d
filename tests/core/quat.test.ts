import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Matrix4, Quaternion, Vector3 } from 'three';
import type { Quat, Vec3 } from '../../src/core';
import {
  axisAngleToMatrix,
  quatConjugate,
  quatFromAxisAngle,
  quatFromMatrix,
  quatInverse,
  quatMultiply,
  quatNorm,
  quatNormalize,
  quatRotate,
  quatSlerp,
  quatToAxisAngle,
  quatToMatrix,
  transform,
} from '../../src/core';
import {
  anyAngle,
  expectClose,
  expectMatClose,
  expectSameRotationQuat,
  unitQuat,
  unitVec,
} from './helpers';

const s = Math.SQRT1_2;

describe('Hamilton product (Appendix 3)', () => {
  const one: Quat = [1, 0, 0, 0];
  const i: Quat = [0, 1, 0, 0];
  const j: Quat = [0, 0, 1, 0];
  const k: Quat = [0, 0, 0, 1];
  it('ij = k, jk = i, ki = j, ji = −k, i² = j² = k² = ijk = −1 (not the printed Eq 18: note 3)', () => {
    expect(quatMultiply(i, j)).toEqual(k);
    expect(quatMultiply(j, k)).toEqual(i);
    expect(quatMultiply(k, i)).toEqual(j);
    expectClose(quatMultiply(j, i), [0, 0, 0, -1], 0);
    for (const q of [i, j, k]) expectClose(quatMultiply(q, q), [-1, 0, 0, 0], 0);
    expectClose(quatMultiply(quatMultiply(i, j), k), [-1, 0, 0, 0], 0);
    expect(quatMultiply(one, i)).toEqual(i);
  });

  it('agrees with three.js Quaternion.multiply (mind its x, y, z, w order)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const t = new Quaternion(a[1], a[2], a[3], a[0]).multiply(
          new Quaternion(b[1], b[2], b[3], b[0]),
        );
        expectClose(quatMultiply(a, b), [t.w, t.x, t.y, t.z], 1e-15);
      }),
    );
  });

  it('a·b is b first, then a, as matrices', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVec, (a, b, v) => {
        expectClose(quatRotate(quatMultiply(a, b), v), quatRotate(a, quatRotate(b, v)), 1e-14);
      }),
    );
  });
});

describe('Eq 21b', () => {
  it('W11 (§3.4): (1/√2, 1/√2, 0, 0) then (1/√2, 0, 0, 1/√2) turns (0,0,0,1) to (0,0,−1,0) to (0,1,0,0)', () => {
    const rx: Quat = [s, s, 0, 0];
    const rz: Quat = [s, 0, 0, s];
    const face: Vec3 = [0, 0, 1];
    const afterX = quatRotate(rx, face);
    expectClose(afterX, [0, -1, 0], 1e-15);
    expectClose(quatRotate(rz, afterX), [1, 0, 0], 1e-15);
    // The reverse order ends facing −y (Fig 16, lower panel).
    expectClose(quatRotate(rx, quatRotate(rz, face)), [0, -1, 0], 1e-15);
  });

  it('equals the rotation matrix, and three.js Vector3.applyQuaternion', () => {
    fc.assert(
      fc.property(
        unitQuat,
        unitVec,
        fc.double({ min: 0.1, max: 100, noNaN: true }),
        (q, v, len) => {
          const a: Vec3 = [v[0] * len, v[1] * len, v[2] * len];
          const r = quatRotate(q, a);
          expectClose(r, transform(quatToMatrix(q), a), 1e-12 * len);
          const t = new Vector3(...a).applyQuaternion(new Quaternion(q[1], q[2], q[3], q[0]));
          expectClose(r, [t.x, t.y, t.z], 1e-12 * len);
        },
      ),
    );
  });

  it('normalises the quaternion first', () => {
    expectClose(quatRotate([2 * s, 2 * s, 0, 0], [0, 0, 1]), [0, -1, 0], 1e-15);
  });
});

describe('conversions', () => {
  it('quaternion → matrix → quaternion (w ≥ 0), and against three.js', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = quatToMatrix(q);
        const back = quatFromMatrix(m);
        expect(back[0]).toBeGreaterThanOrEqual(0);
        expectSameRotationQuat(back, q, 1e-14);
        const m4 = new Matrix4().set(
          m[0][0],
          m[0][1],
          m[0][2],
          0,
          m[1][0],
          m[1][1],
          m[1][2],
          0,
          m[2][0],
          m[2][1],
          m[2][2],
          0,
          0,
          0,
          0,
          1,
        );
        const t = new Quaternion().setFromRotationMatrix(m4);
        expectSameRotationQuat(back, [t.w, t.x, t.y, t.z], 1e-13);
      }),
      { numRuns: 300 },
    );
  });

  it('quatFromMatrix is exact at 180° turns and keeps w = +0', () => {
    for (const axis of [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, -1, 0],
      [1, 1, 1],
    ] as Vec3[]) {
      const q = quatFromMatrix(axisAngleToMatrix(axis, Math.PI));
      expect(Math.abs(q[0])).toBeLessThan(1e-15);
      expect(Object.is(q[0], -0)).toBe(false);
      const n = Math.hypot(...axis);
      expectClose(
        q.slice(1),
        axis.map((x) => x / n),
        1e-15,
      );
    }
  });

  it('axis–angle → quaternion → axis–angle, with angle in [0, 2π]', () => {
    fc.assert(
      fc.property(
        unitVec,
        fc.double({ min: 1e-6, max: 2 * Math.PI - 1e-6, noNaN: true }),
        (u, a) => {
          const back = quatToAxisAngle(quatFromAxisAngle(u, a));
          expect(back.angle).toBeCloseTo(a, 12);
          expectClose(back.axis, u, 1e-9);
        },
      ),
    );
    expect(quatToAxisAngle([1, 0, 0, 0])).toEqual({ axis: [1, 0, 0], angle: 0 });
    expect(quatToAxisAngle([-1, 0, 0, 0]).angle).toBeCloseTo(2 * Math.PI, 15);
  });

  it('three.js setFromAxisAngle agrees with Eq 19', () => {
    fc.assert(
      fc.property(unitVec, anyAngle, (u, a) => {
        const t = new Quaternion().setFromAxisAngle(new Vector3(...u), a);
        expectClose(quatFromAxisAngle(u, a), [t.w, t.x, t.y, t.z], 1e-15);
      }),
    );
  });
});

describe('norm, conjugate, inverse', () => {
  it('q·q⁻¹ = 1 for any non-zero q, and the conjugate reverses a unit rotation', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (u, len) => {
        const q = u.map((x) => x * len) as unknown as Quat;
        expect(quatNorm(q)).toBeCloseTo(len, 9);
        expectClose(quatMultiply(q, quatInverse(q)), [1, 0, 0, 0], 1e-12);
        expectClose(quatNormalize(q), u, 1e-15);
        expectClose(quatMultiply(u, quatConjugate(u)), [1, 0, 0, 0], 1e-15);
      }),
    );
  });

  it('survives tiny and huge norms', () => {
    expectClose(
      quatMultiply([1e-200, 0, 0, 0], quatInverse([1e-200, 0, 0, 0])),
      [1, 0, 0, 0],
      1e-15,
    );
    expectClose(quatMultiply([1e200, 0, 0, 0], quatInverse([1e200, 0, 0, 0])), [1, 0, 0, 0], 1e-15);
    expectClose(quatNormalize([1e300, 1e300, 0, 0]), [s, s, 0, 0], 1e-15);
  });
});

describe('slerp', () => {
  it('hits its endpoints', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        expectClose(quatSlerp(a, b, 0), a, 1e-15);
        expectSameRotationQuat(quatSlerp(a, b, 1), b, 1e-15);
      }),
    );
  });

  it('turns at constant angular speed along the shorter arc', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const total = quatToAxisAngle(quatMultiply(b, quatConjugate(a)));
        const totalAngle = Math.min(total.angle, 2 * Math.PI - total.angle); // shorter arc
        const part = quatToAxisAngle(quatMultiply(quatSlerp(a, b, t), quatConjugate(a)));
        const partAngle = Math.min(part.angle, 2 * Math.PI - part.angle);
        expect(partAngle).toBeCloseTo(t * totalAngle, 7);
        expect(totalAngle).toBeLessThanOrEqual(Math.PI + 1e-12);
      }),
    );
  });

  it('agrees with three.js Quaternion.slerp', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const ta = new Quaternion(a[1], a[2], a[3], a[0]);
        const tb = new Quaternion(b[1], b[2], b[3], b[0]);
        const r = ta.slerp(tb, t);
        expectSameRotationQuat(quatSlerp(a, b, t), [r.w, r.x, r.y, r.z], 1e-7);
      }),
    );
  });

  it('is well behaved for identical and opposite inputs', () => {
    const q: Quat = [0.5, 0.5, 0.5, 0.5];
    expectClose(quatSlerp(q, q, 0.3), q, 1e-15);
    expectClose(quatSlerp(q, [-0.5, -0.5, -0.5, -0.5], 0.3), q, 1e-15);
  });
});

describe('quatFromMatrix round trip via matrices', () => {
  it('matrix → quaternion → matrix', () => {
    fc.assert(
      fc.property(unitVec, anyAngle, (u, a) => {
        const m = axisAngleToMatrix(u, a);
        expectMatClose(quatToMatrix(quatFromMatrix(m)), m, 1e-14);
      }),
    );
  });
});

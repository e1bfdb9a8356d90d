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
  quatRotateAll,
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

describe('quatRotate: the inline fast path and the checked path agree', () => {
  const anyQuat = fc
    .tuple(
      fc.double({ min: -1e3, max: 1e3, noNaN: true }),
      fc.double({ min: -1e3, max: 1e3, noNaN: true }),
      fc.double({ min: -1e3, max: 1e3, noNaN: true }),
      fc.double({ min: -1e3, max: 1e3, noNaN: true }),
    )
    .filter((q) => Math.hypot(...q) > 1e-3);
  const anyVec = fc.tuple(
    fc.double({ min: -1e3, max: 1e3, noNaN: true }),
    fc.double({ min: -1e3, max: 1e3, noNaN: true }),
    fc.double({ min: -1e3, max: 1e3, noNaN: true }),
  );
  it('for any non-zero q (normalised or not) it equals three.js on the normalised quaternion', () => {
    fc.assert(
      fc.property(anyQuat, anyVec, (q, v) => {
        const n = Math.hypot(...q);
        const t = new Vector3(...v).applyQuaternion(
          new Quaternion(q[1] / n, q[2] / n, q[3] / n, q[0] / n),
        );
        const scale = Math.max(1, Math.hypot(...v));
        expectClose(quatRotate(q as Quat, v as Vec3), [t.x, t.y, t.z], 1e-12 * scale);
      }),
    );
  });
  it('extreme norms take the checked path and still give the rotation', () => {
    const q: Quat = [0.8, 0.2, -0.4, 0.3];
    const v: Vec3 = [0.3, -1.2, 2];
    const expected = quatRotate(q, v);
    for (const k of [1e-160, 1e-300, 1e160, 1e300])
      expectClose(quatRotate(q.map((x) => x * k) as unknown as Quat, v), expected, 1e-14);
  });
  it('bad input through either path is a RangeError naming the argument', () => {
    const v: Vec3 = [1, 2, 3];
    const bad: [unknown, unknown, RegExp][] = [
      [[1, 0, 0, NaN], v, /^q\[3\]/],
      [[1, 0, 0, Infinity], v, /^q\[3\]/],
      [[1, 0, '0', 0], v, /^q\[2\]/],
      [[0, 0, 0, 0], v, /^q must have non-zero length/],
      [[1, 0, 0], v, /^q must be an array of 4/],
      [null, v, /^q must be an array of 4/],
      [[1, 0, 0, 0], [1, 2, -Infinity], /^v\[2\]/],
      [[1, 0, 0, 0], [1, 2], /^v must be an array of 3/],
      [[1, 0, 0, 0], undefined, /^v must be an array of 3/],
      [[1, 0, 0, 0], 'abc', /^v must be an array of 3/],
    ];
    for (const [q, w, message] of bad)
      expect(() => quatRotate(q as Quat, w as Vec3)).toThrow(message);
  });
});

describe('quatRotateAll: Eq 21b over packed points', () => {
  it('equals quatRotate point by point, into a new array or in place', () => {
    fc.assert(
      fc.property(
        unitQuat,
        fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 3, maxLength: 60 }),
        (q, raw) => {
          const coords = raw.slice(0, raw.length - (raw.length % 3));
          const points = Float64Array.from(coords);
          const out = quatRotateAll(q, points);
          for (let i = 0; i < coords.length; i += 3)
            expectClose(
              [out[i]!, out[i + 1]!, out[i + 2]!],
              quatRotate(q, [coords[i]!, coords[i + 1]!, coords[i + 2]!]),
              1e-13,
            );
          expect(Array.from(points)).toEqual(coords); // the input is left alone
          quatRotateAll(q, points, points);
          expectClose(Array.from(points), Array.from(out), 0);
        },
      ),
    );
  });
  it('normalises q first (a scaled quaternion turns the same way)', () => {
    const p = Float64Array.of(1, 2, 3, -4, 5, 0.5);
    const q: Quat = [0.8, 0.2, -0.4, 0.3];
    expectClose(
      Array.from(quatRotateAll([8, 2, -4, 3], p)),
      Array.from(quatRotateAll(quatNormalize(q.map((x) => x * 10) as unknown as Quat), p)),
      1e-15,
    );
  });
  it('rejects bad input with a RangeError and leaves out untouched', () => {
    const q: Quat = [1, 0, 0, 0];
    const out = new Float64Array(6).fill(7);
    expect(() => quatRotateAll(q, Float64Array.of(1, 2, NaN, 4, 5, 6), out)).toThrow(
      /^points\[2\] must be a finite number/,
    );
    expect(Array.from(out)).toEqual([7, 7, 7, 7, 7, 7]);
    expect(() => quatRotateAll(q, Float64Array.of(1, 2))).toThrow(/triples/);
    expect(() => quatRotateAll(q, [1, 2, 3] as unknown as Float64Array)).toThrow(/Float64Array/);
    expect(() => quatRotateAll(q, Float64Array.of(1, 2, 3), new Float64Array(6))).toThrow(
      /out must be a Float64Array of length 3/,
    );
    expect(() => quatRotateAll([0, 0, 0, 0], Float64Array.of(1, 2, 3))).toThrow(/non-zero/);
  });
});

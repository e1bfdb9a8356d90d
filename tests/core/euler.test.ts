import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Euler, Matrix4, Quaternion } from 'three';
import type { EulerFrame, EulerOrder, Mat3, Vec3 } from '../../src/core';
import {
  EULER_FRAMES,
  EULER_ORDERS,
  eulerFactors,
  eulerToMatrix,
  gimbalAxes,
  gimbalLockMeasure,
  matrixToEuler,
  multiply,
  quatFromEuler,
  quatToMatrix,
  rotationsFromDirectionCosines,
  rotationX,
  rotationY,
  rotationZ,
  transform,
  isProperEuler,
  wrapAngle,
} from '../../src/core';
import { DEG, angles3, expectClose, expectMatClose, fixed } from './helpers';

/** three.js's Euler keeps each angle under its axis letter, not in the order applied. */
function threeEuler(angles: Vec3, order: EulerOrder): Euler {
  const by: Record<string, number> = {};
  [...order].forEach((axis, i) => (by[axis] = angles[i]!));
  return new Euler(by.X, by.Y, by.Z, order as 'XYZ');
}

/** Our angles (in application order) from a three.js Euler. */
function fromThree(e: Euler, order: EulerOrder): Vec3 {
  const by: Record<string, number> = { X: e.x, Y: e.y, Z: e.z };
  return [by[order[0]!]!, by[order[1]!]!, by[order[2]!]!];
}

const ALL = EULER_ORDERS.flatMap((order) => EULER_FRAMES.map((frame) => [order, frame] as const));

describe('eulerToMatrix', () => {
  it('W6 (§3.2.1, Eq 9): γ = π/4 about z, β = π/6 about y, α = π/10 about x, global axes', () => {
    const m = eulerToMatrix([Math.PI / 4, Math.PI / 6, Math.PI / 10], 'ZYX', 'extrinsic');
    // Eq 9 as printed, to three decimals.
    expect(m.map((row) => fixed(row, 3))).toEqual([
      '0.612, -0.612, 0.500',
      '0.782, 0.563, -0.268',
      '-0.118, 0.555, 0.824',
    ]);
    // Eq 8 is Mx·My·Mz.
    expectMatClose(
      m,
      multiply(rotationX(Math.PI / 10), multiply(rotationY(Math.PI / 6), rotationZ(Math.PI / 4))),
    );
  });

  it.each(ALL)('%s %s: extrinsic is R3·R2·R1 and intrinsic is R1·R2·R3', (order, frame) => {
    const angles: Vec3 = [0.3, -1.1, 2.2];
    const [r1, r2, r3] = eulerFactors(angles, order);
    const expected =
      frame === 'extrinsic' ? multiply(r3, multiply(r2, r1)) : multiply(r1, multiply(r2, r3));
    expectMatClose(eulerToMatrix(angles, order, frame), expected, 1e-15);
  });

  it('intrinsic order ijk equals extrinsic kji with the angles reversed (§3.2.2)', () => {
    const a: Vec3 = [0.4, 0.9, -1.3];
    expectMatClose(
      eulerToMatrix(a, 'ZYX', 'intrinsic'),
      eulerToMatrix([a[2], a[1], a[0]], 'XYZ', 'extrinsic'),
      1e-15,
    );
  });

  it('W8 (Fig 16): Rx90 then Rz90 turns the face normal +z to −y to +x; the reverse ends at −y', () => {
    const n: Vec3 = [0, 0, 1];
    const afterX = transform(eulerToMatrix([Math.PI / 2, 0, 0], 'XYZ', 'extrinsic'), n);
    expectClose(afterX, [0, -1, 0], 1e-15);
    const xThenZ = eulerToMatrix([Math.PI / 2, 0, Math.PI / 2], 'XYZ', 'extrinsic');
    expectClose(transform(xThenZ, n), [1, 0, 0], 1e-15);
    const zThenX = eulerToMatrix([Math.PI / 2, 0, Math.PI / 2], 'ZYX', 'extrinsic');
    expectClose(transform(zThenX, n), [0, -1, 0], 1e-15);
  });

  it('agrees with three.js Euler → Matrix4 (three.js orders are intrinsic)', () => {
    const taitBryan = EULER_ORDERS.filter((o) => !isProperEuler(o));
    fc.assert(
      fc.property(angles3, fc.constantFrom(...taitBryan), (angles, order) => {
        const m4 = new Matrix4().makeRotationFromEuler(threeEuler(angles, order));
        const e = m4.elements; // column-major
        const three: Mat3 = [
          [e[0]!, e[4]!, e[8]!],
          [e[1]!, e[5]!, e[9]!],
          [e[2]!, e[6]!, e[10]!],
        ];
        expectMatClose(eulerToMatrix(angles, order, 'intrinsic'), three, 1e-14);
      }),
    );
  });
});

describe('matrixToEuler', () => {
  it('W6: recovers 45°, 30°, 18° from Eq 9 as the first solution', () => {
    const m = eulerToMatrix([45 * DEG, 30 * DEG, 18 * DEG], 'ZYX', 'extrinsic');
    const { solutions, gimbalLock } = matrixToEuler(m, 'ZYX', 'extrinsic');
    expect(gimbalLock).toBe(false);
    expect(solutions).toHaveLength(2);
    expectClose(solutions[0]!, [45 * DEG, 30 * DEG, 18 * DEG], 1e-14);
    // The other solution: (γ + π, π − β, α + π), wrapped.
    expectClose(solutions[1]!, [-135 * DEG, 150 * DEG, -162 * DEG], 1e-14);
  });

  it('W7 (Eq 10–12): the completions of the sudoku and their Euler angles', () => {
    const found = rotationsFromDirectionCosines(
      Math.cos(70 * DEG),
      Math.cos(30 * DEG),
      Math.cos(80 * DEG),
    );
    expect(found).toHaveLength(4);
    const printed = found.map((m) => m.map((row) => fixed(row, 4)).join(' | '));
    expect(printed).toContain(
      '0.3420, -0.8089, 0.4783 | 0.3647, -0.3548, -0.8609 | 0.8660, 0.4689, 0.1736', // Eq 11
    );
    expect(printed).toContain(
      '0.3420, 0.3022, -0.8898 | 0.3647, 0.8300, 0.4221 | 0.8660, -0.4689, 0.1736', // Eq 12
    );
    const eulerOf = (m: Mat3): string => {
      // [γ, β, α]: about z, then y, then x, global axes; the article lists α, β, γ.
      const [g, b, a] = matrixToEuler(m, 'ZYX', 'extrinsic').solutions[0]!;
      return fixed([a / DEG, b / DEG, g / DEG], 1);
    };
    const all = found.map(eulerOf);
    expect(all).toContain('78.6, 28.6, 67.1'); // Eq 11
    expect(all).toContain('-67.6, -62.8, -41.5'); // Eq 12
    for (const m of found) {
      expect(m[0][0]).toBeCloseTo(Math.cos(70 * DEG), 14);
      expect(m[2][0]).toBeCloseTo(Math.cos(30 * DEG), 14);
      expect(m[2][2]).toBeCloseTo(Math.cos(80 * DEG), 14);
    }
  });

  it.each(ALL)('%s %s: every returned solution rebuilds the matrix', (order, frame) => {
    fc.assert(
      fc.property(angles3, (angles) => {
        const m = eulerToMatrix(angles, order, frame);
        const { solutions, gimbalLock } = matrixToEuler(m, order, frame);
        expect(solutions.length).toBeGreaterThanOrEqual(1);
        for (const s of solutions) {
          for (const a of s) {
            expect(a).toBeGreaterThan(-Math.PI);
            expect(a).toBeLessThanOrEqual(Math.PI);
          }
          expectMatClose(eulerToMatrix(s, order, frame), m, gimbalLock ? 1e-6 : 1e-9);
        }
        if (!gimbalLock) {
          expect(solutions).toHaveLength(2);
          // The input angles are one of the two solutions (unless within 1e-9 of lock).
          const hit = solutions.some((s) =>
            s.every((a, i) => Math.abs(wrapAngle(a - angles[i]!)) < 1e-6),
          );
          if (gimbalLockMeasure(angles, order, frame) > 1e-4) expect(hit).toBe(true);
        }
      }),
      { numRuns: 300 },
    );
  });

  it.each(ALL)('%s %s: exact gimbal lock gives one solution with third angle 0', (order, frame) => {
    const middle = isProperEuler(order) ? Math.PI : Math.PI / 2;
    for (const b of [middle, -middle, isProperEuler(order) ? 0 : -Math.PI / 2]) {
      const angles: Vec3 = [0.7, b, -0.4];
      const m = eulerToMatrix(angles, order, frame);
      const { solutions, gimbalLock } = matrixToEuler(m, order, frame);
      expect(gimbalLock).toBe(true);
      expect(solutions).toHaveLength(1);
      expect(solutions[0]![2]).toBe(0);
      expectMatClose(eulerToMatrix(solutions[0]!, order, frame), m, 1e-12);
    }
  });

  it('inside the lock band the middle angle keeps its sign', () => {
    // Found by a property test of the store (seed -1807520974): XZX with β = −5e-10 rad and the
    // other angles 0 came back with β = +5e-10, off by 1e-9. With the sign kept the only error left
    // is the one the contract allows: a two-angle triple (third angle 0) cannot hold the last
    // O(|cos β|·|c|) or O(|sin β|·|c|) of the third angle.
    for (const [order, frame] of ALL) {
      const lock = isProperEuler(order) ? 0 : Math.PI / 2;
      for (const small of [-5e-10, 5e-10, -3e-8, 3e-8]) {
        const exact = eulerToMatrix([0.4, lock + small, 0], order, frame);
        const one = matrixToEuler(exact, order, frame);
        expect(one.gimbalLock).toBe(true);
        expectMatClose(eulerToMatrix(one.solutions[0]!, order, frame), exact, 1e-15);
        const general = eulerToMatrix([0.4, lock + small, -0.3], order, frame);
        const two = matrixToEuler(general, order, frame);
        expectMatClose(
          eulerToMatrix(two.solutions[0]!, order, frame),
          general,
          2 * Math.abs(small),
        );
      }
    }
  });

  it('agrees with three.js Euler.setFromRotationMatrix on the first solution', () => {
    fc.assert(
      fc.property(
        angles3,
        fc.constantFrom<EulerOrder>('XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'),
        (angles, order) => {
          const m = eulerToMatrix(angles, order, 'intrinsic');
          const { solutions, gimbalLock } = matrixToEuler(m, order, 'intrinsic');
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
          const e = new Euler().setFromRotationMatrix(m4, order as 'XYZ');
          if (!gimbalLock && Math.abs(Math.cos(solutions[0]![1])) > 1e-3) {
            // Same angles modulo 2π (three.js may give −π where our range (−π, π] gives π).
            const theirs = fromThree(e, order);
            expectClose(
              solutions[0]!.map((a, i) => wrapAngle(a - theirs[i]!)),
              [0, 0, 0],
              1e-9,
            );
          }
        },
      ),
    );
  });

  it('rejects a matrix that is not a rotation', () => {
    const reflection: Mat3 = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
    ];
    expect(() => matrixToEuler(reflection, 'XYZ', 'extrinsic')).toThrow(RangeError);
    expect(() => matrixToEuler(reflection, 'XYZ', 'extrinsic')).toThrow(/m must be a rotation/);
  });
});

describe('quatFromEuler', () => {
  it.each(ALL)('%s %s: the quaternion has the same matrix', (order, frame) => {
    fc.assert(
      fc.property(angles3, (angles) => {
        expectMatClose(
          quatToMatrix(quatFromEuler(angles, order, frame)),
          eulerToMatrix(angles, order, frame),
          1e-14,
        );
      }),
      { numRuns: 50 },
    );
  });

  it('agrees with three.js Quaternion.setFromEuler', () => {
    fc.assert(
      fc.property(
        angles3,
        fc.constantFrom<EulerOrder>('XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'),
        (angles, order) => {
          const t = new Quaternion().setFromEuler(threeEuler(angles, order));
          expectClose(quatFromEuler(angles, order, 'intrinsic'), [t.w, t.x, t.y, t.z], 1e-14);
        },
      ),
    );
  });
});

describe('gimbal axes and the lock measure', () => {
  it('lists the rings as the contract says', () => {
    const a: Vec3 = [0.3, 0.5, 0.7];
    const [r1, r2, r3] = eulerFactors(a, 'ZYX');
    const ex = gimbalAxes(a, 'ZYX', 'extrinsic');
    expectClose(ex[0], transform(multiply(r3, r2), [0, 0, 1]), 1e-15);
    expectClose(ex[1], transform(r3, [0, 1, 0]), 1e-15);
    expectClose(ex[2], [1, 0, 0], 0);
    const inn = gimbalAxes(a, 'ZYX', 'intrinsic');
    expectClose(inn[0], [0, 0, 1], 0);
    expectClose(inn[1], transform(r1, [0, 1, 0]), 1e-15);
    expectClose(inn[2], transform(multiply(r1, r2), [1, 0, 0]), 1e-15);
  });

  it.each(ALL)(
    '%s %s: 1 at the identity, 0 at lock, |cos β| or |sin β| between',
    (order, frame) => {
      const proper = isProperEuler(order);
      expect(gimbalLockMeasure([0.2, proper ? Math.PI / 2 : 0, -0.9], order, frame)).toBeCloseTo(
        1,
        14,
      );
      expect(gimbalLockMeasure([0.2, proper ? 0 : Math.PI / 2, -0.9], order, frame)).toBeCloseTo(
        0,
        14,
      );
      fc.assert(
        fc.property(angles3, (angles: Vec3) => {
          const expected = proper ? Math.abs(Math.sin(angles[1])) : Math.abs(Math.cos(angles[1]));
          expect(gimbalLockMeasure(angles, order, frame)).toBeCloseTo(expected, 12);
        }),
        { numRuns: 50 },
      );
    },
  );

  it('at lock two ring axes are parallel (§3.2.2)', () => {
    const [a, , c] = gimbalAxes([0.5, Math.PI / 2, 0.8], 'ZYX', 'intrinsic');
    const cross = Math.hypot(
      a[1] * c[2] - a[2] * c[1],
      a[2] * c[0] - a[0] * c[2],
      a[0] * c[1] - a[1] * c[0],
    );
    expect(cross).toBeLessThan(1e-15);
  });
});

describe('wrapAngle', () => {
  it('maps into (−π, π]', () => {
    expect(wrapAngle(Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
    expect(wrapAngle(3 * Math.PI)).toBeCloseTo(Math.PI, 14);
    expect(Object.is(wrapAngle(-0), 0)).toBe(true);
    expect(wrapAngle(2 * Math.PI + 0.5)).toBeCloseTo(0.5, 14);
  });
});

describe('frames are distinct', () => {
  it.each(EULER_ORDERS)(
    '%s: extrinsic and intrinsic differ for generic angles',
    (order: EulerOrder) => {
      const f: EulerFrame[] = ['extrinsic', 'intrinsic'];
      const [e, i] = f.map((fr) => eulerToMatrix([0.3, 0.4, 0.5], order, fr));
      const diff = Math.max(...e!.flat().map((x, n) => Math.abs(x - i!.flat()[n]!)));
      expect(diff).toBeGreaterThan(1e-3);
    },
  );
});

describe('matrixToEuler near the lock band (issue 16)', () => {
  it('every solution rebuilds m to about 1e-15 where |cos β| (|sin β|) is 1e-7 to 1e-6', () => {
    let worst = 0;
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_ORDERS),
        fc.constantFrom(...EULER_FRAMES),
        fc.double({ min: -3.1, max: 3.1, noNaN: true }),
        fc.double({ min: -3.1, max: 3.1, noNaN: true }),
        fc.double({ min: 1.2e-7, max: 1e-6, noNaN: true }),
        fc.boolean(),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        (order, frame, a, c, delta, other, p, q) => {
          const proper = order[0] === order[2];
          const b = proper
            ? other
              ? Math.PI - delta
              : delta
            : (other ? -1 : 1) * (Math.PI / 2 - delta);
          // A matrix as real data arrives: rounding of a few ulps in every entry, so that its
          // small entries are not the products the angles would give.
          const exact = eulerToMatrix([a, b, c], order, frame);
          const m = exact.map((row, r) =>
            row.map((x, k) => x + 2e-16 * Math.sin(7 * r + 3 * k + 13 * p + 5 * q)),
          ) as unknown as Mat3;
          const { solutions, gimbalLock } = matrixToEuler(m, order, frame);
          expect(gimbalLock).toBe(false);
          for (const s of solutions) {
            const back = eulerToMatrix(s, order, frame);
            for (let r = 0; r < 3; r++)
              for (let k = 0; k < 3; k++)
                worst = Math.max(worst, Math.abs(back[r]![k]! - m[r]![k]!));
          }
        },
      ),
      { seed: 20261216, numRuns: 2000 },
    );
    expect(worst).toBeLessThan(2e-15);
  });
});

import { expect } from 'vitest';
import fc from 'fast-check';
import type { Mat3, Quat, Vec3 } from '../../src/core';

export const DEG = Math.PI / 180;

/** |actual − expected| ≤ tol for every component. */
export function expectClose(
  actual: readonly number[] | number,
  expected: readonly number[] | number,
  tol = 1e-12,
): void {
  const a = typeof actual === 'number' ? [actual] : actual;
  const e = typeof expected === 'number' ? [expected] : expected;
  expect(a.length).toBe(e.length);
  a.forEach((x, i) => {
    const diff = Math.abs(x - e[i]!);
    if (!(diff <= tol)) {
      throw new Error(
        `component ${i}: ${x} differs from ${e[i]} by ${diff} (> ${tol})\nactual ${JSON.stringify(a)}\nexpected ${JSON.stringify(e)}`,
      );
    }
  });
}

export function expectMatClose(actual: Mat3, expected: Mat3, tol = 1e-12): void {
  expectClose(actual.flat(), expected.flat(), tol);
}

/** Same rotation: q and −q are equal as rotations. */
export function expectSameRotationQuat(actual: Quat, expected: Quat, tol = 1e-12): void {
  const d = actual.reduce((s, x, i) => s + x * expected[i]!, 0);
  const sign = d < 0 ? -1 : 1;
  expectClose(
    actual.map((x) => x * sign),
    expected,
    tol,
  );
}

/** Round to the printed number of decimals and compare as strings of the article. */
export function fixed(v: readonly number[] | number, digits: number): string {
  return (typeof v === 'number' ? [v] : v).map((x) => x.toFixed(digits)).join(', ');
}

// --- fast-check arbitraries ---------------------------------------------------------------

export const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
export const anyAngle = fc.double({ min: -20, max: 20, noNaN: true });
export const angles3: fc.Arbitrary<Vec3> = fc.tuple(angle, angle, angle);
export const unitVec: fc.Arbitrary<Vec3> = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3)
  .map(([x, y, z]) => {
    const n = Math.hypot(x, y, z);
    return [x / n, y / n, z / n] as Vec3;
  });
export const unitQuat: fc.Arbitrary<Quat> = fc
  .tuple(
    ...([0, 1, 2, 3].map(() => fc.double({ min: -1, max: 1, noNaN: true })) as [
      fc.Arbitrary<number>,
      fc.Arbitrary<number>,
      fc.Arbitrary<number>,
      fc.Arbitrary<number>,
    ]),
  )
  .filter((q) => Math.hypot(...q) > 1e-3)
  .map((q) => {
    const n = Math.hypot(...q);
    return q.map((x) => x / n) as unknown as Quat;
  });

/**
 * Exactness at the edges (issue 16): no NaN or Infinity from finite input where the true answer
 * is finite, and Airy's inverse on folded maps finding the smallest root even within a hair of
 * the fold's local maximum.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  airyInverse,
  airyRadius,
  airyRadiusDerivative,
  cross,
  quatFromAxisAngle,
  quatRotate,
} from '../../src/core';

const DEG = Math.PI / 180;

describe('no overflow on the way to a finite answer', () => {
  it('cross of vectors near the top of the range', () => {
    expect(cross([0, 1e308, 1e308], [0, 2, 2])).toEqual([0, 0, 0]);
    const small = cross([1e308, 0, 0], [0, 1e-10, 0]);
    expect(small[2] / 1e298).toBeCloseTo(1, 14);
    const r = cross([1.5e308, 1e308, 0], [0.5, 1.2, 0]);
    expect(Number.isFinite(r[2])).toBe(true);
    expect(r[2] / 1e308).toBeCloseTo(1.5 * 1.2 - 0.5, 14);
  });

  it('quatRotate keeps the length of any finite vector, even of size 1e308', () => {
    const q = quatFromAxisAngle([0, 0, 1], 90 * DEG);
    const r = quatRotate(q, [1e308, 1e308, 0]);
    expect(r[0] / 1e308).toBeCloseTo(-1, 14);
    expect(r[1] / 1e308).toBeCloseTo(1, 14);
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: 0.1, max: 1, noNaN: true }),
        ),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
        ),
        (axis, angle, v) => {
          const scale = 1.7e308;
          const small = quatRotate(quatFromAxisAngle(axis, angle), v);
          const big = quatRotate(quatFromAxisAngle(axis, angle), [
            v[0] * scale,
            v[1] * scale,
            v[2] * scale,
          ]);
          for (let i = 0; i < 3; i++) {
            expect(Number.isFinite(big[i]!)).toBe(true);
            expect(big[i]! / scale).toBeCloseTo(small[i]!, 13);
          }
        },
      ),
      { seed: 20261216, numRuns: 300 },
    );
  });
});

describe('airyInverse on folded maps (balance radius above 166.47°)', () => {
  /** The fold's first local maximum, found independently by dense sampling of r. */
  const peakOf = (beta: number): number => {
    let best = 0;
    let value = -Infinity;
    for (let k = 1; k < 200000; k++) {
      const t = (Math.PI * k) / 200000;
      const r = airyRadius(t, beta);
      if (r < value) break; // past the first maximum
      value = r;
      best = t;
    }
    return best;
  };

  for (const b of [167, 170, 175, 179]) {
    it(`β = ${b}°: r within 1e-6 (and 1e-9) below the local maximum gives the root below it`, () => {
      const beta = b * DEG;
      const peak = peakOf(beta);
      expect(airyRadiusDerivative(peak * 0.5, beta)).toBeGreaterThan(0);
      const rMax = airyRadius(peak, beta);
      for (const below of [1e-6, 1e-9, 1e-3]) {
        const target = rMax - below;
        const theta = airyInverse(target, beta);
        expect(theta).toBeLessThan(peak + 1e-4);
        expect(airyRadius(theta, beta)).toBeCloseTo(target, 12);
        // The smallest: r stays below target on the way up.
        for (let k = 1; k < 400; k++)
          expect(airyRadius((theta * k) / 400, beta)).toBeLessThan(target + 1e-12);
      }
    });
  }

  it('above the maximum the root lies beyond the fold, and on an unfolded map nothing changes', () => {
    const beta = 170 * DEG;
    const peak = peakOf(beta);
    const rMax = airyRadius(peak, beta);
    const theta = airyInverse(rMax * 1.5, beta);
    expect(theta).toBeGreaterThan(peak);
    expect(airyRadius(theta, beta)).toBeCloseTo(rMax * 1.5, 10);
    for (const r of [0.1, 1, 3, 10])
      expect(airyRadius(airyInverse(r, 60 * DEG), 60 * DEG)).toBeCloseTo(r, 12);
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { geoAiryRaw } from 'd3-geo-projection';
import {
  airyErrors,
  airyInverse,
  airyMisrepresentation,
  airyRadius,
  airyRadiusDerivative,
  projectAiry,
} from '../../src/core';
import { DEG, expectClose } from './helpers';

const sinPi = (a: number) => (t: number) => a * Math.sin(Math.PI * t);
const sin4 = (a: number) => (t: number) => a * Math.sin(4 * t);

describe("airyRadius (Eq 26 and Airy's general form)", () => {
  it('W12: r(1) = 1.0244, and r = 1 at θ = 0.9774', () => {
    expect(airyRadius(1).toFixed(4)).toBe('1.0244');
    expect(airyInverse(1).toFixed(4)).toBe('0.9774');
    expect(airyRadius(airyInverse(1))).toBeCloseTo(1, 15);
  });

  it('is Eq 26 as printed, in both of its forms', () => {
    for (const t of [0.1, 0.5, 1, 2, (3 * Math.PI) / 4, 3]) {
      const h = t / 2;
      const printed = Math.tan(h) - (2 * Math.log(Math.cos(h))) / Math.tan(h);
      const other = Math.tan(h) + (2 / Math.tan(h)) * Math.log(1 / Math.cos(h));
      expect(airyRadius(t)).toBeCloseTo(printed, 13);
      expect(airyRadius(t)).toBeCloseTo(other, 13);
    }
  });

  it('note 8: unit scale at the centre, r = θ + θ³/48 + θ⁵/320 + …, to full precision for tiny θ', () => {
    for (const t of [1e-300, 1e-100, 1e-12, 1e-8, 1e-5, 9.99e-5, 1.001e-4, 1e-3, 1e-2]) {
      const series = t + t ** 3 / 48 + t ** 5 / 320 + (17 * t ** 7) / 64512;
      expect(Math.abs(airyRadius(t) - series) / series).toBeLessThan(4e-16);
    }
    expect(airyRadius(0)).toBe(0);
    expect(airyRadiusDerivative(0)).toBe(1);
    // r runs ahead of θ everywhere away from the centre: no "discrepancy in scale".
    for (const t of [0.2, 0.5, 1, 2]) expect(airyRadius(t)).toBeGreaterThan(t);
  });

  it('stays finite and increasing up to θ near π', () => {
    for (const gap of [1e-3, 1e-6, 1e-10, 1e-14]) {
      const theta = Math.PI - gap;
      const eps = Math.PI - theta + 1.2246467991473532e-16; // the true π − θ of this double
      const r = airyRadius(theta);
      expect(Number.isFinite(r)).toBe(true);
      // Eq 26 written in ε = π − θ, where nothing cancels: cot(ε/2) − 2 ln sin(ε/2)·tan(ε/2).
      const expected = 1 / Math.tan(eps / 2) - 2 * Math.log(Math.sin(eps / 2)) * Math.tan(eps / 2);
      expect(Math.abs(r - expected) / expected).toBeLessThan(1e-14);
    }
    let last = 0;
    for (let k = 1; k < 1000; k++) {
      const v = airyRadius((Math.PI * k) / 1000);
      expect(v).toBeGreaterThan(last);
      last = v;
    }
  });

  it('matches d3-geo-projection geoAiryRaw(β) for every balance radius in (0, π)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true }),
        fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true }),
        (beta, theta) => {
          const d3 = geoAiryRaw(beta)(theta, 0)[0];
          expect(Math.abs(airyRadius(theta, beta) - d3)).toBeLessThan(1e-11 * Math.max(1, d3));
        },
      ),
      { numRuns: 500 },
    );
  });

  it('Eq 26 is the limit β → 0 of the general form', () => {
    for (const t of [0.3, 1, 2.5]) {
      expect(airyRadius(t, 1e-6)).toBeCloseTo(airyRadius(t), 11);
      expect(airyRadius(t, 1e-3)).toBeCloseTo(airyRadius(t), 6);
    }
  });

  it('the derivative matches a finite difference', () => {
    for (const beta of [0, 0.5, 1.5, 2.8]) {
      for (const t of [1e-5, 0.01, 0.7, 1.9, 3]) {
        const h = 1e-6;
        const fd = (airyRadius(t + h, beta) - airyRadius(t - h, beta)) / (2 * h);
        expect(airyRadiusDerivative(t, beta)).toBeCloseTo(fd, 6);
      }
    }
  });
});

describe('airyInverse', () => {
  it('inverts r(θ) to the last bits for every r ≥ 0', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: Math.PI - 1e-6, noNaN: true }),
        fc.double({ min: 0, max: 2.9, noNaN: true }),
        (t, beta) => {
          const r = airyRadius(t, beta);
          expect(airyInverse(r, beta)).toBeCloseTo(t, 9);
        },
      ),
      { numRuns: 300 },
    );
    expect(airyInverse(0)).toBe(0);
    expect(airyInverse(1e300)).toBeLessThan(Math.PI);
    expect(airyInverse(1e300)).toBeGreaterThan(Math.PI - 1e-15);
  });

  it('finds the smallest root where the map folds (balance radius above ~166.5°)', () => {
    const beta = 175 * DEG;
    // r(θ) rises, falls, then rises again: find a value taken three times.
    const samples = Array.from({ length: 2000 }, (_, k) => (Math.PI * (k + 0.5)) / 2000);
    const rs = samples.map((t) => airyRadius(t, beta));
    const peak = rs.findIndex((r, k) => k > 0 && r < rs[k - 1]!);
    expect(peak).toBeGreaterThan(0); // it does fold
    const target = rs[peak - 1]! * 0.999;
    const t = airyInverse(target, beta);
    expect(airyRadius(t, beta)).toBeCloseTo(target, 9);
    expect(t).toBeLessThan(samples[peak - 1]!);
  });

  it('the fold’s edge: r at the largest double value the fold reaches gives the near root (β = 179°)', () => {
    const beta = 179 * DEG;
    // The fold's top, found here by golden-section search on r itself, then the largest value
    // r takes on 20,001 doubles about it.
    let [a, b] = [2, 3.1];
    const g = (Math.sqrt(5) - 1) / 2;
    for (let i = 0; i < 200; i++) {
      const x1 = b - g * (b - a);
      const x2 = a + g * (b - a);
      if (airyRadius(x1, beta) > airyRadius(x2, beta)) b = x2;
      else a = x1;
    }
    const top = (a + b) / 2;
    expect(airyRadius(top + 0.05, beta)).toBeLessThan(airyRadius(top, beta)); // it folds
    let rmax = -Infinity;
    for (let k = -10000; k <= 10000; k++) rmax = Math.max(rmax, airyRadius(top + k * 1e-10, beta));
    const t = airyInverse(rmax, beta);
    expect(t).toBeLessThan(top + 1e-5);
    expect(Math.abs(airyRadius(t, beta) - rmax)).toBeLessThan(1e-12 * rmax);
    // Just past the top, the far root (the map rises again beyond the fold).
    expect(airyInverse(rmax * (1 + 1e-9), beta)).toBeGreaterThan(top + 0.05);
  });
});

describe('projectAiry', () => {
  it('maps by angle from the line of sight and azimuth', () => {
    const [u, v] = projectAiry([3, 4, 0])!; // 90° off the line of sight
    expect(Math.hypot(u, v)).toBeCloseTo(airyRadius(Math.PI / 2), 14);
    expect(v / u).toBeCloseTo(4 / 3, 14);
    expect(projectAiry([0, 0, 5])).toEqual([0, 0]);
    expect(projectAiry([0, 0, 0])).toBeNull();
    expect(projectAiry([0, 0, -2])).toBeNull();
    const behind = projectAiry([1, 0, -1])!; // 135°
    expect(behind[0]).toBeCloseTo(airyRadius((3 * Math.PI) / 4), 14);
  });

  it('is radial: the same image along each ray, and linear perspective agrees near the centre', () => {
    expectClose(projectAiry([1, 2, 10])!, projectAiry([2, 4, 20])!, 1e-15);
    const [u] = projectAiry([1e-4, 0, 1])!;
    expect(u).toBeCloseTo(1e-4, 12);
  });
});

describe('airyMisrepresentation (Eq 23–24, Table 2)', () => {
  it('W13: the h = 0 row', () => {
    expect(airyMisrepresentation(1).toFixed(6)).toBe('0.007260');
    expect(airyMisrepresentation(Math.PI / 2).toFixed(5)).toBe('0.13325');
    expect(airyMisrepresentation((3 * Math.PI) / 4).toFixed(4)).toBe('3.0601');
  });

  it('W13: the perturbed rows', () => {
    const at = (tm: number, h: (t: number) => number) =>
      airyMisrepresentation(tm, { perturbation: h });
    expect(at(1, sinPi(-0.005)).toFixed(6)).toBe('0.007347');
    expect(at(1, sinPi(0.01)).toFixed(6)).toBe('0.007608');
    expect(at(Math.PI / 2, sin4(-0.002)).toFixed(5)).toBe('0.13329');
    expect(at(Math.PI / 2, sin4(0.005)).toFixed(5)).toBe('0.13349');
    expect(at((3 * Math.PI) / 4, sin4(-0.01)).toFixed(4)).toBe('3.0617');
    expect(at((3 * Math.PI) / 4, sin4(0.01)).toFixed(4)).toBe('3.0617');
  });

  it('note 7: balancing over the whole map (β = θmax) is 2.8, 3.4 and 6.9 times better', () => {
    const rows = [
      [1, '0.002604', '2.8'],
      [Math.PI / 2, '0.03909', '3.4'],
      [(3 * Math.PI) / 4, '0.4407', '6.9'],
    ] as const;
    for (const [tm, value, ratio] of rows) {
      const balanced = airyMisrepresentation(tm, { balanceRadius: tm });
      expect(balanced.toPrecision(4)).toBe(value);
      expect((airyMisrepresentation(tm) / balanced).toFixed(1)).toBe(ratio);
    }
  });

  it('Eq 26 is a minimum against every perturbation that vanishes at both ends', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(1, Math.PI / 2, (3 * Math.PI) / 4, 0.3, 2.8),
        fc.double({ min: -0.05, max: 0.05, noNaN: true }),
        fc.integer({ min: 1, max: 6 }),
        (tm, a, n) => {
          const base = airyMisrepresentation(tm);
          const h = (t: number) => a * Math.sin((n * Math.PI * t) / tm);
          expect(airyMisrepresentation(tm, { perturbation: h })).toBeGreaterThanOrEqual(
            base * (1 - 1e-10),
          );
        },
      ),
      { numRuns: 60 },
    );
  });

  it('but with the edge free, a perturbation improves Eq 26, and cannot improve β = θmax', () => {
    const tm = Math.PI / 2;
    const free = (a: number) => (t: number) => a * Math.sin((Math.PI * t) / (2 * tm)); // h(θmax) ≠ 0
    expect(airyMisrepresentation(tm, { perturbation: free(-0.05) })).toBeLessThan(
      airyMisrepresentation(tm),
    );
    const best = airyMisrepresentation(tm, { balanceRadius: tm });
    for (const a of [-0.05, -0.01, 0.01, 0.05]) {
      expect(
        airyMisrepresentation(tm, { balanceRadius: tm, perturbation: free(a) }),
      ).toBeGreaterThan(best);
    }
  });

  it('Q is the sum of the squared scale errors, and (ε_A² + ε_D²)/2 (Eq 22)', () => {
    const e = airyErrors(1.2);
    expect(e.q).toBeCloseTo(e.radial ** 2 + e.azimuthal ** 2, 15);
    expect(e.q).toBeCloseTo((e.area ** 2 + e.shape ** 2) / 2, 15);
    expect(e.radial).toBeCloseTo(airyRadiusDerivative(1.2) - 1, 15);
    expect(e.azimuthal).toBeCloseTo(airyRadius(1.2) / Math.sin(1.2) - 1, 15);
  });

  it('rejects a perturbation that does not vanish at 0, or returns non-numbers', () => {
    expect(() => airyMisrepresentation(1, { perturbation: () => 0.01 })).toThrow(/vanish at θ = 0/);
    expect(() => airyMisrepresentation(1, { perturbation: (t) => (t > 0.5 ? NaN : 0) })).toThrow(
      RangeError,
    );
  });
});

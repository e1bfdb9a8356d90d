import { describe, expect, it } from 'vitest';
import { gaussKronrod15, integrate } from '../../src/core/quadrature';

describe('Gauss–Kronrod quadrature', () => {
  it('the Kronrod rule integrates polynomials up to degree 22 exactly, its Gauss rule to 13', () => {
    for (let n = 0; n <= 22; n++) {
      const [k, err] = gaussKronrod15((x) => x ** n, 0, 1);
      expect(k).toBeCloseTo(1 / (n + 1), 14);
      if (n <= 13) expect(err).toBeLessThan(1e-14);
    }
    // Degree 14 is past the Gauss rule: the error estimate sees it.
    expect(gaussKronrod15((x) => x ** 14, 0, 1)[1]).toBeGreaterThan(1e-10);
  });

  it('adapts to integrands that are hard for one rule', () => {
    expect(integrate(Math.sin, 0, Math.PI)).toBeCloseTo(2, 14);
    expect(integrate((x) => Math.sqrt(x), 0, 1)).toBeCloseTo(2 / 3, 10);
    expect(integrate((x) => 1 / (1e-4 + x * x), -1, 1)).toBeCloseTo(2 * 100 * Math.atan(100), 8);
  });
});

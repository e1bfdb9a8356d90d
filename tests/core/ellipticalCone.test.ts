/**
 * Appendix 1 (W15): the elliptical cone of rays from the eye to a flat ellipse. A1.2 and A1.3
 * give the axis and semi-angle of the cone in the vertical plane: the axis ± the semi-angle are
 * exactly the rays to the nearest and farthest points; for a circle tan α is §2.2's a at d = 1.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { circleImage, ellipticalCone } from '../../src/core';

describe('ellipticalCone', () => {
  it('A1.2 ± A1.3 reach the rays to the farthest and nearest points', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        fc.double({ min: -10, max: 10, noNaN: true }),
        fc.double({ min: 1.01, max: 20, noNaN: true }),
        (a, b, y0, zScale) => {
          const z0 = b * zScale;
          const c = ellipticalCone(a, b, y0, z0);
          expect(Math.atan(c.tanAxis) - Math.atan(c.tanSemi)).toBeCloseTo(c.beta1, 10);
          expect(Math.atan(c.tanAxis) + Math.atan(c.tanSemi)).toBeCloseTo(c.beta2, 10);
          expect(Math.tan(c.beta1)).toBeCloseTo(y0 / (z0 + b), 10);
          expect(c.tanAlpha).toBeCloseTo(a / Math.sqrt(z0 * z0 - b * b), 10);
        },
      ),
    );
  });

  it('for a circle, tan α is the semi-axis a of §2.2 (d = 1), and the axis is not the centre E', () => {
    const c = ellipticalCone(1, 1, 2, 4);
    const e = circleImage(1, 2, 4, 1);
    expect(c.tanAlpha).toBeCloseTo(e.a, 14);
    expect(c.tanAlpha).toBeCloseTo(1 / Math.sqrt(15), 14);
    // The cone's axis points between the rays, but not at the ellipse's centre E (v = c).
    expect(c.tanAxis).not.toBeCloseTo(e.c, 3);
    expect(Math.tan(c.beta2)).toBeCloseTo(2 / 3, 14);
  });

  it('refuses what has no cone', () => {
    expect(() => ellipticalCone(1, 1, 2, 0.5)).toThrow(RangeError);
    expect(() => ellipticalCone(0, 1, 2, 4)).toThrow(RangeError);
    expect(() => ellipticalCone(1, 1, Number.NaN, 4)).toThrow(RangeError);
  });
});

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { spherical } from '../../src/state';
import { poleAngles } from '../../src/panels/compose/poleDrag';

describe('poleAngles: a point of the sphere back to the pole’s (θ, φ)', () => {
  it('inverts spherical() to the hundredth of a degree (φ in (−180°, 180°])', () => {
    expect(poleAngles([0, 0, 1])).toEqual([0, 0]);
    expect(poleAngles([0, 1, 0])).toEqual([90, 90]);
    expect(poleAngles(spherical(30, 60))).toEqual([30, 60]);
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 179.5, noNaN: true }),
        fc.double({ min: -179.5, max: 180, noNaN: true }),
        (theta, phi) => {
          const [t, p] = poleAngles(spherical(theta, phi));
          expect(Math.abs(t - theta)).toBeLessThanOrEqual(0.005 + 1e-9);
          expect(Math.abs(p - phi)).toBeLessThanOrEqual(0.005 + 1e-9);
        },
      ),
    );
  });

  it('keeps a point pushed slightly off the sphere by rounding in range', () => {
    expect(poleAngles([0, 0, 1 + 1e-12])).toEqual([0, 0]);
    expect(poleAngles([0, 0, -1 - 1e-12])).toEqual([180, 0]);
  });
});

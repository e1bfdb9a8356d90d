/**
 * The picture sphere's family of azimuthal maps (§1, §4): their radii against d3-geo's and
 * d3-geo-projection's raw projections, Airy's measure of each against closed forms and against
 * the numbers of note 12, and every RangeError of the contract.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  geoAzimuthalEqualAreaRaw,
  geoAzimuthalEquidistantRaw,
  geoGnomonicRaw,
  geoOrthographicRaw,
  geoStereographicRaw,
} from 'd3-geo';
import { geoAiryRaw } from 'd3-geo-projection';
import type { AzimuthalProjection } from '../../src/core';
import {
  AZIMUTHAL_PROJECTIONS,
  airyMisrepresentation,
  projectionMisrepresentation,
  projectionRadius,
} from '../../src/core';

/** The radius d3 draws a direction θ from the centre at (along λ, φ = 0), at unit scale. */
const d3Radius: Record<Exclude<AzimuthalProjection, 'airy'>, (theta: number) => number> = {
  linear: (t) => geoGnomonicRaw(t, 0)[0],
  // d3's stereographic is tan(θ/2), half of ours at the same (unit) scale at the centre.
  stereographic: (t) => 2 * geoStereographicRaw(t, 0)[0],
  equidistant: (t) => geoAzimuthalEquidistantRaw(t, 0)[0],
  'equal-area': (t) => geoAzimuthalEqualAreaRaw(t, 0)[0],
  orthographic: (t) => geoOrthographicRaw(t, 0)[0],
};
const EDGE: Record<AzimuthalProjection, number> = {
  linear: Math.PI / 2 - 0.01,
  stereographic: Math.PI - 0.01,
  equidistant: Math.PI - 0.01,
  'equal-area': Math.PI - 0.01,
  orthographic: Math.PI / 2,
  airy: Math.PI - 0.01,
};

describe('projectionRadius', () => {
  it('matches d3-geo’s raw azimuthal projections over each map’s domain', () => {
    for (const kind of Object.keys(d3Radius) as (keyof typeof d3Radius)[])
      fc.assert(
        // From 0.001: d3's equidistant goes through acos(cos θ), which loses digits nearer the centre.
        fc.property(fc.double({ min: 1e-3, max: EDGE[kind], noNaN: true }), (theta) => {
          const d3 = d3Radius[kind](theta);
          expect(Math.abs(projectionRadius(kind, theta) - d3)).toBeLessThan(
            1e-11 * Math.max(1, Math.abs(d3)),
          );
        }),
        { numRuns: 300 },
      );
  });

  it('airy is d3-geo-projection’s geoAiryRaw(β), Eq 26 at β = 0', () => {
    for (const beta of [0.2, 1, 2.5])
      for (const theta of [0.1, 1, 2, 3])
        expect(projectionRadius('airy', theta, beta)).toBeCloseTo(
          geoAiryRaw(beta)(theta, 0)[0],
          11,
        );
    expect(projectionRadius('airy', 1)).toBeCloseTo(1.0244, 4); // W12
  });

  it('every map is true to scale at the centre: r(θ)/θ → 1', () => {
    for (const kind of AZIMUTHAL_PROJECTIONS) {
      expect(projectionRadius(kind, 0)).toBe(0);
      expect(projectionRadius(kind, 1e-6) / 1e-6).toBeCloseTo(1, 10);
    }
  });

  it('refuses a direction outside the map', () => {
    expect(() => projectionRadius('linear', Math.PI / 2)).toThrow(RangeError);
    expect(() => projectionRadius('orthographic', Math.PI / 2 + 1e-9)).toThrow(RangeError);
    expect(projectionRadius('orthographic', Math.PI / 2)).toBe(1);
    expect(() => projectionRadius('stereographic', Math.PI)).toThrow(RangeError);
    expect(() => projectionRadius('airy', Math.PI)).toThrow(RangeError);
    expect(projectionRadius('equidistant', Math.PI)).toBe(Math.PI);
    expect(projectionRadius('equal-area', Math.PI)).toBe(2);
    expect(() => projectionRadius('equal-area', Math.PI + 1e-9)).toThrow(RangeError);
    for (const kind of AZIMUTHAL_PROJECTIONS) {
      expect(() => projectionRadius(kind, -1e-9)).toThrow(RangeError);
      expect(() => projectionRadius(kind, NaN)).toThrow(RangeError);
    }
    expect(() => projectionRadius('mercator' as AzimuthalProjection, 0.5)).toThrow(RangeError);
  });
});

describe('projectionMisrepresentation', () => {
  it('agrees with each map’s closed form of ∫ Q sin θ dθ', () => {
    // Orthographic: Q = 4 sin⁴(θ/2), so the integral is (8/3) sin⁶(θmax/2).
    const ortho = (m: number) => (8 / 3) * Math.sin(m / 2) ** 6;
    // Stereographic: Q = 2 tan⁴(θ/2); with w = tan²(θmax/2): 4 (w − 2 ln(1 + w) − 1/(1 + w) + 1).
    const stereo = (m: number) => {
      const w = Math.tan(m / 2) ** 2;
      return 4 * (w - 2 * Math.log1p(w) - 1 / (1 + w) + 1);
    };
    // Linear: with c = cos θmax, c⁻³/3 − 1/c − 2c + 2 ln c + 8/3.
    const linear = (m: number) => {
      const c = Math.cos(m);
      return 1 / (3 * c ** 3) - 1 / c - 2 * c + 2 * Math.log(c) + 8 / 3;
    };
    for (const m of [0.3, 0.7, 1, 1.3])
      expect(projectionMisrepresentation('linear', m)).toBeCloseTo(linear(m), 9);
    for (const m of [0.3, 1, Math.PI / 2, 2.5, 3])
      expect(projectionMisrepresentation('stereographic', m) / stereo(m)).toBeCloseTo(1, 9);
    for (const m of [0.3, 1, Math.PI / 2])
      expect(projectionMisrepresentation('orthographic', m) / ortho(m)).toBeCloseTo(1, 9);
  });

  it('gives note 12’s table: Eq 26 loses to the equidistant and equal-area maps, Airy balanced beats all', () => {
    const at = (kind: AzimuthalProjection, m: number) => projectionMisrepresentation(kind, m);
    expect(at('airy', 1)).toBeCloseTo(0.00726, 5);
    expect(at('equidistant', 1)).toBeCloseTo(0.00488, 5);
    expect(at('equal-area', 1)).toBeCloseTo(0.00492, 5);
    expect(projectionMisrepresentation('airy', 1, 1)).toBeCloseTo(0.002604, 6);
    for (const m of [1, Math.PI / 2, (3 * Math.PI) / 4]) {
      const balanced = projectionMisrepresentation('airy', m, m);
      for (const kind of AZIMUTHAL_PROJECTIONS) {
        if (kind === 'orthographic' && m > Math.PI / 2) continue;
        expect(projectionMisrepresentation(kind, m)).toBeGreaterThan(balanced);
      }
      expect(at('equidistant', m)).toBeLessThan(at('airy', m));
      expect(at('equal-area', m)).toBeLessThan(at('airy', m));
    }
  });

  it('gives every total of note 12 at θmax = 1, π/2, 3π/4', () => {
    const caps = [1, Math.PI / 2, (3 * Math.PI) / 4];
    const note12: [AzimuthalProjection, number, (number | null)[]][] = [
      ['airy', 0, [0.00726, 0.13325, 3.0601]],
      ['equidistant', 0, [0.004884, 0.08058, 1.2264]],
      ['equal-area', 0, [0.004917, 0.06929, 0.7792]],
      ['stereographic', 0, [0.02383, 0.4548, 11.359]],
      ['orthographic', 0, [0.03238, 0.3333, null]],
      ['linear', 0, [0.6173, Infinity, Infinity]],
    ];
    for (const [kind, , values] of note12)
      values.forEach((v, i) => {
        if (v === null) return;
        const got = projectionMisrepresentation(kind, caps[i]!);
        if (v === Infinity) expect(got).toBe(Infinity);
        else expect(got / v, `${kind} at ${caps[i]}`).toBeCloseTo(1, 3);
      });
    // Airy balanced over the cap (β = θmax): 0.002604, 0.03909, 0.4407.
    [0.002604, 0.03909, 0.4407].forEach((v, i) =>
      expect(projectionMisrepresentation('airy', caps[i]!, caps[i]!) / v).toBeCloseTo(1, 3),
    );
  });

  it('airy is airyMisrepresentation, and Table 2’s first row', () => {
    expect(projectionMisrepresentation('airy', 1)).toBe(airyMisrepresentation(1));
    expect(projectionMisrepresentation('airy', 2, 0.5)).toBe(
      airyMisrepresentation(2, { balanceRadius: 0.5 }),
    );
    expect(projectionMisrepresentation('airy', 1)).toBeCloseTo(0.00726, 5);
  });

  it('is Infinity where linear perspective diverges inside the cap, and refuses caps off the map', () => {
    expect(projectionMisrepresentation('linear', Math.PI / 2)).toBe(Infinity);
    expect(projectionMisrepresentation('linear', 2)).toBe(Infinity);
    expect(() => projectionMisrepresentation('orthographic', Math.PI / 2 + 1e-9)).toThrow(
      RangeError,
    );
    for (const kind of AZIMUTHAL_PROJECTIONS) {
      expect(() => projectionMisrepresentation(kind, 0)).toThrow(RangeError);
      expect(() => projectionMisrepresentation(kind, Math.PI)).toThrow(RangeError);
      expect(() => projectionMisrepresentation(kind, NaN)).toThrow(RangeError);
    }
  });

  it('grows with the cap, and is of order θmax⁶ near the centre, for every map', () => {
    for (const kind of AZIMUTHAL_PROJECTIONS) {
      let last = 0;
      for (const m of [0.1, 0.4, 0.8, 1.2, 1.5]) {
        const v = projectionMisrepresentation(kind, m);
        expect(v, `${kind} at ${m}`).toBeGreaterThan(last);
        last = v;
      }
      // Q ~ θ⁴ near the centre: halving the cap divides the integral by about 2⁶.
      const ratio =
        projectionMisrepresentation(kind, 0.02) / projectionMisrepresentation(kind, 0.01);
      expect(ratio, kind).toBeGreaterThan(60);
      expect(ratio, kind).toBeLessThan(68);
    }
  });
});

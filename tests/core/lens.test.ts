/**
 * A photo's lens: the radial model's round trip, its fold, and the plumb-line fit recovering a
 * known k₁ from straight edges bent by it — exactly without noise, within its own standard
 * deviation with noise.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec2 } from '../../src/core';
import {
  FILM_35MM_DIAGONAL,
  distortPoint,
  fitRadialDistortion,
  fovFrom35mm,
  undistortPoint,
} from '../../src/core';

/** A seeded generator (mulberry32), so that the noisy checks are the same on every run. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Normal deviates (Box–Muller). */
const gauss = (next: () => number): number =>
  Math.sqrt(-2 * Math.log(1 - next())) * Math.cos(2 * Math.PI * next());

/**
 * A chessboard's rows and columns seen straight on, as a pinhole sees them (straight), then
 * through the lens: `n` points along each edge, picture units (half the width is 1).
 */
function board(k1: number, principal: Vec2, n = 7, noise = 0, seed = 1): Vec2[][] {
  const next = random(seed);
  const edges: Vec2[][] = [];
  for (let i = 0; i < 7; i++) {
    const c = -0.75 + 0.25 * i;
    const row: Vec2[] = [];
    const column: Vec2[] = [];
    for (let j = 0; j < n; j++) {
      const t = -0.75 + (1.5 * j) / (n - 1);
      row.push([t + 0.05, c * 0.7 + 0.02 * t]);
      column.push([c + 0.03 * t, t * 0.7]);
    }
    edges.push(row, column);
  }
  return edges.map((edge) =>
    edge.map((p) => {
      const q = distortPoint(p, k1, principal);
      return [q[0] + noise * gauss(next), q[1] + noise * gauss(next)] as Vec2;
    }),
  );
}

describe('distortPoint and undistortPoint', () => {
  it('are each other’s inverse inside the fold, for barrel and pincushion lenses', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -0.4, max: 0.4, noNaN: true }),
        fc.double({ min: -1.2, max: 1.2, noNaN: true }),
        fc.double({ min: -1.2, max: 1.2, noNaN: true }),
        fc.double({ min: -0.2, max: 0.2, noNaN: true }),
        (k1, u, v, c) => {
          const principal: Vec2 = [c, -c / 2];
          const rho = Math.hypot(u - c, v + c / 2);
          // Inside the fold: the pinhole radius below 1/√(−3k1).
          if (k1 < 0 && rho >= 0.99 / Math.sqrt(-3 * k1)) return;
          const back = undistortPoint(distortPoint([u, v], k1, principal), k1, principal);
          expect(back[0]).toBeCloseTo(u, 11);
          expect(back[1]).toBeCloseTo(v, 11);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('moves a point along its ray from the principal point: barrel inwards, pincushion outwards', () => {
    expect(distortPoint([1, 0], -0.1)).toEqual([0.9, 0]);
    expect(distortPoint([0.5, 0.5], 0.2, [0.5, 0])).toEqual([0.5, 0.525]);
    const p = undistortPoint([0.9, 0], -0.1);
    expect(p[0]).toBeCloseTo(1, 14);
    expect(p[1]).toBe(0);
    expect(undistortPoint([0.3, 0.4], 0)).toEqual([0.3, 0.4]);
    expect(undistortPoint([0.2, 0.1], -0.3, [0.2, 0.1])).toEqual([0.2, 0.1]);
  });

  it('refuses an image beyond a barrel lens’s fold, and bad numbers', () => {
    // k1 = −0.25: the fold at ρu = 1/√0.75 = 1.1547, imaged at (2/3)·1.1547 = 0.7698.
    expect(() => undistortPoint([0.77, 0], -0.25)).toThrow(RangeError);
    expect(undistortPoint([0.7698, 0], -0.25)[0]).toBeLessThan(1.1548);
    expect(() => distortPoint([NaN, 0], 0.1)).toThrow(RangeError);
    expect(() => undistortPoint([0, 0], Infinity)).toThrow(RangeError);
    expect(() => distortPoint([0, 0], 0.1, [1] as unknown as Vec2)).toThrow(RangeError);
  });
});

describe('fitRadialDistortion (the plumb-line method)', () => {
  it('gives back the k1 that bent straight edges, without noise', () => {
    for (const [k1, principal] of [
      [-0.28, [0, 0]],
      [-0.05, [0.03, -0.02]],
      [0.12, [0, 0]],
      [0, [0, 0]],
    ] as [number, Vec2][]) {
      const fit = fitRadialDistortion(board(k1, principal), principal);
      expect(fit.k1).toBeCloseTo(k1, 7);
      expect(fit.rms).toBeLessThan(1e-8);
    }
  });

  it('with a shaky hand: within a few standard deviations, and the deviation is honest', () => {
    const k1 = -0.2;
    const errors: number[] = [];
    const sigmas: number[] = [];
    for (let seed = 1; seed <= 40; seed++) {
      const fit = fitRadialDistortion(board(k1, [0, 0], 9, 0.002, seed));
      errors.push(fit.k1 - k1);
      sigmas.push(fit.sigma);
      expect(Math.abs(fit.k1 - k1)).toBeLessThan(5 * fit.sigma);
      // The scatter left is the noise put in (2 per mille of the half width).
      expect(fit.rms).toBeGreaterThan(0.001);
      expect(fit.rms).toBeLessThan(0.0025);
    }
    const spread = Math.sqrt(errors.reduce((s, e) => s + e * e, 0) / errors.length);
    const typical = sigmas.reduce((s, x) => s + x, 0) / sigmas.length;
    expect(spread / typical).toBeGreaterThan(0.6);
    expect(spread / typical).toBeLessThan(1.6);
  });

  it('cannot tell k1 from edges through the principal point, and needs three points on an edge', () => {
    const spokes: Vec2[][] = [0, 1, 2].map((i) => {
      const a = (i * Math.PI) / 3;
      return [0.2, 0.5, 0.8].map((r) => [r * Math.cos(a), r * Math.sin(a)] as Vec2);
    });
    expect(fitRadialDistortion(spokes).sigma).toBe(Infinity);
    expect(() => fitRadialDistortion([])).toThrow(RangeError);
    expect(() =>
      fitRadialDistortion([
        [
          [0, 0],
          [1, 1],
        ],
      ]),
    ).toThrow(RangeError);
    expect(() =>
      fitRadialDistortion([
        [
          [0, 0],
          [NaN, 1],
          [1, 1],
        ],
      ]),
    ).toThrow(RangeError);
  });
});

describe('fovFrom35mm (EXIF FocalLengthIn35mmFilm)', () => {
  it('gives a 3:2 photo the film frame’s own view, and narrows the width of a squarer one', () => {
    // 3:2 is the film frame itself: 36 mm wide; at 36 mm, atan(1/2) either side.
    expect(fovFrom35mm(36, 3000, 2000)).toBeCloseTo(2 * Math.atan(0.5), 14);
    // 50 mm "normal" lens: 39.6° across 36 mm.
    expect((fovFrom35mm(50, 6000, 4000) * 180) / Math.PI).toBeCloseTo(39.5978, 4);
    // A 4:3 phone photo at 26 mm: 43.27 · 4/5 = 34.61 mm wide.
    const span = (FILM_35MM_DIAGONAL * 4) / 5;
    expect(fovFrom35mm(26, 4032, 3024)).toBeCloseTo(2 * Math.atan(span / 52), 14);
    // Turned upright, the same photo is narrower across.
    expect(fovFrom35mm(26, 3024, 4032)).toBeLessThan(fovFrom35mm(26, 4032, 3024));
    for (const bad of [0, -1, NaN, Infinity]) {
      expect(() => fovFrom35mm(bad, 4, 3)).toThrow(RangeError);
      expect(() => fovFrom35mm(26, bad, 3)).toThrow(RangeError);
    }
  });
});

/**
 * Every map of the picture (pictureMaps.ts): each azimuthal projector puts a direction at
 * d·r(θ) along its azimuth (r from projectionRadius, itself checked against d3-geo), the
 * equirectangular and Mercator panoramas agree with d3-geo's raw projections, Pannini keeps
 * verticals vertical, every inverse undoes its projector, and the picture's half-width is where
 * the frame's side direction lands.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { geoEquirectangularRaw, geoMercatorRaw } from 'd3-geo';
import type { PictureProjection, Vec3 } from '../../src/core';
import {
  AZIMUTHAL_PROJECTIONS,
  PICTURE_PROJECTIONS,
  inverseProjection,
  pictureHalfWidth,
  projectionLimit,
  projectionRadius,
  projector,
} from '../../src/core';

const DEG = Math.PI / 180;
const close = (a: number, b: number, rel = 1e-12): boolean =>
  Math.abs(a - b) <= rel * Math.max(1, Math.abs(a), Math.abs(b));

/** A unit direction at angle θ from the line of sight, azimuth φ. */
const at = (theta: number, phi: number): Vec3 => [
  Math.sin(theta) * Math.cos(phi),
  Math.sin(theta) * Math.sin(phi),
  Math.cos(theta),
];

describe('the azimuthal projectors', () => {
  it('put a direction at d·r(θ) along its azimuth, for every map, across its domain', () => {
    for (const kind of AZIMUTHAL_PROJECTIONS) {
      const { angle, open } = projectionLimit(kind);
      fc.assert(
        fc.property(
          fc.double({ min: 1e-6, max: open ? angle * 0.999 : angle, noNaN: true }),
          fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
          fc.double({ min: 0.2, max: 5, noNaN: true }),
          fc.double({ min: 0.1, max: 10, noNaN: true }),
          (theta, phi, d, scale) => {
            const p = at(theta, phi).map((x) => scale * x) as unknown as Vec3;
            const q = projector(kind, d)(p)!;
            const r = d * projectionRadius(kind, theta);
            expect(close(Math.hypot(q[0], q[1]), r, 1e-11), `${kind} r`).toBe(true);
            // The azimuth kept (where the radius is not vanishingly small).
            if (r > 1e-9)
              expect(Math.abs(Math.atan2(q[1], q[0]) - Math.atan2(p[1], p[0]))).toBeLessThan(1e-9);
          },
        ),
        { numRuns: 300 },
      );
    }
  });

  it('have no image beyond their edges, nor at the eye', () => {
    expect(projector('linear')(at(95 * DEG, 0))).toBeNull();
    expect(projector('orthographic')(at(91 * DEG, 0))).toBeNull();
    expect(projector('orthographic')(at(90 * DEG, 0))).toEqual([1, expect.closeTo(0, 15)]);
    expect(projector('stereographic')([0, 0, -1])).toBeNull();
    expect(projector('equidistant')([0, 0, 0])).toBeNull();
    // The point straight behind the eye is the whole rim of the equidistant disc: no one image.
    expect(projector('equidistant')([0, 0, -1])).toBeNull();
    expect(projector('equidistant')(at(Math.PI - 1e-9, 0.3))![0]).toBeCloseTo(
      Math.PI * Math.cos(0.3),
      8,
    );
    expect(() => projector('fisheye' as PictureProjection)).toThrow(RangeError);
  });
});

describe('the cylindrical panoramas', () => {
  const angles = fc.tuple(
    fc.double({ min: -Math.PI * 0.999, max: Math.PI * 0.999, noNaN: true }),
    fc.double({ min: -Math.PI / 2 + 1e-3, max: Math.PI / 2 - 1e-3, noNaN: true }),
  );
  /** The viewer-frame direction at azimuth λ (to the right of the line of sight), elevation ϕ. */
  const toward = (lambda: number, phi: number): Vec3 => [
    Math.cos(phi) * Math.sin(lambda),
    Math.sin(phi),
    Math.cos(phi) * Math.cos(lambda),
  ];

  it('equirectangular and Mercator agree with d3-geo’s raw projections', () => {
    fc.assert(
      fc.property(angles, fc.double({ min: 0.2, max: 5, noNaN: true }), ([l, f], d) => {
        const e = projector('equirectangular', d)(toward(l, f))!;
        const [ex, ey] = geoEquirectangularRaw(l, f);
        expect(close(e[0], d * ex) && close(e[1], d * ey)).toBe(true);
        const m = projector('mercator', d)(toward(l, f))!;
        const [mx, my] = geoMercatorRaw(l, f);
        expect(close(m[0], d * mx, 1e-11) && close(m[1], d * my, 1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it('Pannini: S = 2/(1 + cos λ), u = S sin λ, v = S tan ϕ; verticals stay vertical', () => {
    fc.assert(
      fc.property(angles, ([l, f]) => {
        const q = projector('pannini')(toward(l, f))!;
        const s = 2 / (1 + Math.cos(l));
        expect(close(q[0], s * Math.sin(l), 1e-11)).toBe(true);
        expect(close(q[1], s * Math.tan(f), 1e-10)).toBe(true);
        // Every point of a vertical line of the scene (one λ) has the same u.
        const other = projector('pannini')(toward(l, f / 2))!;
        expect(close(other[0], q[0], 1e-11)).toBe(true);
      }),
      { numRuns: 300 },
    );
    expect(projector('pannini')(toward(Math.PI, 0))).toBeNull();
    expect(projector('mercator')([0, 1, 0])).toBeNull();
  });
});

describe('every map', () => {
  it('is undone by its inverse: the direction shown at a point’s image is the point’s direction', () => {
    for (const kind of PICTURE_PROJECTIONS) {
      const { angle, open } = projectionLimit(kind);
      fc.assert(
        fc.property(
          // Short of the rim: at it, equal-area's and orthographic's r stops growing (dr/dθ = 0),
          // and a direction is known from r only to √ε.
          fc.double({ min: 0, max: (open ? 0.99 : 1 - 1e-6) * angle, noNaN: true }),
          fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
          fc.double({ min: 0.3, max: 3, noNaN: true }),
          fc.double({ min: 0, max: 120 * DEG, noNaN: true }),
          (theta, phi, d, beta) => {
            // Panoramas: away from the poles, where Mercator and Pannini are unbounded.
            const p = at(theta, phi);
            if (kind === 'mercator' || kind === 'pannini')
              if (Math.abs(p[1]) > 0.99 || Math.hypot(p[0], p[2]) < 0.05) return;
            const balance = kind === 'airy' ? beta : 0;
            const q = projector(kind, d, balance)(p);
            if (!q) return;
            const back = inverseProjection(kind, q, d, balance)!;
            for (let i = 0; i < 3; i++)
              expect(Math.abs(back[i]! - p[i]!), `${kind} ${i}`).toBeLessThan(1e-8);
          },
        ),
        { numRuns: 200 },
      );
    }
    expect(inverseProjection('orthographic', [1.01, 0])).toBeNull();
    expect(inverseProjection('equal-area', [0, 2.01])).toBeNull();
    expect(inverseProjection('equidistant', [3.15, 0])).toBeNull();
    expect(inverseProjection('equirectangular', [0, 1.6])).toBeNull();
  });

  it('has half its picture’s width where the direction at half the field of view lands', () => {
    for (const kind of PICTURE_PROJECTIONS)
      for (const fov of [40, 90, 170, 300]) {
        const { angle, open } = projectionLimit(kind);
        const half = Math.min((fov / 2) * DEG, open ? angle - 5 * DEG : angle);
        const side = projector(kind, 1.5)([Math.sin(half), 0, Math.cos(half)]);
        const w = pictureHalfWidth(kind, (fov / 2) * DEG, 1.5);
        if (side) expect(w).toBeCloseTo(side[0], 10);
        else expect(kind).toBe('equidistant'); // straight behind: every point of the rim
      }
  });
});

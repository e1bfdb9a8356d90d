/**
 * The viewer recovered from a picture (§2 turned round): pictures that the core itself projects
 * from known viewers give those viewers back, to 1e-9; Eq 4 on a level view; least-squares
 * vanishing points of many lines; every RangeError rule.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec2, Vec3 } from '../../src/core';
import {
  directionToRolledViewer,
  figure6Boxes,
  projectLinear,
  toViewer,
  vanishingPoint,
  vanishingPointOfLines,
  viewerFromVanishingPoints,
} from '../../src/core';

const DEG = Math.PI / 180;

/** The picture point of a scene point for a viewer (roll and principal point included). */
function picture(
  p: Vec3,
  v: { yaw: number; pitch: number; roll: number; d: number; principal: Vec2 },
): Vec2 | null {
  const q = toViewer(p, [0, 0, 0], v.yaw, v.pitch);
  const c = Math.cos(v.roll);
  const s = Math.sin(v.roll);
  const r: Vec3 = [q[0] * c + q[1] * s, -q[0] * s + q[1] * c, q[2]];
  const img = projectLinear(r, v.d);
  return img && [img[0] + v.principal[0], img[1] + v.principal[1]];
}

/** Vanishing points of the scene's axes for a viewer, computed by the core (Eq 3). */
function vpsOf(v: { yaw: number; pitch: number; roll: number; d: number; principal: Vec2 }) {
  const vp = (dir: Vec3): Vec2 | null => {
    const p = vanishingPoint(directionToRolledViewer(dir, v.yaw, v.pitch, v.roll), v.d);
    return p && [p[0] + v.principal[0], p[1] + v.principal[1]];
  };
  return { x: vp([1, 0, 0]), y: vp([0, 1, 0]), z: vp([0, 0, 1]) };
}

/** An angle whose size is from `lo` to `hi` degrees, of either sign. */
const signed = (lo: number, hi: number) =>
  fc
    .tuple(fc.double({ min: lo * DEG, max: hi * DEG, noNaN: true }), fc.boolean())
    .map(([a, neg]) => (neg ? -a : a));
const viewers = fc.record({
  // Every axis needs a finite vanishing point: keep off the views where one is at infinity.
  yaw: signed(5, 70),
  pitch: signed(5, 60),
  roll: fc.double({ min: -60 * DEG, max: 60 * DEG, noNaN: true }),
  d: fc.double({ min: 0.3, max: 4, noNaN: true }),
  principal: fc.tuple(
    fc.double({ min: -0.3, max: 0.3, noNaN: true }),
    fc.double({ min: -0.3, max: 0.3, noNaN: true }),
  ),
});

describe('viewerFromVanishingPoints', () => {
  it('three vanishing points give any viewer back to 1e-9: d, yaw, pitch, roll, principal point', () => {
    fc.assert(
      fc.property(viewers, (v) => {
        const got = viewerFromVanishingPoints(vpsOf(v));
        expect(got.d).toBeCloseTo(v.d, 9);
        expect(got.yaw).toBeCloseTo(v.yaw, 9);
        expect(got.pitch).toBeCloseTo(v.pitch, 9);
        expect(got.roll).toBeCloseTo(v.roll, 9);
        expect(got.principal[0]).toBeCloseTo(v.principal[0], 9);
        expect(got.principal[1]).toBeCloseTo(v.principal[1], 9);
      }),
      { seed: 20261216, numRuns: 300 },
    );
  });

  it('two vanishing points and the principal point give the viewer back, for every pair', () => {
    fc.assert(
      fc.property(viewers, fc.constantFrom('xy', 'yz', 'xz'), (v, pair) => {
        const all = vpsOf(v);
        const vps = { [pair[0]!]: all[pair[0] as 'x'], [pair[1]!]: all[pair[1] as 'x'] };
        const got = viewerFromVanishingPoints(vps, { principal: v.principal });
        expect(got.d).toBeCloseTo(v.d, 9);
        expect(got.yaw).toBeCloseTo(v.yaw, 9);
        expect(got.pitch).toBeCloseTo(v.pitch, 9);
        expect(got.roll).toBeCloseTo(v.roll, 9);
      }),
      { seed: 7, numRuns: 300 },
    );
  });

  it('W2: the blue box’s two vanishing points on a level view give d by Eq 4 (d² = −u_x·u_z)', () => {
    // Table 1's viewer: eye at the origin, d = 1; the blue box is turned 30°.
    const got = viewerFromVanishingPoints({ x: [Math.sqrt(3), 0], z: [-1 / Math.sqrt(3), 0] });
    expect(got.d).toBeCloseTo(1, 14);
    expect(got.pitch).toBeCloseTo(0, 14);
    expect(got.roll).toBeCloseTo(0, 14);
    // In the box's own frame (its x edges vanish at √3 = cot 30°) the viewer has turned 30°.
    expect(got.yaw / DEG).toBeCloseTo(30, 12);
    const wide = viewerFromVanishingPoints({ x: [3, 0], z: [-3, 0] }, { principal: [0, 0] });
    expect(wide.d).toBeCloseTo(3, 14);
  });

  it('edges of a box in a picture projected by a known viewer give that viewer back', () => {
    const viewer = {
      yaw: 25 * DEG,
      pitch: 18 * DEG,
      roll: 7 * DEG,
      d: 1.4,
      principal: [0, 0] as Vec2,
    };
    // The green box of Fig 6 (axis-aligned): its edges along x, y and z.
    const green = figure6Boxes().find((b) => b.name === 'green')!;
    const corner = (i: number): Vec3 => green.corners[i]!;
    const edges = (axis: 0 | 1 | 2) => {
      const out: [Vec2, Vec2][] = [];
      for (let i = 0; i < 8; i++)
        for (let j = i + 1; j < 8; j++) {
          const a = corner(i);
          const b = corner(j);
          const diff = [0, 1, 2].filter((k) => Math.abs(a[k]! - b[k]!) > 1e-12);
          if (diff.length === 1 && diff[0] === axis)
            out.push([picture(a, viewer)!, picture(b, viewer)!]);
        }
      return out;
    };
    const vps = {
      x: vanishingPointOfLines(edges(0)).point,
      y: vanishingPointOfLines(edges(1)).point,
      z: vanishingPointOfLines(edges(2)).point,
    };
    const got = viewerFromVanishingPoints(vps);
    expect(got.d).toBeCloseTo(1.4, 9);
    expect(got.yaw).toBeCloseTo(viewer.yaw, 9);
    expect(got.pitch).toBeCloseTo(viewer.pitch, 9);
    expect(got.roll).toBeCloseTo(viewer.roll, 9);
  });

  it('RangeErrors: too few, coinciding, not acute, not finite', () => {
    expect(() => viewerFromVanishingPoints({ x: [1, 0] })).toThrow(/at least two finite/);
    expect(() => viewerFromVanishingPoints({ x: [1, 0], y: null, z: null })).toThrow(RangeError);
    expect(() => viewerFromVanishingPoints({ x: [1, 0], z: [1, 0] })).toThrow(/coincide/);
    expect(() => viewerFromVanishingPoints({ x: [1, 0], z: [2, 0] })).toThrow(/no real d/);
    expect(() => viewerFromVanishingPoints({ x: [0, 0], y: [4, 0], z: [2, 0.5] })).toThrow(
      /not acute/,
    );
    expect(() => viewerFromVanishingPoints({ x: [NaN, 0], z: [-1, 0] })).toThrow(/vps\.x/);
    expect(() =>
      viewerFromVanishingPoints({ x: [1, 0], z: [-1, 0] }, { principal: [Infinity, 0] }),
    ).toThrow(/options\.principal/);
  });
});

describe('vanishingPointOfLines', () => {
  it('any number of lines through a point give that point, with rms 0', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -50, max: 50, noNaN: true }),
          fc.double({ min: -50, max: 50, noNaN: true }),
        ),
        fc.array(
          fc.tuple(
            fc.double({ min: 0, max: 3, noNaN: true }),
            fc.double({ min: -9, max: 9, noNaN: true }),
          ),
          {
            minLength: 2,
            maxLength: 12,
          },
        ),
        (vp, specs) => {
          const angles = specs.map((s) => s[0]);
          fc.pre(Math.max(...angles) - Math.min(...angles) > 0.05);
          const lines = specs.map(([a, t]): [Vec2, Vec2] => [
            [vp[0] + t * Math.cos(a), vp[1] + t * Math.sin(a)],
            [vp[0] + (t + 1) * Math.cos(a), vp[1] + (t + 1) * Math.sin(a)],
          ]);
          const r = vanishingPointOfLines(lines);
          expect(r.direction).toBeNull();
          expect(r.point![0]).toBeCloseTo(vp[0], 7);
          expect(r.point![1]).toBeCloseTo(vp[1], 7);
          expect(r.rms).toBeLessThan(1e-8);
        },
      ),
      { seed: 99, numRuns: 300 },
    );
  });

  it('noisy lines give a residual and a near answer', () => {
    const lines: [Vec2, Vec2][] = [
      [
        [0, 0],
        [2, 1.01],
      ],
      [
        [0, 1],
        [2, 1.0],
      ],
      [
        [0, 2],
        [2, 0.98],
      ],
      [
        [0, -1],
        [2, 1.02],
      ],
    ];
    const r = vanishingPointOfLines(lines);
    expect(r.point![0]).toBeCloseTo(2, 0);
    expect(r.point![1]).toBeCloseTo(1, 1);
    expect(r.rms).toBeGreaterThan(1e-4);
    expect(r.rms).toBeLessThan(0.05);
  });

  it('parallel lines meet at infinity: no point, their direction', () => {
    const r = vanishingPointOfLines([
      [
        [0, 0],
        [1, 1],
      ],
      [
        [0, 1],
        [2, 3],
      ],
      [
        [5, 0],
        [4, -1],
      ],
    ]);
    expect(r.point).toBeNull();
    expect(r.direction![0]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(r.direction![1]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(r.rms).toBe(0);
  });

  it('RangeErrors: fewer than two lines, a line of zero length, bad points', () => {
    expect(() => vanishingPointOfLines([])).toThrow(/at least two lines/);
    expect(() =>
      vanishingPointOfLines([
        [
          [0, 0],
          [1, 1],
        ],
      ]),
    ).toThrow(/at least two lines/);
    expect(() =>
      vanishingPointOfLines([
        [
          [0, 0],
          [1, 1],
        ],
        [
          [2, 2],
          [2, 2],
        ],
      ]),
    ).toThrow(/lines\[1\] has two equal points/);
    expect(() =>
      vanishingPointOfLines([
        [
          [0, 0],
          [1, NaN],
        ],
        [
          [0, 1],
          [1, 1],
        ],
      ] as never),
    ).toThrow(/lines\[0\]\[1\]/);
  });
});

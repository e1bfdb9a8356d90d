/**
 * d from the image of a circle lying flat (§2.2 turned round): five points of the ellipse that
 * the core itself projects, the horizon through the x and z vanishing points and the principal
 * point give the viewer's d back; the five-point conic is the one `conicImage` predicts; every
 * RangeError rule.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec2, Vec3 } from '../../src/core';
import {
  circlePoints,
  conicImage,
  conicThroughPoints,
  directionToRolledViewer,
  distanceFromCircleImage,
  projectLinear,
  toViewer,
  vanishingPoint,
} from '../../src/core';

const DEG = Math.PI / 180;
type Viewer = { yaw: number; pitch: number; roll: number; d: number; principal: Vec2 };

function picture(p: Vec3, v: Viewer): Vec2 | null {
  const q = toViewer(p, [0, 0, 0], v.yaw, v.pitch);
  const c = Math.cos(v.roll);
  const s = Math.sin(v.roll);
  const img = projectLinear([q[0] * c + q[1] * s, -q[0] * s + q[1] * c, q[2]], v.d);
  return img && [img[0] + v.principal[0], img[1] + v.principal[1]];
}
function vp(dir: Vec3, v: Viewer): Vec2 {
  const p = vanishingPoint(directionToRolledViewer(dir, v.yaw, v.pitch, v.roll), v.d)!;
  return [p[0] + v.principal[0], p[1] + v.principal[1]];
}
/** Five points of the image of a horizontal circle (radius r, centre c), all in front of the eye. */
function fivePoints(c: Vec3, r: number, v: Viewer, phase = 0.3): Vec2[] {
  return circlePoints(c, [0, 1, 0], r, phase, phase + 2 * Math.PI)
    .filter((_, i, all) => i % Math.floor(all.length / 5) === 0)
    .slice(0, 5)
    .map((p) => picture(p, v)!);
}

describe('conicThroughPoints', () => {
  it('finds the conic that conicImage predicts for a circle seen straight on (§2.2)', () => {
    // Eye at the origin, the circle of §2.2: centre (0, y0, z0), radius r, d = 1.
    const y0 = -1;
    const z0 = 4;
    const r = 1;
    const pts = circlePoints([0, y0, z0], [0, 1, 0], r, 0.1, 0.1 + 2 * Math.PI)
      .filter((_, i) => i % 7 === 0)
      .slice(0, 5)
      .map((p) => projectLinear(p, 1)!);
    const got = conicThroughPoints(pts);
    const want = conicImage([0, y0, z0], [0, 1, 0], r, 1).coefficients;
    const sign = Math.sign(got[0]) * Math.sign(want[0]);
    got.forEach((x, i) => expect(x * sign).toBeCloseTo(want[i]!, 10));
  });

  it('passes through its five points, far from the origin too', () => {
    const pts: Vec2[] = [0, 1, 2, 3, 4].map((k) => {
      const t = (k * 2 * Math.PI) / 5 + 0.2;
      return [1e4 + 3 * Math.cos(t), -2e4 + 0.5 * Math.sin(t)];
    });
    const [A, B, C, D, E, F] = conicThroughPoints(pts);
    for (const [u, v] of pts) {
      const size = Math.abs(A * u * u) + Math.abs(C * v * v) + Math.abs(F);
      expect(Math.abs(A * u * u + B * u * v + C * v * v + D * u + E * v + F) / size).toBeLessThan(
        1e-12,
      );
    }
  });

  it('refuses what gives no single ellipse', () => {
    expect(() =>
      conicThroughPoints([
        [0, 0],
        [1, 1],
        [2, 2],
        [3, 3],
        [0, 1],
      ]),
    ).toThrow(RangeError);
    expect(() =>
      conicThroughPoints([
        [0, 0],
        [0, 0],
        [1, 0],
        [0, 1],
        [2, 3],
      ]),
    ).toThrow(/same point/);
    expect(() =>
      conicThroughPoints([
        [0, 0],
        [1, 0],
        [0, 1],
      ]),
    ).toThrow(/exactly five/);
    expect(() =>
      conicThroughPoints([
        [0, 0],
        [1, 0],
        [0, 1],
        [1, 1],
        [NaN, 2],
      ]),
    ).toThrow(/finite/);
    // Three on one line and two on another: a pair of lines.
    expect(() =>
      conicThroughPoints([
        [0, 0],
        [1, 0],
        [2, 0],
        [0, 1],
        [1, 2],
      ]),
    ).toThrow(/pair of lines/);
  });
});

describe('distanceFromCircleImage', () => {
  it('gives d back from a plate on the floor, for any viewer looking down at it', () => {
    fc.assert(
      fc.property(
        fc.record({
          yaw: fc.double({ min: -60 * DEG, max: 60 * DEG, noNaN: true }),
          pitch: fc.double({ min: -50 * DEG, max: -5 * DEG, noNaN: true }),
          roll: fc.double({ min: -30 * DEG, max: 30 * DEG, noNaN: true }),
          d: fc.double({ min: 0.4, max: 3, noNaN: true }),
          principal: fc.tuple(
            fc.double({ min: -0.2, max: 0.2, noNaN: true }),
            fc.double({ min: -0.2, max: 0.2, noNaN: true }),
          ),
        }),
        fc.double({ min: 0.2, max: 1, noNaN: true }),
        (v, r) => {
          // Yaw 0 keeps x's vanishing point finite only with pitch and roll; use the circle's
          // horizon from two horizontal directions that are always finite for these viewers.
          const ahead: Vec3 = [Math.sin(v.yaw), 0, Math.cos(v.yaw)];
          const side: Vec3 = [Math.sin(v.yaw + 0.6), 0, Math.cos(v.yaw + 0.6)];
          const centre: Vec3 = [4 * ahead[0], -2, 4 * ahead[2]];
          const pts = fivePoints(centre, r, v);
          const got = distanceFromCircleImage(
            conicThroughPoints(pts),
            [vp(ahead, v), vp(side, v)],
            v.principal,
          );
          expect(got.d).toBeCloseTo(v.d, 6);
          expect(got.residual).toBeLessThan(1e-6);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('reports how far five rough points are from a circle', () => {
    const v: Viewer = { yaw: 20 * DEG, pitch: -25 * DEG, roll: 0, d: 1.2, principal: [0, 0] };
    const pts = fivePoints([0.5, -1.5, 4], 0.8, v);
    const exact = distanceFromCircleImage(
      conicThroughPoints(pts),
      [vp([1, 0, 0], v), vp([0, 0, 1], v)],
      [0, 0],
    );
    expect(exact.d).toBeCloseTo(1.2, 9);
    const rough = pts.map(([u, w], i) => [u + (i % 2 ? 0.004 : -0.003), w + 0.002 * i] as Vec2);
    const near = distanceFromCircleImage(
      conicThroughPoints(rough),
      [vp([1, 0, 0], v), vp([0, 0, 1], v)],
      [0, 0],
    );
    expect(Math.abs(near.d - 1.2)).toBeGreaterThan(1e-4);
    expect(Math.abs(near.d - 1.2)).toBeLessThan(0.15);
    expect(near.residual).toBeGreaterThan(1e-5);
  });

  it('refuses a hyperbola, a horizon that cuts the ellipse, and bad input', () => {
    const circle: readonly [number, number, number, number, number, number] = [1, 0, 1, 0, 0, -1];
    expect(() =>
      distanceFromCircleImage(
        [1, 0, -1, 0, 0, -1],
        [
          [0, 2],
          [1, 2],
        ],
        [0, 0],
      ),
    ).toThrow(/not on an ellipse/);
    expect(() =>
      distanceFromCircleImage(
        circle,
        [
          [0, 0],
          [1, 0],
        ],
        [0, 0],
      ),
    ).toThrow(/meets/);
    expect(() =>
      distanceFromCircleImage(
        circle,
        [
          [0, 2],
          [0, 2],
        ],
        [0, 0],
      ),
    ).toThrow(/same/);
    expect(() =>
      distanceFromCircleImage(
        circle,
        [
          [0, 2],
          [1, 2],
        ],
        [NaN, 0],
      ),
    ).toThrow(/finite/);
    expect(() =>
      distanceFromCircleImage(
        [1, 0, 1, 0, 0] as never,
        [
          [0, 2],
          [1, 2],
        ],
        [0, 0],
      ),
    ).toThrow(/six/);
    // The unit circle and the horizon v = 2 meet at u = ±i√3: with the principal point on the
    // horizon, d = √3; with it at the circle's centre, (±i√3)² + 2² = 1 > 0 gives no real d.
    expect(
      distanceFromCircleImage(
        circle,
        [
          [0, 2],
          [1, 2],
        ],
        [0, 2],
      ).d,
    ).toBeCloseTo(Math.sqrt(3), 14);
    expect(() =>
      distanceFromCircleImage(
        circle,
        [
          [0, 2],
          [1, 2],
        ],
        [0, 0],
      ),
    ).toThrow(/no real d/);
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec3 } from '../../src/core';
import {
  axleAngle,
  circleImage,
  circlePoints,
  wheelScene,
  conicImage,
  directionFromViewer,
  directionToViewer,
  lookUp,
  projectLinear,
  toViewer,
} from '../../src/core';
import { DEG, expectClose } from './helpers';

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const point: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const small = fc.double({ min: -1.5, max: 1.5, noNaN: true });

describe('toViewer', () => {
  it('is Eq 5 (corrected) for an eye lowered by h that looks up (W3)', () => {
    fc.assert(
      fc.property(point, fc.double({ min: -5, max: 5, noNaN: true }), small, (p, h, t) => {
        expectClose(toViewer(p, [0, -h, 0], 0, t), lookUp(p, h, t), 1e-12);
      }),
    );
    const q = toViewer([1.866, -1, 4.5], [0, -3, 0], 0, 30 * DEG);
    expect(projectLinear(q)!.map((x) => x.toFixed(3))).toEqual(['0.381', '-0.106']);
  });

  it('yaw > 0 turns towards +x and pitch > 0 looks up', () => {
    expectClose(toViewer([1, 0, 1], [0, 0, 0], 45 * DEG, 0), [0, 0, Math.SQRT2], 1e-15);
    expectClose(toViewer([0, 1, 1], [0, 0, 0], 0, 45 * DEG), [0, 0, Math.SQRT2], 1e-15);
  });

  it('keeps distances, and directionFromViewer inverts directionToViewer', () => {
    fc.assert(
      fc.property(point, point, small, small, (p, eye, yaw, pitch) => {
        const q = toViewer(p, eye, yaw, pitch);
        expect(Math.hypot(...q)).toBeCloseTo(
          Math.hypot(p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]),
          9,
        );
        expectClose(directionFromViewer(directionToViewer(p, yaw, pitch), yaw, pitch), p, 1e-12);
      }),
    );
  });
});

describe('conicImage (§2.2, Appendix 1)', () => {
  it('is circleImage for a horizontal circle straight ahead', () => {
    for (const [r, y0, z0, d] of [
      [1, -1.5, 5, 1],
      [2, 1, 6, 2],
      [0.5, -0.3, 1.2, 0.7],
    ] as const) {
      const e = circleImage(r, y0, z0, d);
      const g = conicImage([0, y0, z0], [0, 1, 0], r, d).ellipse!;
      expectClose(g.centre, [0, e.c], 1e-12);
      expectClose([...g.semiAxes].sort(), [e.a, e.b].sort(), 1e-12);
      expect(Math.abs(g.angle)).toBeLessThan(1e-12); // major axis horizontal
    }
  });

  it('every projected point of any circle in front of the eye lies on the conic', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: 4, max: 12, noNaN: true }),
        ),
        fc.tuple(coord, coord, coord).filter((n) => Math.hypot(...n) > 0.1),
        fc.double({ min: 0.1, max: 2, noNaN: true }),
        (c, n, r) => {
          // Not seen edge-on: the circle's plane keeps clear of the eye.
          fc.pre(Math.abs(n[0] * c[0] + n[1] * c[1] + n[2] * c[2]) / Math.hypot(...n) > 0.2);
          const img = conicImage(c, n, r);
          const [A, B, C, D, E, F] = img.coefficients;
          const len = Math.hypot(...n);
          const u: Vec3 = n.map((x) => x / len) as unknown as Vec3;
          const helper: Vec3 = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
          const e1 = [
            u[1] * helper[2] - u[2] * helper[1],
            u[2] * helper[0] - u[0] * helper[2],
            u[0] * helper[1] - u[1] * helper[0],
          ];
          const l1 = Math.hypot(...e1);
          const a1 = e1.map((x) => x / l1);
          const a2 = [
            u[1] * a1[2]! - u[2] * a1[1]!,
            u[2] * a1[0]! - u[0] * a1[2]!,
            u[0] * a1[1]! - u[1] * a1[0]!,
          ];
          expect(img.kind).toBe('ellipse');
          for (let k = 0; k < 16; k++) {
            const t = (k * 2 * Math.PI) / 16;
            const p: Vec3 = [0, 1, 2].map(
              (i) => c[i]! + r * (Math.cos(t) * a1[i]! + Math.sin(t) * a2[i]!),
            ) as unknown as Vec3;
            const [pu, pv] = projectLinear(p)!;
            const value = A * pu * pu + B * pu * pv + C * pv * pv + D * pu + E * pv + F;
            expect(Math.abs(value)).toBeLessThan(1e-9);
          }
        },
      ),
    );
  });

  it('a circle displaced sideways projects to a turned ellipse (Fig 10)', () => {
    const centred = conicImage([0, -1.5, 6], [0, 1, 0], 1).ellipse!;
    const right = conicImage([3, -1.5, 6], [0, 1, 0], 1).ellipse!;
    expect(Math.abs(centred.angle)).toBeLessThan(1e-12);
    expect(Math.abs(right.angle)).toBeGreaterThan(1 * DEG);
  });

  it('a circle crossing the eye’s plane is not an ellipse', () => {
    expect(conicImage([0, -1, 0.5], [0, 1, 0], 1).kind).toBe('hyperbola');
    expect(() => conicImage([0, 0, 5], [0, 1, 0], 1)).toThrow(/edge-on/);
  });
});

describe('axleAngle: Wootton’s rule (§2.3)', () => {
  it('is exactly 90° for a wheel at the centre of the picture, however it is turned', () => {
    fc.assert(
      fc.property(
        fc.tuple(coord, coord, coord).filter((n) => {
          const cosZ = Math.abs(n[2]) / Math.hypot(...n);
          return Math.hypot(...n) > 0.1 && cosZ < 0.999 && cosZ > 0.05; // not seen edge-on, not face-on
        }),
        fc.double({ min: 3, max: 20, noNaN: true }),
        (n, z) => {
          expect(axleAngle([0, 0, z], n, 0.6) / DEG).toBeCloseTo(90, 6);
        },
      ),
    );
  });

  it('agrees with an independent measurement: the longest chord of the projected rim', () => {
    for (const placement of [
      [3, -0.5, 3.5, 35, 0],
      [1, -0.5, 5, 35, 0],
      [-2, 1, 6, 120, 30],
    ] as const) {
      const w = wheelScene(placement);
      const c = w.circles[0]!;
      const pts = circlePoints(c.centre, c.normal, c.radius, 0, 2 * Math.PI, 720).map((p) =>
        projectLinear(p)!,
      );
      let best = 0;
      let dir = [1, 0];
      for (let i = 0; i < pts.length; i++)
        for (let j = i + 1; j < pts.length; j++) {
          const d = Math.hypot(pts[i]![0] - pts[j]![0], pts[i]![1] - pts[j]![1]);
          if (d > best) {
            best = d;
            dir = [pts[i]![0] - pts[j]![0], pts[i]![1] - pts[j]![1]];
          }
        }
      const a0 = projectLinear(w.axle[0])!;
      const a1 = projectLinear(w.axle[1])!;
      const ax = [a1[0] - a0[0], a1[1] - a0[1]];
      const measured = Math.acos(
        Math.abs(dir[0]! * ax[0]! + dir[1]! * ax[1]!) /
          Math.hypot(dir[0]!, dir[1]!) /
          Math.hypot(ax[0]!, ax[1]!),
      );
      expect(Math.abs(measured - axleAngle(c.centre, c.normal, c.radius)) / DEG).toBeLessThan(0.3);
    }
  });

  it('drifts from 90° as the wheel moves to the side (Fig 13)', () => {
    const axle: Vec3 = [1, 0, 1];
    const drift = [0, 1, 2, 3].map((x) => Math.abs(90 - axleAngle([x, 0, 4], axle, 0.5) / DEG));
    expect(drift[0]).toBeLessThan(1e-6);
    expect(drift[3]).toBeGreaterThan(1);
    expect(drift[3]).toBeGreaterThan(drift[1]!);
  });
});

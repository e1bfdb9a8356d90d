import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec3 } from '../../src/core';
import {
  circleImage,
  coneHalfAngle,
  figure6Boxes,
  lookUp,
  projectLinear,
  vanishingPoint,
} from '../../src/core';
import { DEG, expectClose, fixed } from './helpers';

describe('projectLinear (Eq 1)', () => {
  it('W1 (Table 1): the top corners of the blue box', () => {
    const blue = figure6Boxes().find((b) => b.name === 'blue')!;
    const top = blue.corners.slice(0, 4);
    // Table 1's coordinates (with note 2: the first row is at z = 4, not −4).
    expect(top.map((p) => fixed(p, 3))).toEqual([
      '1.000, -1.000, 4.000',
      '1.866, -1.000, 4.500',
      '1.366, -1.000, 5.366',
      '0.500, -1.000, 4.866',
    ]);
    expect(top.map((p) => fixed(projectLinear(p)!, 3))).toEqual([
      '0.250, -0.250',
      '0.415, -0.222',
      '0.255, -0.186',
      '0.103, -0.206',
    ]);
    // The printed z = −4 would put the corner behind the eye: no image.
    expect(projectLinear([1, -1, -4])).toBeNull();
  });

  it('W4: the green box is face-on and the boxes have the stated sizes', () => {
    const [green, blue, red] = figure6Boxes();
    expect(green!.corners.map((p) => p[0])).toEqual(expect.arrayContaining([-3, -1]));
    const edge = (b: typeof blue, i: number, j: number) =>
      Math.hypot(...b!.corners[i]!.map((x, k) => x - b!.corners[j]![k]!));
    expect(edge(blue, 0, 1)).toBeCloseTo(1, 14);
    expect(edge(blue, 1, 2)).toBeCloseTo(1, 14);
    expect(edge(blue, 0, 4)).toBeCloseTo(1.5, 14);
    expect(edge(red, 0, 1) * edge(red, 1, 2)).toBeCloseTo(0.5, 14);
    expect(Math.min(...red!.corners.map((p) => p[1]))).toBe(2);
    expect(red!.corners[0]).toEqual([-1, 2.5, 3]);
  });

  it('scales with d, and returns null at or behind the eye', () => {
    expectClose(projectLinear([2, 4, 8], 2)!, [0.5, 1], 0);
    expect(projectLinear([1, 1, 0])).toBeNull();
    expect(projectLinear([1, 1, -1e-300])).toBeNull();
    expect(projectLinear([0, 0, 1e-300])).toEqual([0, 0]);
  });

  it('a point and any point along its ray share one image', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -10, max: 10, noNaN: true }),
          fc.double({ min: -10, max: 10, noNaN: true }),
          fc.double({ min: 0.01, max: 10, noNaN: true }),
        ),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        (p, k) => {
          const q: Vec3 = [p[0] * k, p[1] * k, p[2] * k];
          expectClose(
            projectLinear(q)!,
            projectLinear(p)!,
            1e-12 * (1 + Math.abs(p[0] / p[2]) + Math.abs(p[1] / p[2])),
          );
        },
      ),
    );
  });
});

describe('vanishingPoint (Eq 3, 4)', () => {
  it('W2: the blue box top edges vanish at u = √3 and u = −1/√3 on the horizon', () => {
    const right = vanishingPoint([Math.cos(30 * DEG), 0, Math.sin(30 * DEG)])!;
    const left = vanishingPoint([-Math.sin(30 * DEG), 0, Math.cos(30 * DEG)])!;
    expectClose(right, [Math.sqrt(3), 0], 1e-15);
    expectClose(left, [-1 / Math.sqrt(3), 0], 1e-15);
    expect(right[0].toFixed(3)).toBe('1.732');
    expect(left[0].toFixed(3)).toBe('-0.577');
  });

  it('Eq 4: perpendicular horizontal directions have u_g = −1/u_b', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.01, max: Math.PI / 2 - 0.01, noNaN: true }), (a) => {
        const ub = vanishingPoint([Math.cos(a), 0, Math.sin(a)])![0];
        const ug = vanishingPoint([-Math.sin(a), 0, Math.cos(a)])![0];
        expect(ug).toBeCloseTo(-1 / ub, 10);
      }),
    );
  });

  it('the vanishing point of the image of far points along the line (Eq 3 as a limit)', () => {
    const b: Vec3 = [0.3, -0.2, 0.9];
    const c: Vec3 = [1, 2, 3];
    const far = projectLinear([c[0] + 1e9 * b[0], c[1] + 1e9 * b[1], c[2] + 1e9 * b[2]])!;
    expectClose(far, vanishingPoint(b)!, 1e-8);
  });

  it('lines parallel to the picture plane have none', () => {
    expect(vanishingPoint([1, 1, 0])).toBeNull();
    expect(vanishingPoint([0, 1, 0], 3)).toBeNull();
  });
});

describe('lookUp (Eq 5, corrected: note 1)', () => {
  it('W3: viewer 3 m lower, looking up 30°: (1.866, −1, 4.5) → (1.866, −0.518, 4.90) → (0.381, −0.106)', () => {
    const blue = figure6Boxes().find((b) => b.name === 'blue')!;
    const p = lookUp(blue.corners[1]!, 3, 30 * DEG);
    expect(fixed(p, 3)).toBe('1.866, -0.518, 4.897');
    expect(p[2].toFixed(2)).toBe('4.90');
    expect(fixed(projectLinear(p)!, 3)).toBe('0.381, -0.106');
  });

  it('W3: the verticals vanish at (0, √3) in the turned frame', () => {
    const up = lookUp([0, 1, 0], 0, 30 * DEG);
    expectClose(vanishingPoint(up)!, [0, Math.sqrt(3)], 1e-14);
  });

  it('the signs as printed would put the corner behind the eye', () => {
    const [x, y, z] = [1.866, -1, 4.5];
    const t = 30 * DEG;
    const printedZ = (y + 3) * Math.sin(t) - z * Math.cos(t);
    expect(printedZ).toBeLessThan(0);
    expect(projectLinear([x, (y + 3) * Math.cos(t) + z * Math.sin(t), printedZ])).toBeNull();
  });

  it('is a rotation: distances from the lowered eye are kept', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -5, max: 5, noNaN: true }),
          fc.double({ min: -5, max: 5, noNaN: true }),
          fc.double({ min: -5, max: 5, noNaN: true }),
        ),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -1.5, max: 1.5, noNaN: true }),
        (p, h, t) => {
          const q = lookUp(p, h, t);
          expect(Math.hypot(...q)).toBeCloseTo(Math.hypot(p[0], p[1] + h, p[2]), 10);
        },
      ),
    );
  });
});

describe('circleImage (§2.2, Fig 8) and the elliptical cone (Appendix 1)', () => {
  it('W5: the semi-axes, centre and offset', () => {
    const [r, y0, z0] = [1, -1.5, 5];
    const e = circleImage(r, y0, z0);
    expect(e.a).toBeCloseTo(r / Math.sqrt(z0 * z0 - r * r), 15);
    expect(e.b).toBeCloseTo(Math.abs((r * y0) / (z0 * z0 - r * r)), 15);
    expect(e.c).toBeCloseTo((y0 * z0) / (z0 * z0 - r * r), 15);
    expect(e.delta).toBeCloseTo((-r * r * y0) / (z0 * (z0 * z0 - r * r)), 15);
    // Seen from above (y0 < 0), the centre's image is below... δ has the sign of −y0.
    expect(e.delta).toBeGreaterThan(0);
    expect(circleImage(r, 1.5, z0).delta).toBeLessThan(0);
  });

  it('every projected point of the circle lies on the ellipse', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.1, max: 4, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }).filter((y) => Math.abs(y) > 1e-3),
        fc.double({ min: 1.05, max: 20, noNaN: true }),
        fc.double({ min: 0.2, max: 5, noNaN: true }),
        (r, y0, ratio, d) => {
          const z0 = r * ratio;
          const e = circleImage(r, y0, z0, d);
          for (let k = 0; k < 24; k++) {
            const beta = (k * 2 * Math.PI) / 24;
            const [u, v] = projectLinear([r * Math.cos(beta), y0, z0 + r * Math.sin(beta)], d)!;
            expect((u * u) / (e.a * e.a) + ((v - e.c) * (v - e.c)) / (e.b * e.b)).toBeCloseTo(1, 9);
          }
          // Two forms of the same δ: equal to rounding, relative to the size of c (large when z0 ≈ r).
          expect(Math.abs(e.delta - ((y0 * d) / z0 - e.c))).toBeLessThan(
            1e-12 * Math.max(1, Math.abs(e.c)),
          );
        },
      ),
    );
  });

  it('W15: tan α = a/√(z0² − b²), and for a circle it is the semi-axis a of §2.2', () => {
    expect(Math.tan(coneHalfAngle(2, 1, 5))).toBeCloseTo(2 / Math.sqrt(24), 15);
    expect(Math.tan(coneHalfAngle(1, 1, 5))).toBeCloseTo(circleImage(1, -1, 5).a, 15);
  });

  it('needs the whole circle in front of the eye', () => {
    expect(() => circleImage(1, 0, 1)).toThrow(/z0 must be greater than r/);
    expect(circleImage(1, 0, 2).b).toBe(0);
  });
});

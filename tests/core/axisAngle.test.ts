import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec3 } from '../../src/core';
import {
  axisAngleToMatrix,
  composeAxisAngle,
  cross,
  dot,
  eulerToMatrix,
  matrixToAxisAngle,
  multiply,
  quatFromAxisAngle,
  quatMultiply,
  quatToAxisAngle,
  rotationX,
  rotationZ,
} from '../../src/core';
import { DEG, anyAngle, expectClose, expectMatClose, fixed, unitVec } from './helpers';

const spherical = (theta: number, phi: number): Vec3 => [
  Math.sin(theta) * Math.cos(phi),
  Math.sin(theta) * Math.sin(phi),
  Math.cos(theta),
];

describe('matrixToAxisAngle (§3.2.1)', () => {
  it('W6: the axis (0.475, 0.357, 0.805) and the angle 60.025° from trace 1.99926', () => {
    const m = eulerToMatrix([Math.PI / 4, Math.PI / 6, Math.PI / 10], 'ZYX', 'extrinsic');
    const { axis, angle } = matrixToAxisAngle(m);
    expect(fixed(axis, 3)).toBe('0.475, 0.357, 0.805');
    expect((angle / DEG).toFixed(3)).toBe('60.025');
    const trace = m[0][0] + m[1][1] + m[2][2];
    expect(trace.toFixed(5)).toBe('1.99926');
    expect(Math.acos((trace - 1) / 2)).toBeCloseTo(angle, 14);
    // Note 4: the axis is (c32 − c23, c13 − c31, c21 − c12)/(2 sin θ); the eigenvector of 1.
    const closed: Vec3 = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]].map(
      (x) => x / (2 * Math.sin(angle)),
    ) as unknown as Vec3;
    expectClose(axis, closed, 1e-14);
  });

  it('note 4: the printed general eigenvector after Eq 8 gives (0.353, 0.720, 0.598) instead', () => {
    const [sa, ca] = [Math.sin(Math.PI / 10), Math.cos(Math.PI / 10)];
    const [sb, cb] = [Math.sin(Math.PI / 6), Math.cos(Math.PI / 6)];
    const [sg, cg] = [Math.sin(Math.PI / 4), Math.cos(Math.PI / 4)];
    const printed: Vec3 = [
      sa * sb * cg + (ca - cb) * sg,
      1 - cb * cg - ca * (cb - cg) + sa * sb * sg,
      ca * sb * sg - sa * (cb - cg),
    ];
    const n = Math.hypot(...printed);
    expect(
      fixed(
        printed.map((x) => x / n),
        3,
      ),
    ).toBe('0.353, 0.720, 0.598');
  });

  it('round trips axis and angle for angles in (0, π)', () => {
    fc.assert(
      fc.property(unitVec, fc.double({ min: 1e-7, max: Math.PI - 1e-7, noNaN: true }), (u, a) => {
        const back = matrixToAxisAngle(axisAngleToMatrix(u, a));
        expect(back.angle).toBeCloseTo(a, 12);
        expectClose(back.axis, u, 1e-8);
      }),
      { numRuns: 300 },
    );
  });

  it('is stable near 0: a 1e-9 rad turn keeps its axis and angle to many digits', () => {
    const u: Vec3 = [0.48, -0.6, 0.64];
    const back = matrixToAxisAngle(axisAngleToMatrix(u, 1e-9));
    expect(back.angle / 1e-9).toBeCloseTo(1, 6);
    expectClose(back.axis, u, 1e-6);
  });

  it('is stable near π, where the trace formula loses the axis', () => {
    const u: Vec3 = [0.48, -0.6, 0.64];
    for (const eps of [0, 1e-12, 1e-9, 1e-6]) {
      const back = matrixToAxisAngle(axisAngleToMatrix(u, Math.PI - eps));
      expect(back.angle).toBeCloseTo(Math.PI - eps, 12);
      // At exactly π the sign of the axis is a free choice.
      const sign = dot(back.axis, u) < 0 ? -1 : 1;
      expectClose(
        back.axis.map((x) => x * sign),
        u,
        1e-12,
      );
    }
  });

  it('returns angle 0 and a unit axis for the identity', () => {
    const { axis, angle } = matrixToAxisAngle(rotationZ(0));
    expect(angle).toBe(0);
    expect(Math.hypot(...axis)).toBe(1);
  });

  it('axisAngleToMatrix normalises the axis and keeps small angles exact', () => {
    expectMatClose(axisAngleToMatrix([0, 0, 5], 0.3), rotationZ(0.3), 1e-16);
    const m = axisAngleToMatrix([1, 0, 0], 1e-12);
    expect(m[2][1]).toBe(Math.sin(1e-12));
    expect(1 - m[1][1]).toBeCloseTo(0, 25);
  });
});

describe('composeAxisAngle (Eq 14–17, Fig 18)', () => {
  it('W9 (Fig 16, 20): Rx90 then Rz90 is 120° about (1,1,1)/√3 ("ppp"); the reverse is "pmp"', () => {
    const x = { axis: [1, 0, 0] as Vec3, angle: Math.PI / 2 };
    const z = { axis: [0, 0, 1] as Vec3, angle: Math.PI / 2 };
    const r = 1 / Math.sqrt(3);
    const ppp = composeAxisAngle(x, z);
    expect(ppp.angle).toBeCloseTo((2 * Math.PI) / 3, 14);
    expectClose(ppp.axis, [r, r, r], 1e-15);
    const pmp = composeAxisAngle(z, x);
    expect(pmp.angle).toBeCloseTo((2 * Math.PI) / 3, 14);
    expectClose(pmp.axis, [r, -r, r], 1e-15);
    // Eq 14: cos(γ/2) = cos²(π/4) = 1/2 whatever the order.
    expect(Math.cos(ppp.angle / 2)).toBeCloseTo(0.5, 15);
  });

  it('W10 (App 2, Fig 24): p, q, p×q, p·q, the composite axis r and R = 83.3°', () => {
    const p = spherical(30 * DEG, 60 * DEG);
    const q = spherical(70 * DEG, 80 * DEG);
    expect(fixed(p, 4)).toBe('0.2500, 0.4330, 0.8660');
    expect(fixed(q, 4)).toBe('0.1632, 0.9254, 0.3420');
    expect(fixed(cross(p, q), 4)).toBe('-0.6533, 0.0558, 0.1607');
    expect(dot(p, q).toFixed(4)).toBe('0.7377');
    // Note 5: Appendix 2's final r and R match Eq 17 for +140° about p, then +70° about q.
    const r = composeAxisAngle({ axis: p, angle: 140 * DEG }, { axis: q, angle: 70 * DEG });
    expect(fixed(r.axis, 4)).toBe('0.5806, 0.4882, 0.6516');
    // The angle R of the spherical triangle at R is π − γ/2 (the print's (π − γ)/2 is a slip).
    expect((180 - r.angle / 2 / DEG).toFixed(1)).toBe('83.3');
  });

  it('equals the matrix product "second · first" and the quaternion product', () => {
    fc.assert(
      fc.property(unitVec, anyAngle, unitVec, anyAngle, (u1, a1, u2, a2) => {
        const c = composeAxisAngle({ axis: u1, angle: a1 }, { axis: u2, angle: a2 });
        expect(c.angle).toBeGreaterThanOrEqual(0);
        expect(c.angle).toBeLessThanOrEqual(2 * Math.PI);
        expectMatClose(
          axisAngleToMatrix(c.axis, c.angle),
          multiply(axisAngleToMatrix(u2, a2), axisAngleToMatrix(u1, a1)),
          1e-12,
        );
        const viaQuat = quatToAxisAngle(
          quatMultiply(quatFromAxisAngle(u2, a2), quatFromAxisAngle(u1, a1)),
        );
        expect(c.angle).toBeCloseTo(viaQuat.angle, 9);
      }),
      { numRuns: 300 },
    );
  });

  it('the identity composite keeps a unit axis', () => {
    const c = composeAxisAngle({ axis: [0, 1, 0], angle: 0.4 }, { axis: [0, 1, 0], angle: -0.4 });
    expect(c.angle).toBe(0);
    expectClose(c.axis, [0, 1, 0], 0);
  });

  it('the eight 120° turns about (±1, ±1, ±1)/√3 of Fig 20 are distinct rotations of order 3', () => {
    const signs = [1, -1];
    const ms = signs.flatMap((a) =>
      signs.flatMap((b) => signs.map((c) => axisAngleToMatrix([a, b, c], (2 * Math.PI) / 3))),
    );
    expect(new Set(ms.map((m) => fixed(m.flat(), 6))).size).toBe(8);
    for (const m of ms) expectMatClose(multiply(m, multiply(m, m)), rotationX(0), 1e-14);
  });
});

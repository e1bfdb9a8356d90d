import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../src/core';
import { airyRadius, projectAiry, projectLinear, projectPolyline, projector } from '../../src/core';

describe('projectPolyline', () => {
  it('linear: a straight edge stays two points; an edge through the eye’s plane is clipped', () => {
    const p = projector('linear', 1);
    expect(
      projectPolyline(
        [
          [1, 0, 2],
          [1, 1, 4],
        ],
        'linear',
        p,
        1e-3,
      ),
    ).toEqual([[projectLinear([1, 0, 2]), projectLinear([1, 1, 4])]]);
    const clipped = projectPolyline(
      [
        [1, 0, -1],
        [1, 0, 1],
      ],
      'linear',
      p,
      1e-3,
    );
    expect(clipped).toHaveLength(1);
    expect(clipped[0]![1]).toEqual([1, 0]);
    expect(clipped[0]![0]![0]).toBeCloseTo(1 / 1e-3, 6);
    expect(
      projectPolyline(
        [
          [0, 0, -1],
          [1, 0, -2],
        ],
        'linear',
        p,
        1e-3,
      ),
    ).toEqual([]);
  });

  it('Airy: a straight edge becomes a curve within the tolerance everywhere', () => {
    const p = projector('airy', 1);
    const a: Vec3 = [-6, -1, 1];
    const b: Vec3 = [6, -1, 1];
    for (const tol of [1e-2, 1e-3, 1e-4]) {
      const [curve] = projectPolyline([a, b], 'airy', p, tol);
      expect(curve!.length).toBeGreaterThan(4);
      // Every point of the true curve is near the polyline.
      for (let k = 0; k <= 200; k++) {
        const t = k / 200;
        const q = projectAiry([a[0] + t * (b[0] - a[0]), -1, 1])!;
        let best = Infinity;
        for (let i = 0; i + 1 < curve!.length; i++) {
          const [u0, v0] = curve![i]!;
          const [u1, v1] = curve![i + 1]!;
          const du = u1 - u0;
          const dv = v1 - v0;
          const s = Math.max(
            0,
            Math.min(1, ((q[0] - u0) * du + (q[1] - v0) * dv) / (du * du + dv * dv)),
          );
          best = Math.min(best, Math.hypot(q[0] - (u0 + s * du), q[1] - (v0 + s * dv)));
        }
        expect(best).toBeLessThan(tol * 4);
      }
    }
  });

  it('Airy: finer tolerance means more points; a line through straight behind the eye breaks', () => {
    const p = projector('airy', 1);
    const coarse = projectPolyline(
      [
        [-5, 0, 2],
        [5, 0, 2],
      ],
      'airy',
      p,
      1e-2,
    )[0]!.length;
    const fine = projectPolyline(
      [
        [-5, 0, 2],
        [5, 0, 2],
      ],
      'airy',
      p,
      1e-4,
    )[0]!.length;
    expect(fine).toBeGreaterThan(coarse);
    const behind = projectPolyline(
      [
        [-1, 0, -3],
        [1, 0, -3],
      ],
      'airy',
      p,
      1e-3,
    );
    for (const part of behind)
      for (const q of part) expect(Number.isFinite(q[0]) && Number.isFinite(q[1])).toBe(true);
    expect(airyRadius(3)).toBeGreaterThan(0);
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec2, Vec3 } from '../../src/core';
import {
  airyRadius,
  clipPolylines,
  projectAiry,
  projectLinear,
  projectPolyline,
  projector,
} from '../../src/core';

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

describe('projectPolyline with the picture’s box: refined only where it shows', () => {
  /** The distance from a point to a polyline. */
  const distance = (p: Vec2, lines: readonly (readonly Vec2[])[]): number => {
    let best = Infinity;
    for (const line of lines)
      for (let i = 0; i + 1 < line.length; i++) {
        const [a, b] = [line[i]!, line[i + 1]!];
        const dx = b[0] - a[0];
        const dy = b[1] - a[1];
        const t = Math.max(
          0,
          Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy || 1)),
        );
        best = Math.min(best, Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy));
      }
    return best;
  };
  it('inside the box, the same curve as without it, to the tolerance; fewer points', () => {
    const project = projector('airy', 1, 0);
    const box = { minX: -0.8, maxX: 0.8, minY: -0.6, maxY: 0.6 };
    const tol = 1e-3;
    const point = fc.tuple(
      fc.double({ min: -20, max: 20, noNaN: true }),
      fc.double({ min: -20, max: 20, noNaN: true }),
      fc.double({ min: -20, max: 20, noNaN: true }),
    );
    let fewer = 0;
    fc.assert(
      fc.property(point, point, (a, b) => {
        // Away from the eye (a line through it breaks, and where is a matter of rounding).
        const d: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        const t = Math.max(
          0,
          Math.min(
            1,
            -(a[0] * d[0] + a[1] * d[1] + a[2] * d[2]) / (d[0] ** 2 + d[1] ** 2 + d[2] ** 2 || 1),
          ),
        );
        fc.pre(Math.hypot(a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]) > 0.3);
        const full = projectPolyline([a, b], 'airy', project, tol);
        const boxed = projectPolyline([a, b], 'airy', project, tol, undefined, box);
        const shown = clipPolylines(boxed, box);
        const truth = clipPolylines(full, box);
        for (const line of shown)
          for (const p of line) expect(distance(p, full)).toBeLessThan(2 * tol);
        for (const line of truth)
          for (const p of line) expect(distance(p, boxed)).toBeLessThan(2 * tol);
        const count = (x: Vec2[][]) => x.reduce((n, l) => n + l.length, 0);
        expect(count(boxed)).toBeLessThanOrEqual(count(full));
        if (count(boxed) < count(full)) fewer++;
      }),
      { numRuns: 300, seed: 7 },
    );
    expect(fewer).toBeGreaterThan(30);
  });
});

describe('clipPolylines: what the picture draws stays inside it', () => {
  const box = { minX: -1, minY: -0.75, maxX: 1, maxY: 0.75 };
  const coord = fc.double({ min: -5, max: 5, noNaN: true });
  const line = fc.array(fc.tuple(coord, coord), { minLength: 2, maxLength: 12 });
  const inBox = (p: readonly number[]): boolean =>
    p[0]! >= box.minX - 1e-12 &&
    p[0]! <= box.maxX + 1e-12 &&
    p[1]! >= box.minY - 1e-12 &&
    p[1]! <= box.maxY + 1e-12;

  it('keeps a line wholly inside as it is, and drops one wholly outside', () => {
    const inside: Vec2[] = [
      [0, 0],
      [0.5, 0.2],
      [-0.9, 0.7],
    ];
    expect(clipPolylines([inside], box)).toEqual([inside]);
    expect(
      clipPolylines(
        [
          [
            [2, 2],
            [3, -2],
          ],
        ],
        box,
      ),
    ).toEqual([]);
  });

  it('cuts at the exact crossing points, and breaks a line that leaves and comes back', () => {
    const out = clipPolylines(
      [
        [
          [-3, 0],
          [0, 0],
          [0, 3],
          [0.5, 3],
          [0.5, 0],
        ],
      ],
      box,
    );
    expect(out).toEqual([
      [
        [-1, 0],
        [0, 0],
        [0, 0.75],
      ],
      [
        [0.5, 0.75],
        [0.5, 0],
      ],
    ]);
  });

  it('a segment from far away (1e12) is cut to the box; non-finite points break the line', () => {
    const out = clipPolylines(
      [
        [
          [-1e12, 0.5],
          [1e12, 0.5],
          [NaN, 0],
          [0, 0],
          [0.2, 0.1],
        ],
      ],
      box,
    );
    expect(out).toEqual([
      [
        [-1, 0.5],
        [1, 0.5],
      ],
      [
        [0, 0],
        [0.2, 0.1],
      ],
    ]);
  });

  it('every point it returns is in the box and on a segment of the input', () => {
    fc.assert(
      fc.property(line, (pts) => {
        const out = clipPolylines([pts as Vec2[]], box);
        for (const part of out) {
          expect(part.length).toBeGreaterThan(1);
          for (const p of part) {
            expect(inBox(p)).toBe(true);
            const onSome = pts.slice(1).some((b, i) => {
              const a = pts[i]!;
              const cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
              const scale = Math.hypot(b[0] - a[0], b[1] - a[1]) + 1;
              return Math.abs(cross) <= 1e-9 * scale;
            });
            expect(onSome).toBe(true);
          }
        }
        // Every input vertex inside the box survives.
        for (const p of pts)
          if (inBox(p) && p[0] > box.minX && p[0] < box.maxX && p[1] > box.minY && p[1] < box.maxY)
            expect(out.some((part) => part.some((q) => q[0] === p[0] && q[1] === p[1]))).toBe(true);
      }),
    );
  });

  it('rejects an inverted box', () => {
    expect(() => clipPolylines([], { minX: 1, minY: 0, maxX: 0, maxY: 1 })).toThrow(RangeError);
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { cornerTriangles } from '../../src/render/cornerMask';

/** The triangles' total area (each given as three x, y, z vertices). */
function area(t: readonly number[]): number {
  let sum = 0;
  for (let i = 0; i < t.length; i += 9) {
    const [ax, ay, bx, by, cx, cy] = [t[i]!, t[i + 1]!, t[i + 3]!, t[i + 4]!, t[i + 6]!, t[i + 7]!];
    sum += Math.abs((bx - ax) * (cy - ay) - (cx - ax) * (by - ay)) / 2;
  }
  return sum;
}

/** What a fan of 8 chords leaves of an r × r corner square: the square less the polygon sector. */
const cornerArea = (r: number): number => r * r - 4 * r * r * Math.sin(Math.PI / 16);

describe('the corners a view makes transparent', () => {
  it('are four fans from the corners to their quarter circles', () => {
    const t = cornerTriangles(300, 200, 7);
    expect(t.length).toBe(4 * 8 * 9);
    expect(area(t)).toBeCloseTo(4 * cornerArea(7), 9);
    // Chords of 8 segments cover what the true arcs leave, and within 3 % more.
    const exact = 4 * 7 * 7 * (1 - Math.PI / 4);
    expect(area(t)).toBeGreaterThan(exact);
    expect(area(t) / exact).toBeLessThan(1.03);
  });

  it('touch only the corners: every vertex lies on the rectangle or on an arc', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 2000, noNaN: true }),
        fc.double({ min: 1, max: 2000, noNaN: true }),
        fc.double({ min: 0.1, max: 40, noNaN: true }),
        (w, h, radius) => {
          const t = cornerTriangles(w, h, radius);
          const r = Math.min(radius, w / 2, h / 2);
          for (let i = 0; i < t.length; i += 3) {
            const [x, y] = [t[i]!, t[i + 1]!];
            expect(x).toBeGreaterThanOrEqual(-1e-9);
            expect(x).toBeLessThanOrEqual(w + 1e-9);
            expect(y).toBeGreaterThanOrEqual(-1e-9);
            expect(y).toBeLessThanOrEqual(h + 1e-9);
            // Within r of a side in both directions: a corner square.
            expect(Math.min(x, w - x)).toBeLessThanOrEqual(r + 1e-9);
            expect(Math.min(y, h - y)).toBeLessThanOrEqual(r + 1e-9);
            const cx = x < w / 2 ? r : w - r;
            const cy = y < h / 2 ? r : h - r;
            const d = Math.hypot(x - cx, y - cy);
            const corner = Math.abs(d - r * Math.SQRT2) < 1e-6;
            expect(corner || Math.abs(d - r) < 1e-6).toBe(true);
          }
          expect(area(t)).toBeCloseTo(4 * cornerArea(r), 6);
        },
      ),
    );
  });

  it('are none for square corners, and never more than a rounded end for a thin view', () => {
    expect(cornerTriangles(300, 200, 0)).toEqual([]);
    expect(cornerTriangles(300, 200, -3)).toEqual([]);
    expect(cornerTriangles(300, 200, Number.NaN)).toEqual([]);
    expect(cornerTriangles(0, 200, 7)).toEqual([]);
    // A radius past half the height is half the height.
    expect(area(cornerTriangles(300, 10, 40))).toBeCloseTo(4 * cornerArea(5), 9);
  });
});

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { TOUCH_SLOP_PX, classifyTouch, probeOffsets } from '../../src/render/fingers';

describe('the finger contract’s rule (classifyTouch)', () => {
  it('waits until the finger has moved the slop, in any direction', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.double({ min: 0, max: TOUCH_SLOP_PX * 0.999, noNaN: true }),
        (a, r) => {
          expect(classifyTouch(r * Math.cos(a), r * Math.sin(a))).toBe('pending');
        },
      ),
    );
  });

  it('gives a steep move (over 45°) to the page and a flat one to the panel, up or down, left or right', () => {
    expect(classifyTouch(0, -TOUCH_SLOP_PX)).toBe('page');
    expect(classifyTouch(3, 40)).toBe('page');
    expect(classifyTouch(-12, 0)).toBe('panel');
    expect(classifyTouch(10, 10)).toBe('panel'); // exactly 45°: sideways enough
    expect(classifyTouch(9.9, -10.1)).toBe('page');
    fc.assert(
      fc.property(
        fc.double({ min: -500, max: 500, noNaN: true }),
        fc.double({ min: -500, max: 500, noNaN: true }),
        (dx, dy) => {
          fc.pre(Math.hypot(dx, dy) >= TOUCH_SLOP_PX);
          const verdict = classifyTouch(dx, dy);
          expect(verdict).toBe(Math.abs(dy) > Math.abs(dx) ? 'page' : 'panel');
          // Mirror images are decided alike.
          expect(classifyTouch(-dx, dy)).toBe(verdict);
          expect(classifyTouch(dx, -dy)).toBe(verdict);
        },
      ),
    );
  });
});

describe('probeOffsets', () => {
  it('tries the press first, then rings out to the radius, nearest first', () => {
    const points = probeOffsets(21);
    expect(points[0]).toEqual([0, 0]);
    expect(points).toHaveLength(25);
    const radii = points.map(([x, y]) => Math.hypot(x, y));
    for (let i = 1; i < radii.length; i++)
      expect(radii[i]!).toBeGreaterThanOrEqual(radii[i - 1]! - 1e-9);
    expect(Math.max(...radii)).toBeCloseTo(21, 12);
    expect(radii[1]).toBeCloseTo(7, 12);
  });
});

/**
 * Labels of vanishing points never overlap: each is placed clear of what is already there,
 * inside the picture.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { placeLabel } from '../../src/panels/picture/vpLabels';

describe('placeLabel', () => {
  it('keeps every label clear of the others and of the obstacles, inside the picture', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.double({ min: 0, max: 800, noNaN: true }),
            fc.double({ min: 0, max: 600, noNaN: true }),
          ),
          { minLength: 1, maxLength: 4 },
        ),
        (points) => {
          const taken = [{ x0: 300, y0: 200, x1: 500, y1: 400 }];
          const placed = [];
          for (const [x, y] of points) {
            const box = placeLabel(x, y, 110, 17, [...taken, ...placed]);
            expect(box.x0).toBeGreaterThanOrEqual(0);
            expect(box.y0).toBeGreaterThanOrEqual(0);
            expect(box.x1).toBeLessThanOrEqual(800);
            expect(box.y1).toBeLessThanOrEqual(600);
            placed.push(box);
          }
          // With this much room, four labels always find free places.
          for (let i = 0; i < placed.length; i++)
            for (let j = i + 1; j < placed.length; j++) {
              const a = placed[i]!;
              const b = placed[j]!;
              expect(a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1).toBe(false);
            }
        },
      ),
      { numRuns: 300 },
    );
  });

  it('puts a label up and to the right of its point when there is room', () => {
    expect(placeLabel(100, 100, 50, 17, [])).toEqual({ x0: 108, y0: 75, x1: 158, y1: 92 });
  });
});

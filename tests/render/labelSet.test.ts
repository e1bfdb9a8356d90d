import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { letterQuads } from '../../src/render/labelSet';

const xyz = fc.tuple(
  fc.double({ min: -10, max: 10, noNaN: true }),
  fc.double({ min: -10, max: 10, noNaN: true }),
  fc.double({ min: -10, max: 10, noNaN: true }),
);

describe('letters drawn as one mesh', () => {
  it("the rotation view's triad: three quads, 0.3 square, each showing its own cell", () => {
    const q = letterQuads(
      [
        [1.86, 0, 0],
        [0, 1.86, 0],
        [0, 0, 1.86],
      ],
      0.3,
      4,
    );
    expect(q.position.length).toBe(3 * 4 * 3);
    // The y letter's four corners all sit at its centre; the shader moves them.
    expect([...q.position.slice(12, 24)].map((v) => Math.round(v * 100) / 100)).toEqual([
      0, 1.86, 0, 0, 1.86, 0, 0, 1.86, 0, 0, 1.86, 0,
    ]);
    expect([...q.corner.slice(0, 8)].map((v) => Math.round(v * 1000) / 1000)).toEqual([
      -0.15, -0.15, 0.15, -0.15, 0.15, 0.15, -0.15, 0.15,
    ]);
    // The z letter (third) fills the third quarter of the texture's width, all its height.
    expect([...q.uv.slice(16, 24)]).toEqual([0.5, 0, 0.75, 0, 0.75, 1, 0.5, 1]);
    expect(q.index).toEqual([0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 8, 9, 10, 8, 10, 11]);
  });

  it('for any letters: a square each, facing the camera, over a cell of its own', () => {
    fc.assert(
      fc.property(
        fc.array(xyz, { minLength: 1, maxLength: 8 }),
        fc.double({ min: 0.01, max: 2, noNaN: true }),
        (centres, size) => {
          const cells = 8;
          const q = letterQuads(centres, size, cells);
          centres.forEach((c, i) => {
            const corners = [0, 1, 2, 3].map((k) => [
              q.corner[(i * 4 + k) * 2]!,
              q.corner[(i * 4 + k) * 2 + 1]!,
            ]);
            for (let k = 0; k < 4; k++)
              for (let a = 0; a < 3; a++)
                expect(q.position[(i * 4 + k) * 3 + a]).toBeCloseTo(c[a]!, 5);
            // A square of side `size` about the centre.
            for (const [x, y] of corners) {
              expect(Math.abs(x!)).toBeCloseTo(size / 2, 6);
              expect(Math.abs(y!)).toBeCloseTo(size / 2, 6);
            }
            // Both triangles counter-clockwise in view space (+z towards the camera): front faces.
            const tri = q.index.slice(i * 6, i * 6 + 6);
            for (let t = 0; t < 6; t += 3) {
              const [a, b, d] = [tri[t]!, tri[t + 1]!, tri[t + 2]!].map((v) => [
                q.corner[v * 2]!,
                q.corner[v * 2 + 1]!,
              ]);
              const cross =
                (b![0]! - a![0]!) * (d![1]! - a![1]!) - (b![1]! - a![1]!) * (d![0]! - a![0]!);
              expect(cross).toBeGreaterThan(0);
            }
            // The texture coordinates span exactly cell i.
            const us = [0, 1, 2, 3].map((k) => q.uv[(i * 4 + k) * 2]!);
            expect(Math.min(...us)).toBeCloseTo(i / cells, 9);
            expect(Math.max(...us)).toBeCloseTo((i + 1) / cells, 9);
          });
        },
      ),
    );
  });

  it('no letters: nothing to draw', () => {
    const q = letterQuads([], 0.3, 1);
    expect(q.position.length + q.corner.length + q.uv.length + q.index.length).toBe(0);
  });
});

/**
 * The q8 panel's general quaternion as a weighted sum: a negative weight is a subtraction.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { generalTex } from '../../src/panels/q8/groupTex';
import { renderMathStrict } from '../../src/render/katex';

describe('generalTex', () => {
  it('writes −k as q = 0.000 + 0.000 i + 0.000 j − 1.000 k, and the same of I, A, B, AB', () => {
    const { sum } = generalTex([0, 0, 0, -1], 3);
    const wide = (sum as readonly string[])[0]!;
    expect(wide).toContain(
      'q = 0.000 + 0.000\\,\\mathbf{i} + 0.000\\,\\mathbf{j} - 1.000\\,\\mathbf{k}',
    );
    expect(wide).toContain('0.000\\,I + 0.000\\,A + 0.000\\,B - 1.000\\,AB');
  });
  it('never writes “+ −”, and every form typesets strictly, for any quaternion', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -2, max: 2, noNaN: true }),
          fc.double({ min: -2, max: 2, noNaN: true }),
          fc.double({ min: -2, max: 2, noNaN: true }),
          fc.double({ min: -2, max: 2, noNaN: true }),
        ),
        (q) => {
          for (const tex of generalTex(q, 3).sum as readonly string[]) {
            expect(tex).not.toMatch(/\+\s*-/);
            renderMathStrict(tex);
          }
        },
      ),
      { numRuns: 60 },
    );
  });
});

/**
 * The quaternion group of Appendix 3: every matrix, permutation and inverse the article prints,
 * the defining relations, Hamilton's rules (note 3), and the three representations agreeing on
 * all 64 products.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Q8Element } from '../../src/core';
import {
  PERMUTATION_A,
  PERMUTATION_B,
  Q8_ELEMENTS,
  complexMatrixMultiply,
  composePermutations,
  cycleNotation,
  q8ArticleName,
  q8Inverse,
  q8Matrix,
  q8Multiply,
  q8Order,
  q8Parse,
  q8Permutation,
  q8Quat,
  q8Rotation,
  quatMultiply,
  quatRotate,
  quatToComplexMatrix,
} from '../../src/core';

const byName = (n: string): Q8Element => q8Parse(n);

describe('Appendix 3, as printed', () => {
  it('the generators: A = diag(i, −i), B = ((0, −1), (1, 0)); A = (1247)(3685), B = (1348)(2576)', () => {
    expect(q8Matrix(byName('A'))).toEqual([
      [
        [0, 1],
        [0, 0],
      ],
      [
        [0, 0],
        [0, -1],
      ],
    ]);
    expect(q8Matrix(byName('B'))).toEqual([
      [
        [0, 0],
        [-1, 0],
      ],
      [
        [1, 0],
        [0, 0],
      ],
    ]);
    expect(cycleNotation(PERMUTATION_A)).toBe('(1247)(3685)');
    expect(cycleNotation(PERMUTATION_B)).toBe('(1348)(2576)');
  });

  it('the other matrices: A², A³, AB, A²B, A³B and I', () => {
    const printed: Record<string, unknown> = {
      A2: [
        [
          [-1, 0],
          [0, 0],
        ],
        [
          [0, 0],
          [-1, 0],
        ],
      ],
      A3: [
        [
          [0, -1],
          [0, 0],
        ],
        [
          [0, 0],
          [0, 1],
        ],
      ],
      AB: [
        [
          [0, 0],
          [0, -1],
        ],
        [
          [0, -1],
          [0, 0],
        ],
      ],
      A2B: [
        [
          [0, 0],
          [1, 0],
        ],
        [
          [-1, 0],
          [0, 0],
        ],
      ],
      A3B: [
        [
          [0, 0],
          [0, 1],
        ],
        [
          [0, 1],
          [0, 0],
        ],
      ],
      I: [
        [
          [1, 0],
          [0, 0],
        ],
        [
          [0, 0],
          [1, 0],
        ],
      ],
    };
    for (const [name, m] of Object.entries(printed))
      expect(q8Matrix(byName(name)), name).toEqual(m);
  });

  it('the permutations: (14)(27)(38)(56), (1742)(3586), (1645)(2378), (1843)(2675), (1546)(2873)', () => {
    const printed: Record<string, string> = {
      I: '()',
      A: '(1247)(3685)',
      B: '(1348)(2576)',
      A2: '(14)(27)(38)(56)',
      A3: '(1742)(3586)',
      AB: '(1645)(2378)',
      A2B: '(1843)(2675)',
      A3B: '(1546)(2873)',
    };
    for (const [name, cycles] of Object.entries(printed))
      expect(cycleNotation(q8Permutation(byName(name))), name).toBe(cycles);
  });

  it('the inverses: I, A³, A², A, A²B, A³B, B, AB', () => {
    expect(Q8_ELEMENTS.map((x) => q8ArticleName(q8Inverse(x)))).toEqual([
      'I',
      'A3',
      'A2',
      'A',
      'A2B',
      'A3B',
      'B',
      'AB',
    ]);
  });

  it('the relations A⁴ = B⁴ = I, A² = B², BA = A³B hold for the permutations and the matrices', () => {
    const pow = (g: readonly number[], n: number) =>
      Array.from({ length: n }).reduce<readonly number[]>(
        (acc) => composePermutations(acc, g),
        [1, 2, 3, 4, 5, 6, 7, 8],
      );
    expect(cycleNotation(pow(PERMUTATION_A, 4))).toBe('()');
    expect(cycleNotation(pow(PERMUTATION_B, 4))).toBe('()');
    expect(pow(PERMUTATION_A, 2)).toEqual(pow(PERMUTATION_B, 2));
    expect(composePermutations(PERMUTATION_B, PERMUTATION_A)).toEqual(q8Permutation(byName('A3B')));
    const A = q8Matrix(byName('A'));
    const B = q8Matrix(byName('B'));
    expect(complexMatrixMultiply(B, A)).toEqual(q8Matrix(byName('A3B')));
    expect(complexMatrixMultiply(A, A)).toEqual(complexMatrixMultiply(B, B));
  });

  it('one element of order 2 (A² = −1, note 11) and six of order 4', () => {
    expect(Q8_ELEMENTS.map(q8Order)).toEqual([1, 4, 2, 4, 4, 4, 4, 4]);
  });
});

describe('Hamilton’s rules and the 64 products', () => {
  it('ij = k, ji = −k, jk = i, ki = j, i² = j² = k² = ijk = −1 (note 3)', () => {
    expect(q8Multiply('i', 'j')).toBe('k');
    expect(q8Multiply('j', 'i')).toBe('-k');
    expect(q8Multiply('j', 'k')).toBe('i');
    expect(q8Multiply('k', 'i')).toBe('j');
    for (const u of ['i', 'j', 'k'] as const) expect(q8Multiply(u, u)).toBe('-1');
    expect(q8Multiply(q8Multiply('i', 'j'), 'k')).toBe('-1');
  });

  it('every product agrees in all three representations: quaternions, matrices, permutations', () => {
    for (const x of Q8_ELEMENTS)
      for (const y of Q8_ELEMENTS) {
        const xy = q8Multiply(x, y);
        expect(q8Quat(xy)).toEqual(quatMultiply(q8Quat(x), q8Quat(y)).map((c) => c + 0));
        expect(complexMatrixMultiply(q8Matrix(x), q8Matrix(y))).toEqual(q8Matrix(xy));
        expect(composePermutations(q8Permutation(x), q8Permutation(y))).toEqual(q8Permutation(xy));
      }
  });

  it('a general quaternion maps to its matrix as an algebra map (products and sums)', () => {
    const d = fc.double({ min: -3, max: 3, noNaN: true });
    const q = fc.tuple(d, d, d, d);
    fc.assert(
      fc.property(q, q, (a, b) => {
        const m = complexMatrixMultiply(quatToComplexMatrix(a), quatToComplexMatrix(b));
        const n = quatToComplexMatrix(quatMultiply(a, b));
        for (let r = 0; r < 2; r++)
          for (let c = 0; c < 2; c++)
            for (let k = 0; k < 2; k++) expect(m[r]![c]![k]!).toBeCloseTo(n[r]![c]![k]!, 10);
      }),
      { seed: 20261216, numRuns: 200 },
    );
  });
});

describe('as rotations (§3.4): q and −q give the same turn', () => {
  it('±i turn 180° about x, ±j about y, ±k about z, ±1 not at all', () => {
    const v: [number, number, number] = [0.3, -0.5, 0.8];
    for (const [u, axis] of [
      ['i', [1, 0, 0]],
      ['j', [0, 1, 0]],
      ['k', [0, 0, 1]],
    ] as const) {
      const r = q8Rotation(u);
      expect(r.angle).toBeCloseTo(Math.PI, 15);
      expect(r.axis).toEqual(axis);
      const turned = quatRotate(q8Quat(u), v);
      const again = quatRotate(q8Quat(`-${u}`), v);
      for (let i = 0; i < 3; i++) expect(turned[i]).toBeCloseTo(again[i]!, 15);
      // A half turn about the axis keeps its component and reverses the others.
      for (let i = 0; i < 3; i++) expect(turned[i]).toBeCloseTo(axis[i] ? v[i]! : -v[i]!, 15);
    }
    expect(q8Rotation('1').angle).toBe(0);
    expect(q8Rotation('-1').angle).toBeCloseTo(2 * Math.PI, 15);
  });
});

describe('names', () => {
  it('reads both forms, with a true minus sign too, and names the argument when wrong', () => {
    expect(q8Parse('A3B')).toBe('-k');
    expect(q8Parse(' a2b ')).toBe('-j');
    expect(q8Parse('−i')).toBe('-i');
    expect(q8Parse('A³')).toBe('-i');
    expect(() => q8Parse('q', 'element')).toThrow(/^element must be one of/);
    expect(() => q8Parse('', 'times')).toThrow(RangeError);
  });
});

/**
 * The quaternion group's readouts as TeX (Appendix 3): complex 2×2 matrices, products worked out
 * in both orders, the defining relations checked, and a general quaternion as the weighted sum of
 * the four matrices with its norm, conjugate and inverse (note 10).
 */
import type { Complex, Complex2x2, Q8Element, Quat } from '../../core';
import {
  PERMUTATION_A,
  PERMUTATION_B,
  complexMatrixMultiply,
  composePermutations,
  q8ArticleName,
  q8Matrix,
  q8Multiply,
  quatToComplexMatrix,
} from '../../core';
import type { Tex } from '../../render/katex';
import { texNumber } from '../../render/tex';

/** An element in TeX: −i as `-\mathbf{i}`, 1 as `1`. */
export function texUnit(x: Q8Element): string {
  const sign = x.startsWith('-') ? '-' : '';
  const u = x.replace('-', '');
  return `${sign}${u === '1' ? '1' : `\\mathbf{${u}}`}`;
}

/** The article's name in TeX: A^3B. */
export function texArticle(x: Q8Element): string {
  return q8ArticleName(x).replace(/A(\d)/, 'A^$1');
}

/** A complex number a + bi in TeX, to `digits` decimals (exact units stay short: i, −1, 0). */
export function texComplex([re, im]: Complex, digits = 0): string {
  const n = (x: number) => (digits ? texNumber(x, digits) : String(x));
  if (im === 0) return n(re);
  const imag = Math.abs(im) === 1 && !digits ? 'i' : `${n(Math.abs(im))}i`;
  if (re === 0) return `${im < 0 ? '-' : ''}${imag}`;
  return `${n(re)} ${im < 0 ? '-' : '+'} ${imag}`;
}

export function texComplexMatrix(m: Complex2x2, digits = 0): string {
  return `\\begin{pmatrix} ${m.map((row) => row.map((z) => texComplex(z, digits)).join(' & ')).join(' \\\\ ')} \\end{pmatrix}`;
}

/** x·y and y·x, as units, in the article's names and as matrices; narrower forms stack them. */
export function productTex(x: Q8Element, y: Q8Element): Tex {
  const xy = q8Multiply(x, y);
  const yx = q8Multiply(y, x);
  // A negative factor in brackets: (−k)(j), not −k j, which reads as a difference.
  const factor = (u: Q8Element) => (u.startsWith('-') ? `(${texUnit(u)})` : texUnit(u));
  const one = (a: Q8Element, b: Q8Element, ab: Q8Element) =>
    `${factor(a)}\\,${factor(b)} = ${texUnit(ab)}`;
  const names = (a: Q8Element, b: Q8Element, ab: Q8Element) =>
    `${texArticle(a)}\\cdot ${texArticle(b)} = ${texArticle(ab)}`;
  const matrices = (a: Q8Element, b: Q8Element, ab: Q8Element) =>
    `${texComplexMatrix(q8Matrix(a))}${texComplexMatrix(q8Matrix(b))} = ${texComplexMatrix(q8Matrix(ab))}`;
  const order = (a: Q8Element, b: Q8Element, ab: Q8Element) =>
    `${one(a, b, ab)},\\quad ${names(a, b, ab)}`;
  return [
    `\\begin{gathered} ${order(x, y, xy)},\\quad ${matrices(x, y, xy)} \\\\ ${order(y, x, yx)},\\quad ${matrices(y, x, yx)} \\end{gathered}`,
    `\\begin{gathered} ${order(x, y, xy)} \\\\ ${matrices(x, y, xy)} \\\\[6pt] ${order(y, x, yx)} \\\\ ${matrices(y, x, yx)} \\end{gathered}`,
    `\\begin{gathered} ${one(x, y, xy)} \\\\ ${names(x, y, xy)} \\\\ ${matrices(x, y, xy)} \\\\[6pt] ${one(y, x, yx)} \\\\ ${names(y, x, yx)} \\\\ ${matrices(y, x, yx)} \\end{gathered}`,
  ];
}

const same = <T>(a: T, b: T) => JSON.stringify(a) === JSON.stringify(b);

/**
 * The presentation ⟨A⁴ = B⁴ = I, A² = B², BA = A³B⟩, each relation checked now in both
 * representations (permutations and matrices): the marks are computed, not typed.
 */
export function relationsTex(): Tex {
  const I8 = [1, 2, 3, 4, 5, 6, 7, 8];
  const pPow = (g: readonly number[], n: number) =>
    Array.from({ length: n }).reduce<readonly number[]>((acc) => composePermutations(acc, g), I8);
  const A = q8Matrix('i');
  const B = q8Matrix('j');
  const I = q8Matrix('1');
  const mPow = (g: Complex2x2, n: number) =>
    Array.from({ length: n }).reduce<Complex2x2>((acc) => complexMatrixMultiply(acc, g), I);
  const checks: [string, boolean][] = [
    ['A^4 = I', same(pPow(PERMUTATION_A, 4), I8) && same(mPow(A, 4), I)],
    ['B^4 = I', same(pPow(PERMUTATION_B, 4), I8) && same(mPow(B, 4), I)],
    [
      'A^2 = B^2',
      same(pPow(PERMUTATION_A, 2), pPow(PERMUTATION_B, 2)) && same(mPow(A, 2), mPow(B, 2)),
    ],
    [
      'BA = A^3B',
      same(
        composePermutations(PERMUTATION_B, PERMUTATION_A),
        composePermutations(pPow(PERMUTATION_A, 3), PERMUTATION_B),
      ) && same(complexMatrixMultiply(B, A), complexMatrixMultiply(mPow(A, 3), B)),
    ],
  ];
  const items = checks.map(([t, ok]) => `${t}\\ ${ok ? '\\checkmark' : '\\times'}`);
  return [items.join(',\\qquad '), `\\begin{gathered} ${items.join(' \\\\ ')} \\end{gathered}`];
}

/**
 * A general quaternion q = a + bi + cj + dk as a·I + b·A + c·B + d·AB, its matrix, its norm,
 * conjugate and inverse q* / |q|² (note 10: the article prints q* / |q|).
 */
export function generalTex(q: Quat, digits: number): { sum: Tex; algebra: Tex } {
  const [a, b, c, d] = q;
  const n = (x: number) => texNumber(x, digits);
  const norm2 = a * a + b * b + c * c + d * d;
  const tuple = (v: readonly number[]) => `(${v.map(n).join(',\\ ')})`;
  /** A term after the first: a negative weight is a subtraction (− 1.000 k, not + −1.000 k). */
  const t = (x: number, unit: string): string => {
    const text = n(x);
    return text.startsWith('-') ? ` - ${text.slice(1)}${unit}` : ` + ${text}${unit}`;
  };
  const sumTerms = `${n(a)}\\,I${t(b, '\\,A')}${t(c, '\\,B')}${t(d, '\\,AB')}`;
  const matrix = texComplexMatrix(quatToComplexMatrix(q), digits);
  const lhs = `q = ${n(a)}${t(b, '\\,\\mathbf{i}')}${t(c, '\\,\\mathbf{j}')}${t(d, '\\,\\mathbf{k}')}`;
  const sum: Tex = [
    `${lhs} = ${sumTerms} = ${matrix}`,
    `\\begin{aligned} ${lhs.replace('q =', 'q &=')} \\\\ &= ${sumTerms} \\\\ &= ${matrix} \\end{aligned}`,
    `\\begin{aligned} q &= ${n(a)}${t(b, '\\,\\mathbf{i}')} \\\\ &\\quad${t(c, '\\,\\mathbf{j}')}${t(d, '\\,\\mathbf{k}')} \\\\ &= ${n(a)}\\,I${t(b, '\\,A')} \\\\ &\\quad${t(c, '\\,B')}${t(d, '\\,AB')} \\\\ &= ${matrix} \\end{aligned}`,
  ];
  const conj = [a, -b, -c, -d];
  const inv = conj.map((x) => x / norm2);
  const parts = [
    `|q| = \\sqrt{a^2 + b^2 + c^2 + d^2} = ${n(Math.sqrt(norm2))}`,
    `q^{*} = ${tuple(conj)}`,
    `q^{-1} = \\frac{q^{*}}{|q|^{2}} = ${tuple(inv)}`,
  ];
  const algebra: Tex = [
    parts.join(',\\quad '),
    `\\begin{gathered} ${parts.join(' \\\\ ')} \\end{gathered}`,
  ];
  return { sum, algebra };
}

/**
 * Numbers, vectors and matrices as TeX, at a chosen number of decimals.
 */
import type { Mat3 } from '../core';

/** x to `digits` decimals, without "−0.000"; non-finite values as "\text{—}". */
export function texNumber(x: number, digits: number): string {
  if (!Number.isFinite(x)) return '\\text{—}';
  const s = x.toFixed(digits);
  // What rounds to zero is shown as zero, with no sign ("-0.000" → "0.000").
  return Number(s) === 0 && s.startsWith('-') ? s.slice(1) : s;
}

/** x to `digits` decimals, as plain text with a true minus sign. */
export function textNumber(x: number, digits: number): string {
  return texNumber(x, digits).replace('-', '−');
}

/**
 * A spread such as a standard deviation, to `digits` significant figures as plain text (0.0012,
 * 3.4, 120): the value's own scale decides the decimals.
 */
export function textSpread(x: number, digits = 2): string {
  if (!Number.isFinite(x)) return '∞';
  if (x === 0) return '0';
  return String(Number(x.toPrecision(digits))).replace(/e([+-])/, ' × 10^$1');
}

/** A row vector (a, b, c). */
export function texTuple(v: readonly number[], digits: number): string {
  return `\\left(${v.map((x) => texNumber(x, digits)).join(',\\ ')}\\right)`;
}

/** A 3×3 matrix in round brackets, as the article prints them. */
export function texMatrix(m: Mat3 | readonly (readonly number[])[], digits: number): string {
  const rows = m.map((r) => r.map((x) => texNumber(x, digits)).join(' & ')).join(' \\\\ ');
  return `\\begin{pmatrix} ${rows} \\end{pmatrix}`;
}

/** An angle in degrees with its degree sign. */
export function texDegrees(deg: number, digits: number): string {
  return `${texNumber(deg, digits)}^\\circ`;
}

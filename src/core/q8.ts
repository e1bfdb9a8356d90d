/**
 * The quaternion group Q8 of Appendix 3: the eight units ±1, ±i, ±j, ±k, built from two
 * generators A = i and B = j (so k = AB), represented as 2×2 complex matrices and as
 * permutations of 8 points, with A⁴ = B⁴ = I, A² = B² and BA = A³B. Products follow Hamilton's
 * rules ij = k, jk = i, ki = j (note 3); as rotations, a unit quaternion q turns v to q v q*
 * (§3.4, Eq 21b), and q and −q give the same turn.
 */
import type { Quat, Vec3 } from './types';
import { quatMultiply, quatToAxisAngle } from './quat';

/** An element of Q8, written as a signed unit. */
export type Q8Element = '1' | '-1' | 'i' | '-i' | 'j' | '-j' | 'k' | '-k';
/** The article's names of the same elements (Appendix 3), powers of A times B⁰ or B¹. */
export type Q8ArticleName = 'I' | 'A' | 'A2' | 'A3' | 'B' | 'AB' | 'A2B' | 'A3B';

/** The elements in the article's order: I, A, A², A³, B, AB, A²B, A³B. */
export const Q8_ELEMENTS: readonly Q8Element[] = ['1', 'i', '-1', '-i', 'j', 'k', '-j', '-k'];

const ARTICLE: Readonly<Record<Q8Element, Q8ArticleName>> = {
  '1': 'I',
  i: 'A',
  '-1': 'A2',
  '-i': 'A3',
  j: 'B',
  k: 'AB',
  '-j': 'A2B',
  '-k': 'A3B',
};

const QUATS: Readonly<Record<Q8Element, Quat>> = {
  '1': [1, 0, 0, 0],
  '-1': [-1, 0, 0, 0],
  i: [0, 1, 0, 0],
  '-i': [0, -1, 0, 0],
  j: [0, 0, 1, 0],
  '-j': [0, 0, -1, 0],
  k: [0, 0, 0, 1],
  '-k': [0, 0, 0, -1],
};

/** The article's name of an element (`'-k'` → `'A3B'`). */
export function q8ArticleName(x: Q8Element): Q8ArticleName {
  return ARTICLE[check(x, 'x')];
}

/**
 * The element named `name`: a signed unit (`'-i'`, with a hyphen or a true minus sign) or the
 * article's name (`'A3B'`, also `'A³B'`). Anything else is a RangeError naming `argument`.
 */
export function q8Parse(name: string, argument = 'name'): Q8Element {
  const t = String(name).trim().replace('−', '-').replace('²', '2').replace('³', '3');
  if ((Q8_ELEMENTS as readonly string[]).includes(t)) return t as Q8Element;
  const byArticle = Q8_ELEMENTS.find((x) => ARTICLE[x] === t.toUpperCase());
  if (byArticle) return byArticle;
  throw new RangeError(
    `${argument} must be one of 1, -1, i, -i, j, -j, k, -k or I, A, A2, A3, B, AB, A2B, A3B, got ${JSON.stringify(String(name).slice(0, 32))}`,
  );
}

function check(x: Q8Element, argument: string): Q8Element {
  if (!(Q8_ELEMENTS as readonly string[]).includes(x))
    throw new RangeError(`${argument} must be an element of Q8 (1, -1, i, -i, j, -j, k, -k)`);
  return x;
}

/** The unit quaternion [w, x, y, z] of an element. */
export function q8Quat(x: Q8Element): Quat {
  return QUATS[check(x, 'x')];
}

/** The element whose quaternion is `q` exactly (components 0 or ±1), else null. */
export function q8FromQuat(q: Quat): Q8Element | null {
  return Q8_ELEMENTS.find((x) => QUATS[x].every((c, i) => c === q[i])) ?? null;
}

/** The product x·y (Hamilton): as rotations, y first, then x. */
export function q8Multiply(x: Q8Element, y: Q8Element): Q8Element {
  return q8FromQuat(quatMultiply(q8Quat(x), q8Quat(y)).map((c) => c + 0) as unknown as Quat)!;
}

/** The inverse: the conjugate, since every element is a unit quaternion (note 10). */
export function q8Inverse(x: Q8Element): Q8Element {
  const q = q8Quat(x);
  return q8FromQuat([q[0], -q[1] + 0, -q[2] + 0, -q[3] + 0])!;
}

/** The order: the least n ≥ 1 with xⁿ = 1 (1 for 1, 2 for −1 = A², 4 for the six others). */
export function q8Order(x: Q8Element): 1 | 2 | 4 {
  let p = check(x, 'x');
  for (let n = 1; n <= 4; n++) {
    if (p === '1') return n as 1 | 2 | 4;
    p = q8Multiply(p, x);
  }
  throw new RangeError('unreachable: every element of Q8 has order 1, 2 or 4');
}

/** A complex number as [re, im]. */
export type Complex = readonly [number, number];
/** A 2×2 complex matrix as two rows. */
export type Complex2x2 = readonly [readonly [Complex, Complex], readonly [Complex, Complex]];

/**
 * The 2×2 complex matrix of a + bi + cj + dk: the weighted sum a·I + b·A + c·B + d·AB of
 * Appendix 3's matrices A = diag(i, −i), B = ((0, −1), (1, 0)), AB = ((0, −i), (−i, 0)),
 * that is ((a + bi, −c − di), (c − di, a − bi)). For any quaternion (not only the eight units).
 */
export function quatToComplexMatrix(q: Quat): Complex2x2 {
  const [a, b, c, d] = q;
  const z = (x: number) => x + 0; // no −0
  return [
    [
      [z(a), z(b)],
      [z(-c), z(-d)],
    ],
    [
      [z(c), z(-d)],
      [z(a), z(-b)],
    ],
  ];
}

/** The 2×2 complex matrix of an element. */
export function q8Matrix(x: Q8Element): Complex2x2 {
  return quatToComplexMatrix(q8Quat(x));
}

/** The product of two 2×2 complex matrices. */
export function complexMatrixMultiply(m: Complex2x2, n: Complex2x2): Complex2x2 {
  const mul = (p: Complex, q: Complex): Complex => [
    p[0] * q[0] - p[1] * q[1],
    p[0] * q[1] + p[1] * q[0],
  ];
  const add = (p: Complex, q: Complex): Complex => [p[0] + q[0] + 0, p[1] + q[1] + 0];
  const cell = (r: 0 | 1, c: 0 | 1): Complex => add(mul(m[r][0], n[0][c]), mul(m[r][1], n[1][c]));
  return [
    [cell(0, 0), cell(0, 1)],
    [cell(1, 0), cell(1, 1)],
  ];
}

/** A permutation of the points 1…8 as the image of each: `p[k − 1]` is where k goes. */
export type Permutation = readonly number[];

/** Appendix 3's generators as permutations: A = (1247)(3685), B = (1348)(2576). */
export const PERMUTATION_A: Permutation = fromCycles([
  [1, 2, 4, 7],
  [3, 6, 8, 5],
]);
export const PERMUTATION_B: Permutation = fromCycles([
  [1, 3, 4, 8],
  [2, 5, 7, 6],
]);

function fromCycles(cycles: readonly (readonly number[])[]): Permutation {
  const p = [1, 2, 3, 4, 5, 6, 7, 8];
  for (const c of cycles) c.forEach((k, i) => (p[k - 1] = c[(i + 1) % c.length]!));
  return p;
}

/** p∘q, composed right to left as the article does: q acts first (in AB, B acts first). */
export function composePermutations(p: Permutation, q: Permutation): Permutation {
  return q.map((k) => p[k - 1]!);
}

const WORD: Readonly<Record<Q8ArticleName, readonly ('A' | 'B')[]>> = {
  I: [],
  A: ['A'],
  A2: ['A', 'A'],
  A3: ['A', 'A', 'A'],
  B: ['B'],
  AB: ['A', 'B'],
  A2B: ['A', 'A', 'B'],
  A3B: ['A', 'A', 'A', 'B'],
};

/** The permutation of an element: its article's word in A and B, composed right to left. */
export function q8Permutation(x: Q8Element): Permutation {
  return WORD[q8ArticleName(x)].reduce<Permutation>(
    (acc, g) => composePermutations(acc, g === 'A' ? PERMUTATION_A : PERMUTATION_B),
    [1, 2, 3, 4, 5, 6, 7, 8],
  );
}

/**
 * A permutation in cycle notation as the article prints it: each cycle from its smallest point,
 * cycles in the order of those points, fixed points left out; the identity is `()`.
 */
export function cycleNotation(p: Permutation): string {
  const seen = new Set<number>();
  let out = '';
  for (let k = 1; k <= p.length; k++) {
    if (seen.has(k) || p[k - 1] === k) continue;
    let cycle = '';
    for (let j = k; !seen.has(j); j = p[j - 1]!) {
      seen.add(j);
      cycle += String(j);
    }
    out += `(${cycle})`;
  }
  return out || '()';
}

/**
 * The turn of the t that an element performs (§3.4): axis and angle in radians, angle in
 * [0, 2π] (so −1 turns by 2π, the same turn as 1's 0). q and −q turn alike.
 */
export function q8Rotation(x: Q8Element): { axis: Vec3; angle: number } {
  return quatToAxisAngle(q8Quat(x));
}

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  brianchonPoint,
  conicImage,
  conicKindOf,
  crossRatio,
  desargues,
  fromRiemannSphere,
  incidence,
  join,
  meet,
  pascalLine,
  polar,
  toRiemannSphere,
  type Vec2,
  type Vec3,
} from '../../src/core';
import { expectClose } from './helpers';

// Everything below is computed here in plain 2-D arithmetic (lines as a·u + b·v = c, meets by
// Cramer's rule, conics from their parametrisations), independently of the core's homogeneous
// cross products.

/** A seeded generator, so that every run tests the same 1,000 cases. */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

type Conic = {
  kind: 'ellipse' | 'parabola' | 'hyperbola';
  at: (t: number) => Vec2;
  coef: number[];
};

/** A random conic, turned by φ and moved by (cx, cy), with its coefficients and a parametrisation. */
function randomConic(rnd: () => number, kind: Conic['kind']): Conic {
  const phi = rnd() * Math.PI;
  const [cx, cy] = [rnd() * 4 - 2, rnd() * 4 - 2];
  const a = 0.5 + rnd() * 2;
  const b = 0.5 + rnd() * 2;
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const place = ([x, y]: Vec2): Vec2 => [cx + c * x - s * y, cy + s * x + c * y];
  // The conic in its own frame: P x² + Q y² + R y + S x + T = 0, then written in (u, v).
  const own =
    kind === 'ellipse'
      ? { P: 1 / a ** 2, Q: 1 / b ** 2, S: 0, R: 0, T: -1 }
      : kind === 'hyperbola'
        ? { P: 1 / a ** 2, Q: -1 / b ** 2, S: 0, R: 0, T: -1 }
        : { P: a, Q: 0, S: 0, R: -1, T: 0 }; // y = a x²
  // x = c(u−cx) + s(v−cy), y = −s(u−cx) + c(v−cy)
  const coef: [number, number, number, number, number, number] = [0, 0, 0, 0, 0, 0];
  const xu = c,
    xv = s,
    yu = -s,
    yv = c;
  const x0 = -(c * cx + s * cy),
    y0 = -(-s * cx + c * cy);
  // P (xu u + xv v + x0)² + Q (yu u + yv v + y0)² + S (…x) + R (…y) + T
  const addSquare = (k: number, pu: number, pv: number, p0: number): void => {
    coef[0] += k * pu * pu;
    coef[1] += 2 * k * pu * pv;
    coef[2] += k * pv * pv;
    coef[3] += 2 * k * pu * p0;
    coef[4] += 2 * k * pv * p0;
    coef[5] += k * p0 * p0;
  };
  addSquare(own.P, xu, xv, x0);
  addSquare(own.Q, yu, yv, y0);
  coef[3] += own.S * xu + own.R * yu;
  coef[4] += own.S * xv + own.R * yv;
  coef[5] += own.S * x0 + own.R * y0 + own.T;
  const at = (t: number): Vec2 => {
    if (kind === 'ellipse') return place([a * Math.cos(t), b * Math.sin(t)]);
    if (kind === 'parabola') return place([t, a * t * t]);
    // t in (−2, 2) ∪ branches: sign picks the branch, so hexagons span both.
    const branch = t < 0 ? -1 : 1;
    const u = Math.abs(t) - 1;
    return place([branch * a * Math.cosh(u), b * Math.sinh(u)]);
  };
  return { kind, at, coef };
}

/** The meet of line PQ and line RS by Cramer's rule, or null for parallel lines. */
function meet2(p: Vec2, q: Vec2, r: Vec2, s: Vec2): Vec2 | null {
  const a1 = q[1] - p[1],
    b1 = p[0] - q[0],
    c1 = a1 * p[0] + b1 * p[1];
  const a2 = s[1] - r[1],
    b2 = r[0] - s[0],
    c2 = a2 * r[0] + b2 * r[1];
  const det = a1 * b2 - a2 * b1;
  if (Math.abs(det) < 1e-14) return null;
  return [(c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det];
}

/** Distance of r from line pq, over |pq|: 0 when the three are collinear. */
function offLine(p: Vec2, q: Vec2, r: Vec2): number {
  const area = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  return Math.abs(area) / Math.hypot(q[0] - p[0], q[1] - p[1]) ** 2;
}

/** The same projective point (or line), up to scale and sign. */
function expectSameProjective(a: Vec3, b: Vec3, tol = 1e-9): void {
  const na = Math.hypot(...a);
  const nb = Math.hypot(...b);
  const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  expect(Math.hypot(...c) / (na * nb)).toBeLessThan(tol);
}

/** Six parameters, sorted and at least `gap` apart. */
function sixParameters(rnd: () => number, from: number, to: number, gap: number): number[] {
  for (;;) {
    const t = Array.from({ length: 6 }, () => from + rnd() * (to - from)).sort((x, y) => x - y);
    if (t.every((x, i) => i === 0 || x - t[i - 1]! > gap)) return t;
  }
}

describe('join, meet and incidence', () => {
  it('join two points and meet two lines as plain 2-D geometry does', () => {
    const l = join([1, 2, 1], [3, -1, 1]);
    // The line through (1, 2) and (3, −1): 3u + 2v = 7.
    expectSameProjective(l, [3, 2, -7]);
    const p = meet([3, 2, -7], [1, -1, 0]);
    expectSameProjective(p, [7 / 5, 7 / 5, 1]);
    expectClose(Math.hypot(...p), 1);
  });

  it('parallel lines meet at infinity, in their direction (their vanishing point)', () => {
    const p = meet([1, -2, 3], [1, -2, -5]); // u − 2v = −3 and = 5
    expect(Math.abs(p[2])).toBeLessThan(1e-15);
    expectSameProjective(p, [2, 1, 0]);
  });

  it('incidence is 0 for collinear points, |det| of the unit vectors otherwise', () => {
    expect(incidence([0, 0, 1], [1, 1, 1], [2, 2, 1])).toBeLessThan(1e-15);
    expectClose(incidence([1, 0, 0], [0, 3, 0], [0, 0, -2]), 1);
    // det[[0,0,1],[1,0,1],[0,1,1]] = 1, over the lengths 1 · √2 · √2.
    expectClose(incidence([0, 0, 1], [1, 0, 1], [0, 1, 1]), 0.5, 1e-15);
  });

  it('the same point or line twice, or a zero vector, is a RangeError naming it', () => {
    expect(() => join([1, 2, 1], [2, 4, 2])).toThrow(RangeError);
    expect(() => meet([1, 2, 1], [-1, -2, -1])).toThrow(/same line/);
    expect(() => join([0, 0, 0], [1, 0, 0])).toThrow(/p must have non-zero length/);
    expect(() => incidence([1, 0, 0], [0, 1, 0], [NaN, 0, 1])).toThrow(/r\[0\]/);
  });
});

describe('pascalLine (Fig 4)', () => {
  const kinds = ['ellipse', 'parabola', 'hyperbola'] as const;

  it('holds on 1,000 random hexagons of random ellipses, parabolas and hyperbolas (residual ≤ 1e-9)', () => {
    const rnd = random(1);
    let checked = 0;
    for (let n = 0; n < 1000; n++) {
      const conic = randomConic(rnd, kinds[n % 3]!);
      const [from, to] =
        conic.kind === 'ellipse'
          ? [0, 2 * Math.PI - 0.1]
          : conic.kind === 'parabola'
            ? [-2, 2]
            : [-2, 2];
      const ts = sixParameters(rnd, from, to, 0.08);
      // Shuffle the order: Pascal holds for any hexagon of the six, crossed ones included.
      const order = [0, 1, 2, 3, 4, 5].sort(() => rnd() - 0.5);
      const hexagon = order.map((i) => conic.at(ts[i]!));
      const result = pascalLine(hexagon);
      expect(result.residual).toBeLessThanOrEqual(1e-9);
      // The three points, found again by Cramer's rule.
      const [A, B, C, D, E, F] = hexagon as [Vec2, Vec2, Vec2, Vec2, Vec2, Vec2];
      const mine = [meet2(A, B, D, E), meet2(B, C, E, F), meet2(C, D, F, A)];
      mine.forEach((p, i) => {
        if (p && Math.hypot(...p) < 1e6)
          expectSameProjective(result.points[i]!, [p[0], p[1], 1], 1e-7);
      });
      if (mine.every((p) => p && Math.hypot(...p) < 1e4)) {
        const [X, Y, Z] = mine as [Vec2, Vec2, Vec2];
        if (Math.hypot(Y[0] - X[0], Y[1] - X[1]) > 1e-3) {
          expect(offLine(X, Y, Z)).toBeLessThan(1e-7);
          checked++;
        }
      }
      // The line passes through all three.
      result.points.forEach((p) =>
        expect(
          Math.abs(p[0] * result.line[0] + p[1] * result.line[1] + p[2] * result.line[2]),
        ).toBeLessThan(1e-9),
      );
    }
    expect(checked).toBeGreaterThan(800);
  });

  it('six points not of one conic give a residual far from 0', () => {
    const r = pascalLine([
      [0, 0],
      [2, 0.1],
      [3, 1],
      [2.5, 3],
      [1, 2.7],
      [-0.4, 1.1],
    ]);
    expect(r.residual).toBeGreaterThan(1e-3);
  });

  it('a meet at infinity (opposite sides parallel) is a point with w = 0', () => {
    // The regular hexagon on the unit circle: every pair of opposite sides is parallel.
    const hex = [0, 60, 120, 180, 240, 300].map((t): Vec2 => [
      Math.cos((t * Math.PI) / 180),
      Math.sin((t * Math.PI) / 180),
    ]);
    const r = pascalLine(hex);
    r.points.forEach((p) => expect(Math.abs(p[2])).toBeLessThan(1e-15));
    expect(r.residual).toBeLessThan(1e-12);
    // The Pascal line is the line at infinity.
    expectSameProjective(r.line, [0, 0, 1]);
  });

  it('two equal points, three on one line, or not six points: RangeError naming hexagon', () => {
    const circle = (t: number): Vec2 => [Math.cos(t), Math.sin(t)];
    expect(() => pascalLine([1, 1, 2, 3, 4, 5].map(circle))).toThrow(
      /^hexagon: points 0 and 1 are the same/,
    );
    expect(() =>
      pascalLine([
        [0, 0],
        [1, 0],
        [2, 0],
        [0, 1],
        [1, 3],
        [4, 4],
      ]),
    ).toThrow(/^hexagon: points 0, 1 and 2 are on one line/);
    expect(() => pascalLine([1, 2, 3].map(circle))).toThrow(/^hexagon must be 6 points/);
    expect(() => pascalLine('nope' as unknown as Vec2[])).toThrow(RangeError);
  });
});

describe('polar and brianchonPoint (Fig 4)', () => {
  it('the polar of a point on the conic is its tangent there (the derivative of the parametrisation)', () => {
    const rnd = random(2);
    for (let n = 0; n < 300; n++) {
      const conic = randomConic(rnd, (['ellipse', 'parabola', 'hyperbola'] as const)[n % 3]!);
      const t = rnd() * 3 - 1.5 + (conic.kind === 'hyperbola' ? 0 : 0.01);
      const p = conic.at(t);
      const h = 1e-6;
      const [p1, p2] = [conic.at(t - h), conic.at(t + h)];
      const tangentDir: Vec2 = [p2[0] - p1[0], p2[1] - p1[1]];
      const l = polar(conic.coef as never, [p[0], p[1], 1]);
      // Through p, and perpendicular to its normal (a, b).
      expect(Math.abs(l[0] * p[0] + l[1] * p[1] + l[2]) / Math.hypot(l[0], l[1])).toBeLessThan(
        1e-9 * (1 + Math.hypot(...p)),
      );
      expect(
        Math.abs(l[0] * tangentDir[0] + l[1] * tangentDir[1]) /
          Math.hypot(l[0], l[1]) /
          Math.hypot(...tangentDir),
      ).toBeLessThan(1e-6);
    }
  });

  it('the diagonals of 1,000 random circumscribed hexagons meet in one point (residual ≤ 1e-9)', () => {
    const rnd = random(3);
    for (let n = 0; n < 1000; n++) {
      const conic = randomConic(rnd, (['ellipse', 'parabola', 'hyperbola'] as const)[n % 3]!);
      const [from, to] = conic.kind === 'ellipse' ? [0, 2 * Math.PI - 0.1] : [-2, 2];
      const ts = sixParameters(rnd, from, to, 0.08);
      const touching = ts.map((t) => conic.at(t));
      const r = brianchonPoint(conic.coef as never, touching);
      expect(r.residual).toBeLessThanOrEqual(1e-9);
      // Each vertex is on its two tangents, found here as lines through the touching points.
      r.vertices.forEach((v, i) => {
        const l = polar(conic.coef as never, [...touching[i]!, 1] as Vec3);
        expect(Math.abs(l[0] * v[0] + l[1] * v[1] + l[2] * v[2])).toBeLessThan(1e-9);
      });
      // Independently: the vertices' diagonals by Cramer's rule, when all are finite.
      const fin = r.vertices.map((v) =>
        Math.abs(v[2]) > 1e-3 ? ([v[0] / v[2], v[1] / v[2]] as Vec2) : null,
      );
      if (fin.every((v) => v && Math.hypot(...v) < 1e3)) {
        const [v0, v1, v2, v3, v4, v5] = fin as Vec2[];
        const x = meet2(v0!, v3!, v1!, v4!);
        if (x && Math.hypot(...x) < 1e3) {
          expect(offLine(v2!, v5!, x)).toBeLessThan(1e-6);
        }
      }
    }
  });

  it('a touching point off the conic, or a degenerate conic: RangeError naming it', () => {
    const circle: [number, number, number, number, number, number] = [1, 0, 1, 0, 0, -1];
    const six = [0, 1, 2, 3, 4, 5].map((t): Vec2 => [Math.cos(t), Math.sin(t)]);
    expect(() => brianchonPoint(circle, [...six.slice(0, 5), [1.01, 0]])).toThrow(
      /^touching\[5\] is not on the conic/,
    );
    expect(() => brianchonPoint(circle, [six[0]!, six[0]!, ...six.slice(2)])).toThrow(
      /^touching: points 0 and 1/,
    );
    expect(() => brianchonPoint([1, 0, -1, 0, 0, 0], six)).toThrow(/^conic: a degenerate conic/);
    expect(() => polar([0, 0, 0, 0, 0, 0], [1, 0, 1])).toThrow(/^conic/);
  });
});

describe('crossRatio', () => {
  it('(A, B; C, D) of 0, 1, 2, 3 on a line is 4/3', () => {
    expectClose(crossRatio([0, 0], [1, 1], [2, 2], [3, 3]), (2 * 2) / (1 * 3));
  });

  it('is unchanged by 1,000 random central projections (Eq 1), though lengths change', () => {
    const rnd = random(4);
    for (let n = 0; n < 1000; n++) {
      // A random line in space, in front of a random viewer looking along +z.
      const o: Vec3 = [rnd() * 4 - 2, rnd() * 4 - 2, 3 + rnd() * 3];
      const dir: Vec3 = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
      const ts = [0, 1, 2, 3].map(() => rnd() * 2 - 1).sort((x, y) => x - y);
      if (ts.some((t, i) => i > 0 && t - ts[i - 1]! < 0.05)) continue;
      const points3 = ts.map((t): Vec3 => [
        o[0] + t * dir[0],
        o[1] + t * dir[1],
        o[2] + t * dir[2],
      ]);
      const d = 0.5 + rnd() * 2;
      const picture = points3.map((p): Vec2 => [(d * p[0]) / p[2], (d * p[1]) / p[2]]);
      const [a, b, c, e] = ts as [number, number, number, number];
      const expected = ((c - a) * (e - b)) / ((c - b) * (e - a));
      const got = crossRatio(...(picture as [Vec2, Vec2, Vec2, Vec2]));
      expect(Math.abs(got - expected)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(expected)));
    }
  });

  it('four points not on one line, or two equal: RangeError', () => {
    expect(() => crossRatio([0, 0], [1, 0], [2, 0], [3, 0.1])).toThrow(/one line/);
    expect(() => crossRatio([0, 0], [1, 0], [1, 0], [3, 0])).toThrow(/b and c are the same point/);
    expect(() => crossRatio([0, 0], [1, 0], [2, 0], [NaN, 0] as unknown as Vec2)).toThrow(
      /^d must be a point/,
    );
  });
});

describe('desargues', () => {
  it('triangles in perspective from a point are in perspective from a line, and not otherwise', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 8, maxLength: 8 }),
        fc.array(fc.double({ min: 0.3, max: 2.5, noNaN: true }), { minLength: 3, maxLength: 3 }),
        ([ox, oy, ax, ay, bx, by, cx, cy], ks) => {
          const O: Vec2 = [ox!, oy!];
          const tri: [Vec2, Vec2, Vec2] = [
            [ax!, ay!],
            [bx!, by!],
            [cx!, cy!],
          ];
          const area =
            (tri[1][0] - tri[0][0]) * (tri[2][1] - tri[0][1]) -
            (tri[1][1] - tri[0][1]) * (tri[2][0] - tri[0][0]);
          if (Math.abs(area) < 0.3 || tri.some((p) => Math.hypot(p[0] - O[0], p[1] - O[1]) < 0.3))
            return;
          if (
            ks.some((k, i) => i > 0 && Math.abs(k - ks[i - 1]!) < 0.1) ||
            ks.some((k) => Math.abs(k - 1) < 0.1)
          )
            return;
          const image = tri.map((p, i): Vec2 => [
            O[0] + ks[i]! * (p[0] - O[0]),
            O[1] + ks[i]! * (p[1] - O[1]),
          ]) as [Vec2, Vec2, Vec2];
          const imArea =
            (image[1][0] - image[0][0]) * (image[2][1] - image[0][1]) -
            (image[1][1] - image[0][1]) * (image[2][0] - image[0][0]);
          if (Math.abs(imArea) < 0.05) return;
          const r = desargues(tri, image);
          expect(r.centreResidual).toBeLessThan(1e-9);
          expect(r.axisResidual).toBeLessThan(1e-9);
          expectSameProjective(r.centre, [O[0], O[1], 1], 1e-7);
          // Break it: move A′ off its ray; both break together.
          const broken: [Vec2, Vec2, Vec2] = [
            [
              image[0][0] + (0.7 * (tri[0][1] - O[1])) / 3,
              image[0][1] - (0.7 * (tri[0][0] - O[0])) / 3,
            ],
            image[1],
            image[2],
          ];
          const b = desargues(tri, broken);
          expect(b.centreResidual > 1e-6).toBe(b.axisResidual > 1e-6);
        },
      ),
      { numRuns: 300, seed: 5 },
    );
  });

  it('degenerate triangles or shared corners: RangeError naming the triangle', () => {
    const t: [Vec2, Vec2, Vec2] = [
      [0, 0],
      [1, 0],
      [0, 1],
    ];
    expect(() =>
      desargues(
        [
          [0, 0],
          [1, 1],
          [2, 2],
        ],
        t,
      ),
    ).toThrow(/^first: its corners are on one line/);
    expect(() =>
      desargues(t, [
        [0, 0],
        [2, 0],
        [0, 3],
      ]),
    ).toThrow(/^second: corner 0/);
    expect(() =>
      desargues(t, [
        [0, 0],
        [0, 0],
        [0, 3],
      ] as never),
    ).toThrow(/^second: points 0 and 1/);
  });
});

describe('conicKindOf (note 13)', () => {
  it('names the kind of every standard conic, and degenerate pairs of lines', () => {
    expect(conicKindOf([1, 0, 1, 0, 0, -1])).toBe('ellipse');
    expect(conicKindOf([1, 0, 0, 0, -1, 0])).toBe('parabola');
    expect(conicKindOf([1, 0, -1, 0, 0, -1])).toBe('hyperbola');
    expect(conicKindOf([1, 0, -1, 0, 0, 0])).toBe('degenerate');
    expect(conicKindOf([0, 1, 0, 0, 0, 0])).toBe('degenerate');
    expect(() => conicKindOf([0, 0, 0, 0, 0, 0])).toThrow(RangeError);
  });

  it('the image of a circle: ellipse in front of the eye’s plane, parabola touching it, hyperbola crossing it', () => {
    // A circle of radius 1 lying flat 1 below the eye (normal +y), its centre at depth z0.
    const kind = (z0: number): string =>
      conicKindOf(conicImage([0.3, -1, z0], [0, 1, 0], 1).coefficients);
    expect(kind(3)).toBe('ellipse');
    expect(kind(1.001)).toBe('ellipse');
    expect(kind(1)).toBe('parabola');
    expect(kind(0.999)).toBe('hyperbola');
    expect(kind(0)).toBe('hyperbola');
    expect(kind(-0.5)).toBe('hyperbola');
    // A wheel standing beside the painter, half behind the eye's plane (normal +x).
    expect(conicKindOf(conicImage([2, 0, 0.2], [1, 0, 0], 0.5).coefficients)).toBe('hyperbola');
    // Touching: the circle turned 40° about x, its nearest point on z = 0.
    fc.assert(
      fc.property(
        fc.double({ min: 0.2, max: 1.2, noNaN: true }),
        fc.double({ min: 0.5, max: 2, noNaN: true }),
        (tilt, r) => {
          const n: Vec3 = [0, Math.cos(tilt), Math.sin(tilt)];
          // In-plane direction of steepest depth: e = (0, −sin, cos); nearest point c − r e has z = 0.
          const c: Vec3 = [0.4, -1 + r * -Math.sin(tilt), r * Math.cos(tilt)];
          expect(conicKindOf(conicImage(c, n, r).coefficients)).toBe('parabola');
        },
      ),
      { numRuns: 100, seed: 6 },
    );
  });
});

describe('the Riemann sphere (note 14)', () => {
  it('sends the centre to the south pole, the unit circle to the equator, far points towards N', () => {
    expectClose(toRiemannSphere([0, 0]), [0, 0, -1]);
    expectClose(toRiemannSphere([0.6, 0.8]), [0.6, 0.8, 0], 1e-15);
    const far = toRiemannSphere([3e200, -4e200]);
    expectClose(far, [0, 0, 1], 1e-15);
    expect(far.every(Number.isFinite)).toBe(true);
  });

  it('round-trips, and every image is on the unit sphere', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        (x, y) => {
          const s = toRiemannSphere([x, y]);
          expect(Math.abs(Math.hypot(...s) - 1)).toBeLessThan(1e-15);
          const back = fromRiemannSphere(s);
          expect(Math.hypot(back[0] - x, back[1] - y)).toBeLessThanOrEqual(
            1e-12 * Math.max(1, Math.hypot(x, y)) ** 2,
          );
        },
      ),
      { numRuns: 2000, seed: 7 },
    );
  });

  it('lines become circles through N: their images and N are coplanar', () => {
    const rnd = random(8);
    for (let n = 0; n < 200; n++) {
      const p: Vec2 = [rnd() * 6 - 3, rnd() * 6 - 3];
      const d: Vec2 = [rnd() * 2 - 1, rnd() * 2 - 1];
      const q = [-2, -0.5, 1, 4].map((t) => toRiemannSphere([p[0] + t * d[0], p[1] + t * d[1]]));
      const N: Vec3 = [0, 0, 1];
      // det of (q1 − N, q2 − N, q3 − N) and of (q1 − N, q2 − N, q4 − N) vanish.
      const sub = (a: Vec3): Vec3 => [a[0] - N[0], a[1] - N[1], a[2] - N[2]];
      const [a, b, c, e] = q.map(sub) as [Vec3, Vec3, Vec3, Vec3];
      const det = (x: Vec3, y: Vec3, z: Vec3): number =>
        x[0] * (y[1] * z[2] - y[2] * z[1]) -
        x[1] * (y[0] * z[2] - y[2] * z[0]) +
        x[2] * (y[0] * z[1] - y[1] * z[0]);
      expect(Math.abs(det(a, b, c))).toBeLessThan(1e-12);
      expect(Math.abs(det(a, b, e))).toBeLessThan(1e-12);
    }
  });

  it('N itself, or a point off the sphere: RangeError naming s', () => {
    expect(() => fromRiemannSphere([0, 0, 1])).toThrow(/^s is the north pole/);
    expect(() => fromRiemannSphere([0, 0, 1.1])).toThrow(/^s must be a point of the unit sphere/);
    expect(() => toRiemannSphere([Infinity, 0] as unknown as Vec2)).toThrow(/^p must be a point/);
    expectClose(fromRiemannSphere([0, 0, -1]), [0, 0]);
  });
});

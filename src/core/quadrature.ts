/**
 * Adaptive Gauss–Kronrod (7-point Gauss, 15-point Kronrod) quadrature for smooth integrands
 * on a finite interval. Nodes and weights are QUADPACK's.
 */
import { QUADRATURE_RELATIVE_TOLERANCE } from './tolerance';

const XGK = [
  0.9914553711208126, 0.9491079123427585, 0.8648644233597691, 0.7415311855993945,
  0.5860872354676911, 0.4058451513773972, 0.20778495500789848, 0,
];
const WGK = [
  0.022935322010529224, 0.06309209262997856, 0.10479001032225019, 0.14065325971552592,
  0.1690047266392679, 0.19035057806478542, 0.20443294007529889, 0.20948214108472782,
];
/** Gauss weights of the nodes XGK[1], XGK[3], XGK[5], XGK[7]. */
const WG = [0.1294849661688697, 0.27970539148927664, 0.3818300505051189, 0.4179591836734694];

/** One G7K15 estimate on [a, b]: the Kronrod value and |Kronrod − Gauss|. */
export function gaussKronrod15(f: (x: number) => number, a: number, b: number): [number, number] {
  const centre = (a + b) / 2;
  const half = (b - a) / 2;
  const fc = f(centre);
  let kronrod = fc * WGK[7]!;
  let gauss = fc * WG[3]!;
  for (let n = 0; n < 7; n++) {
    const dx = half * XGK[n]!;
    const pair = f(centre - dx) + f(centre + dx);
    kronrod += WGK[n]! * pair;
    if (n % 2 === 1) gauss += WG[(n - 1) / 2]! * pair;
  }
  return [kronrod * half, Math.abs((kronrod - gauss) * half)];
}

/**
 * ∫ₐᵇ f(x) dx by adaptive bisection until the error estimate is below `relTol`·|∫| (or an
 * absolute floor). f is evaluated only strictly inside [a, b].
 */
export function integrate(
  f: (x: number) => number,
  a: number,
  b: number,
  relTol = QUADRATURE_RELATIVE_TOLERANCE,
): number {
  const maxIntervals = 4000;
  type Piece = { a: number; b: number; value: number; error: number };
  const first = gaussKronrod15(f, a, b);
  const pieces: Piece[] = [{ a, b, value: first[0], error: first[1] }];
  let total = first[0];
  let error = first[1];
  while (pieces.length < maxIntervals && error > Math.max(relTol * Math.abs(total), 1e-300)) {
    // Split the piece with the largest error.
    let worst = 0;
    for (let i = 1; i < pieces.length; i++) if (pieces[i]!.error > pieces[worst]!.error) worst = i;
    const p = pieces[worst]!;
    const mid = (p.a + p.b) / 2;
    if (mid <= p.a || mid >= p.b) break; // interval cannot shrink further
    const left = gaussKronrod15(f, p.a, mid);
    const right = gaussKronrod15(f, mid, p.b);
    pieces.splice(
      worst,
      1,
      { a: p.a, b: mid, value: left[0], error: left[1] },
      { a: mid, b: p.b, value: right[0], error: right[1] },
    );
    total += left[0] + right[0] - p.value;
    error += left[1] + right[1] - p.error;
  }
  // Re-sum to shed the drift of the running total.
  return pieces.reduce((s, p) => s + p.value, 0);
}

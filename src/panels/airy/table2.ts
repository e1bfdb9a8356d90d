/**
 * Table 2 of the article (§4, W13): the misrepresentation ∫₀^θmax Q sin θ dθ of Eq 26 and of
 * its perturbations, as printed, for the airy panel to compute live beside each row.
 */

/** Table 2 of the article: θmax (degrees), perturbation (a, n, with n as in the `perturb` key), printed value. */
export const TABLE2: readonly {
  readonly label: string;
  readonly thetaMax: number;
  readonly perturb: readonly [number, number];
  readonly printed: string;
}[] = [
  { label: 'h = 0, θmax = 1', thetaMax: 180 / Math.PI, perturb: [0, 1], printed: '0.007260' },
  { label: 'h = 0, θmax = π/2', thetaMax: 90, perturb: [0, 2], printed: '0.13325' },
  { label: 'h = 0, θmax = 3π/4', thetaMax: 135, perturb: [0, 3], printed: '3.0601' },
  { label: '−0.005 sin πθ', thetaMax: 180 / Math.PI, perturb: [-0.005, 1], printed: '0.007347' },
  { label: '+0.01 sin πθ', thetaMax: 180 / Math.PI, perturb: [0.01, 1], printed: '0.007608' },
  { label: '−0.002 sin 4θ', thetaMax: 90, perturb: [-0.002, 2], printed: '0.13329' },
  { label: '+0.005 sin 4θ', thetaMax: 90, perturb: [0.005, 2], printed: '0.13349' },
  { label: '−0.01 sin 4θ, 3π/4', thetaMax: 135, perturb: [-0.01, 3], printed: '3.0617' },
  { label: '+0.01 sin 4θ, 3π/4', thetaMax: 135, perturb: [0.01, 3], printed: '3.0617' },
];

/** Significant digits as printed in Table 2 (the printed string's own precision). */
export function likePrinted(value: number, printed: string): string {
  const digits = printed.replace(/^0\.0*/, '').replace('.', '').length;
  return value.toPrecision(digits);
}

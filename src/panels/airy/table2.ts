/**
 * Table 2 of the article (§4, W13): the misrepresentation ∫₀^θmax Q sin θ dθ of Eq 26 and of
 * its perturbations, as printed, computed live beside each row (a button loads the row's
 * state), and downloadable as CSV or LaTeX for a worksheet.
 */
import { airyMisrepresentation } from '../../core';
import type { StateInput } from '../../state';
import { attempt } from '../controls';
import { h } from '../panel';
import type { TableText } from '../worksheet';
import { downloadButtons } from '../downloads';
import { DEG } from '../../core/units';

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

/** Table 2 as a table of the panel, with its downloads. */
export function createTable2(
  set: (input: StateInput) => unknown,
  report: (m: string | null) => void,
): HTMLElement {
  const rows = h('tbody');
  const table = h(
    'table',
    { class: 'table2', 'data-readout': 'table2' },
    h(
      'caption',
      { class: 'visually-hidden' },
      'Table 2: the misrepresentation for each of the article’s perturbations, as printed and as computed now',
    ),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', {}, 'Table 2 row'),
        h('th', {}, 'printed'),
        h('th', {}, 'computed now'),
        h('th', {}, ''),
      ),
    ),
    rows,
  );
  /** Table 2 as printed and as computed, for a worksheet. */
  const table2Text = (): TableText => ({
    caption:
      'Table 2: the misrepresentation of Airy’s projection (Eq 26) under each perturbation, as printed and as computed now',
    head: ['row', 'printed', 'computed'],
    rows: TABLE2.map((row, i) => [row.label, row.printed, computedCells[i]!.textContent ?? '']),
  });
  const computedCells: HTMLElement[] = [];
  for (const row of TABLE2) {
    const value = airyMisrepresentation(row.thetaMax * DEG, {
      ...(row.perturb[0]
        ? {
            perturbation: (t: number) =>
              row.perturb[0] * Math.sin((row.perturb[1] * Math.PI * t) / (row.thetaMax * DEG)),
          }
        : {}),
    });
    const button = h('button', { type: 'button', 'data-table2': row.label }, 'show');
    button.addEventListener('click', () =>
      attempt(
        () =>
          set({
            thetaMax: row.thetaMax,
            perturb: row.perturb as [number, number],
            perturbShape: 'sine',
            balance: 0,
          }),
        report,
      ),
    );
    rows.append(
      h(
        'tr',
        {},
        h('td', {}, row.label),
        h('td', {}, row.printed),
        (computedCells[computedCells.length] = h(
          'td',
          { 'data-computed': row.label },
          likePrinted(value, row.printed),
        )),
        h('td', {}, button),
      ),
    );
  }

  return h(
    'div',
    { class: 'table2-wrap' },
    table,
    downloadButtons(
      'Table 2 for a worksheet',
      [
        [
          'Table 2 as CSV',
          'table2-csv',
          async () => {
            // The worksheet code is loaded when it is first asked for (the airy panel is light).
            const w = await import('../worksheet');
            w.download('table2.csv', w.tableToCsv(table2Text()), 'text/csv');
          },
        ],
        [
          'as LaTeX',
          'table2-latex',
          async () => {
            const w = await import('../worksheet');
            w.download('table2.tex', w.tableToLatex(table2Text()), 'application/x-tex');
          },
        ],
      ],
      report,
    ),
  );
}

/**
 * The picture sphere's family on Airy's own measure (§1, §4, note 12): a table of ∫ Q sin θ dθ
 * for every azimuthal map at the panel's θmax (derived.comparison), live as θmax is dragged, the
 * least marked. It sits in a section folded until the reader opens it, built on first opening:
 * the panel's first paint and its size stay as they were.
 */
import type { ComparisonRow } from '../../state';
import { projectionMisrepresentation } from '../../core';
import { rangeMessage } from '../../state';
import type { Series } from '../../render/plot';
import { LinePlot } from '../../render/plot';
import { h } from '../panel';

/** Each row's name and r(θ), in words a reader can say. */
const NAMES: Record<ComparisonRow['projection'], readonly [string, string]> = {
  linear: ['linear perspective (gnomonic)', 'tan θ'],
  stereographic: ['stereographic (angles kept)', '2 tan(θ/2)'],
  equidistant: ['equidistant (distances from the centre kept)', 'θ'],
  'equal-area': ['Lambert’s equal-area (areas kept)', '2 sin(θ/2)'],
  orthographic: ['orthographic (the sphere from afar)', 'sin θ'],
  airy: ['Airy, the panel’s β (Eq 26 at β = 0)', 'Eq 26'],
  'airy-balanced': ['Airy balanced over the whole cap (β = θmax)', 'Airy 1861'],
};

export interface MapComparison {
  readonly element: HTMLElement;
  /**
   * Shows the rows for θmax (degrees) if the section is open; else keeps how to get them, for
   * when it opens (they cost seven integrals: none while it is folded).
   */
  update(rows: () => readonly ComparisonRow[], thetaMax: number): void;
  dispose(): void;
}

/** The totals' curves against θmax: each map's own, and Airy's balanced at β = θmax. */
const CURVES: readonly (readonly [ComparisonRow['projection'], string, string?])[] = [
  ['linear', '#d1432f', '6 4'],
  ['stereographic', '#7b3fb5'],
  ['equidistant', '#2f6fd6'],
  ['equal-area', '#1e8449'],
  ['orthographic', '#b8860b'],
  ['airy', '#555555', '2 3'],
  ['airy-balanced', '#111111'],
];

/** ∫₀^θmax Q sin θ dθ of a comparison row's map at θmax (radians); NaN where it diverges or ends. */
function totalAt(kind: ComparisonRow['projection'], thetaMax: number): number {
  try {
    const v =
      kind === 'airy-balanced'
        ? projectionMisrepresentation('airy', thetaMax, thetaMax)
        : projectionMisrepresentation(kind, thetaMax);
    return Number.isFinite(v) ? v : NaN;
  } catch (e) {
    // Beyond the map's edge (orthographic past 90°): no point.
    rangeMessage(e);
    return NaN;
  }
}

/** Table 2's three edges, as presets (state/presets.ts). */
const EDGES: readonly (readonly [string, string])[] = [
  ['compare-1', 'θmax = 1 rad'],
  ['compare-90', 'θmax = π/2'],
  ['compare-135', 'θmax = 3π/4'],
];

/** `usePreset` applies one of Table 2's edges (a preset name) to the panel's state. */
export function createMapComparison(usePreset: (name: string) => void): MapComparison {
  const details = h(
    'details',
    { class: 'figures map-comparison', 'data-section': 'map-comparison' },
    h('summary', {}, 'The whole family of maps on Airy’s measure (§1, §4, note 12)'),
  );
  let body: HTMLTableSectionElement | null = null;
  let plot: LinePlot | null = null;
  let curves: Series[] | null = null;
  let caption: HTMLElement | null = null;
  let last: { rows: () => readonly ComparisonRow[]; thetaMax: number } | null = null;

  const build = (): void => {
    body = h('tbody');
    caption = h('p', { class: 'readout-text', 'data-readout': 'comparison-lead' });
    const edges = h(
      'div',
      { class: 'buttons presets', role: 'group', 'aria-label': 'Table 2’s edges' },
      ...EDGES.map(([name, label]) => {
        const b = h('button', { type: 'button', 'data-preset': name }, label);
        b.addEventListener('click', () => usePreset(name));
        return b;
      }),
    );
    plot = new LinePlot({
      title:
        '∫ Q sin θ dθ against the edge of the map θmax, for each map (Eq 23–24; the dots: the panel’s θmax)',
      xLabel: 'θmax (radians)',
      yLabel: '∫ Q sin θ dθ',
      xDomain: [0, 2.4],
      yDomain: [0, 0.6],
    });
    details.append(
      edges,
      caption,
      h(
        'div',
        { class: 'table-scroll' },
        h(
          'table',
          { class: 'table2 comparison', 'data-readout': 'comparison' },
          h(
            'caption',
            { class: 'visually-hidden' },
            'Airy’s misrepresentation of each map of the sphere of directions at the panel’s θmax',
          ),
          h(
            'thead',
            {},
            h('tr', {}, h('th', {}, 'map'), h('th', {}, 'r(θ)'), h('th', {}, '∫ Q sin θ dθ')),
          ),
          body,
        ),
      ),
      plot.element,
      h(
        'p',
        { class: 'erratum', 'data-readout': 'note12' },
        'The article places Eq 26 among the cartographers’ maps; on its own measure two of them do better. At θmax = 1 rad, π/2 and 3π/4 the equidistant map (r = θ) and Lambert’s equal-area map both misrepresent less than Eq 26 (at 1 rad, 0.00488 and 0.00492 against 0.00726). What balances best is Airy’s 1861 formula with its balance radius at the edge shown (β = θmax), which beats every map here: 0.002604 at 1 rad. Table 2’s perturbations all vanish at θmax, so they hold the edge fixed and cannot find this (note 7); the “balance of errors” belongs to Airy’s formula, not to Eq 26 as printed (note 12).',
      ),
    );
  };

  const fill = (): void => {
    if (!body || !caption || !last) return;
    const rows = last.rows();
    const { thetaMax } = last;
    const totals = rows.map((r) => r.total).filter((t): t is number => t !== null);
    const least = Math.min(...totals);
    body.replaceChildren(
      ...rows.map((r) => {
        const [name, radius] = NAMES[r.projection];
        const best = r.total === least;
        return h(
          'tr',
          { 'data-projection': r.projection, ...(best ? { class: 'best' } : {}) },
          h('th', { scope: 'row' }, name),
          h('td', {}, radius),
          h(
            'td',
            {},
            r.total === null
              ? r.projection === 'linear'
                ? '∞ (r runs off at 90°)'
                : '— (the map ends at 90°)'
              : `${r.total.toPrecision(4)}${best ? ' (least)' : ''}`,
          ),
        );
      }),
    );
    if (plot) {
      // The curves do not change with θmax (Eq 26 is the panel's β = 0 curve): made once.
      curves ??= CURVES.map(([kind, color, dash]) => ({
        name: NAMES[kind][0],
        color,
        ...(dash ? { dash } : {}),
        points: Array.from({ length: 48 }, (_, i): [number, number] => {
          const t = 0.05 + (i * (2.4 - 0.05)) / 47;
          return [t, totalAt(kind, t)];
        }),
      }));
      const t = (thetaMax * Math.PI) / 180;
      plot.draw(
        curves,
        CURVES.map(([kind, color]) => ({ x: t, y: totalAt(kind, t), color })).filter(
          (m) => Number.isFinite(m.y) && m.y <= 0.6,
        ),
      );
    }
    caption.textContent = `∫ Q(θ) sin θ dθ from 0 to θmax (Eq 23–24) for each map, at θmax = ${Number(thetaMax.toFixed(2))}° (the panel’s edge of the map; drag θmax above and the table follows).`;
  };

  details.addEventListener('toggle', () => {
    if (!details.open) return;
    if (!body) build();
    fill();
  });

  return {
    element: details,
    update(rows, thetaMax) {
      last = { rows, thetaMax };
      if (details.open) fill();
    },
    dispose() {
      plot?.dispose();
    },
  };
}

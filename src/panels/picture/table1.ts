/**
 * Table 1 (§2.1, W1), live: the corners of the scene with their coordinates in the scene and in
 * the picture (Eq 1), marked in the picture; pointing at a row or a marker highlights both, and
 * the corner in the 3-D scene.
 */
import type { LabStore } from '../../state';
import { overflows } from '../../render/mathScroll';
import { textNumber } from '../../render/tex';
import { h } from '../panel';
import type { TableText } from '../worksheet';
import { downloadButtons } from '../downloads';
import { download, tableToCsv, tableToLatex } from '../worksheet';
import type { PictureFrame } from './svg';
import { svgEl } from './svg';

export interface Table1 {
  readonly element: HTMLElement;
  update(frame: PictureFrame, layer: SVGGElement): void;
  /** The table as drawn last, for a worksheet. */
  text(): TableText;
}

/**
 * Table 1 with, when the viewer has moved or turned, the corners turned into the viewer's frame
 * as well (Eq 5: W3's (1.866, −1, 4.5) → (1.866, −0.518, 4.90) → (0.381, −0.106)).
 */
export function table1Text({ state: s, world, project, toView }: PictureFrame): TableText {
  const moved = s.eye.some((x) => x !== 0) || s.yaw !== 0 || s.pitch !== 0;
  const head = ['corner', 'x', 'y', 'z', ...(moved ? ['x′', 'y′', 'z′'] : []), 'u', 'v'];
  const rows = world.corners.map((c) => {
    const turned = toView(c.p);
    const img = project(turned);
    return [
      c.label,
      ...c.p.map((x) => textNumber(x, 3)),
      ...(moved ? turned.map((x) => textNumber(x, 3)) : []),
      img ? textNumber(img[0], 3) : '—',
      img ? textNumber(img[1], 3) : '—',
    ];
  });
  return {
    caption: moved
      ? 'Table 1 for this viewer: each corner in the scene (x, y, z), turned into the viewer’s frame (x′, y′, z′; Eq 5), and in the picture (u, v; Eq 1)'
      : 'Table 1: corners in the scene (x, y, z) and in the picture (u, v; Eq 1)',
    head,
    rows,
  };
}

export function createTable1(store: LabStore, report: (m: string | null) => void): Table1 {
  const table = h('table', { class: 'table1', 'data-readout': 'table1' });
  let last: TableText = { caption: 'Table 1', head: [], rows: [] };
  const scroller = h(
    'div',
    { class: 'table-scroll', tabindex: '0', role: 'region', 'aria-label': 'Table 1' },
    table,
  );
  // Whether it scrolls, said on screen (the `scrolls` cue of styles.css) and to a screen reader.
  const scrollsNow = (): void => {
    const scrolls = overflows(scroller);
    if (scrolls === scroller.classList.contains('scrolls')) return;
    scroller.classList.toggle('scrolls', scrolls);
    scroller.setAttribute('aria-label', scrolls ? 'Table 1 (scrolls sideways)' : 'Table 1');
  };
  if (typeof ResizeObserver !== 'undefined') {
    const watch = new ResizeObserver(scrollsNow);
    watch.observe(scroller);
    watch.observe(table);
  }
  const element = h(
    'section',
    { class: 'readout table1-section' },
    h('h3', {}, 'Table 1, live: the top of the blue box'),
    // Nine columns do not fit a phone: the table scrolls, and the keyboard can scroll it.
    scroller,
    downloadButtons(
      'Table 1 for a worksheet',
      [
        [
          'Table 1 as CSV',
          'table1-csv',
          () => download('table1.csv', tableToCsv(last), 'text/csv'),
        ],
        [
          'as LaTeX',
          'table1-latex',
          () => download('table1.tex', tableToLatex(last), 'application/x-tex'),
        ],
      ],
      report,
    ),
  );
  return {
    element,
    text: () => last,
    update(frame, layer) {
      const { world, X, Y, project, toView } = frame;
      table.replaceChildren();
      element.hidden = world.corners.length === 0;
      if (!world.corners.length) return;
      last = table1Text(frame);
      table.append(
        h('caption', { class: 'sr-only' }, last.caption),
        h('tr', {}, ...last.head.map((t) => h('th', { scope: 'col' }, t))),
      );
      world.corners.forEach((c, i) => {
        const img = project(toView(c.p));
        const row = h('tr', { 'data-corner': c.id }, ...last.rows[i]!.map((t) => h('td', {}, t)));
        row.addEventListener('pointerenter', () => store.setHover(c.id));
        row.addEventListener('pointerleave', () => store.setHover(null));
        row.addEventListener('click', () => store.setHover(c.id));
        table.append(row);
        if (img)
          layer.append(
            svgEl('circle', {
              cx: X(img[0]),
              cy: Y(img[1]),
              r: 6,
              class: 'corner',
              'data-corner': c.id,
            }),
          );
      });
    },
  };
}

/**
 * Table 1 (§2.1, W1), live: the corners of the scene with their coordinates in the scene and in
 * the picture (Eq 1), marked in the picture; pointing at a row or a marker highlights both, and
 * the corner in the 3-D scene.
 */
import type { LabStore } from '../../state';
import { textNumber } from '../../render/tex';
import { h } from '../panel';
import type { PictureFrame } from './svg';
import { svgEl } from './svg';

export interface Table1 {
  readonly element: HTMLElement;
  update(frame: PictureFrame, layer: SVGGElement): void;
}

export function createTable1(store: LabStore): Table1 {
  const table = h('table', { class: 'table1', 'data-readout': 'table1' });
  const element = h(
    'section',
    { class: 'readout table1-section' },
    h('h3', {}, 'Table 1, live: the top of the blue box'),
    table,
  );
  return {
    element,
    update({ world, X, Y, project, toView }, layer) {
      table.replaceChildren();
      element.hidden = world.corners.length === 0;
      if (!world.corners.length) return;
      table.append(
        h(
          'caption',
          { class: 'sr-only' },
          'Table 1: corners in the scene (x, y, z) and in the picture (u, v)',
        ),
        h(
          'tr',
          {},
          ...['corner', 'x', 'y', 'z', 'u', 'v'].map((t) => h('th', { scope: 'col' }, t)),
        ),
      );
      for (const c of world.corners) {
        const img = project(toView(c.p));
        const row = h(
          'tr',
          { 'data-corner': c.id },
          h('td', {}, c.label),
          ...c.p.map((x) => h('td', {}, textNumber(x, 3))),
          h('td', {}, img ? textNumber(img[0], 3) : '—'),
          h('td', {}, img ? textNumber(img[1], 3) : '—'),
        );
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
      }
    },
  };
}

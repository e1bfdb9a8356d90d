/**
 * The Cayley table of Q8 (Appendix 3): row x, column y, the product x·y, each element with the
 * article's name beside it. Clicking a cell selects x and y; the product is then worked out in
 * both orders. Arrow keys move between cells.
 */
import type { Q8Element } from '../../core';
import { Q8_ELEMENTS, q8ArticleName, q8Multiply } from '../../core';
import { h } from '../panel';

/** An element as the panel writes it: −i with a true minus sign. */
export const unit = (x: Q8Element): string => x.replace('-', '−');
/** The article's name with superscripts: A³B. */
export const article = (x: Q8Element): string =>
  q8ArticleName(x).replace('2', '²').replace('3', '³');

export interface CayleyTable {
  readonly element: HTMLElement;
  show(x: Q8Element, y: Q8Element): void;
}

export function createCayleyTable(pick: (x: Q8Element, y: Q8Element) => void): CayleyTable {
  const table = h('table', { class: 'cayley', 'data-readout': 'cayley' });
  table.append(
    h(
      'caption',
      {},
      'The Cayley table of the quaternion group: row x times column y. Choose a cell to see the product worked out.',
    ),
  );
  const head = h('tr', {}, h('th', { scope: 'col' }, 'x · y'));
  for (const y of Q8_ELEMENTS)
    head.append(h('th', { scope: 'col' }, unit(y), h('small', {}, ` ${article(y)}`)));
  table.append(h('thead', {}, head));
  const body = h('tbody');
  const cells = new Map<string, HTMLButtonElement>();
  Q8_ELEMENTS.forEach((x, r) => {
    const row = h('tr', {}, h('th', { scope: 'row' }, unit(x), h('small', {}, ` ${article(x)}`)));
    Q8_ELEMENTS.forEach((y, c) => {
      const xy = q8Multiply(x, y);
      const b = h(
        'button',
        {
          type: 'button',
          'data-cell': `${x},${y}`,
          'aria-label': `${unit(x)} times ${unit(y)} is ${unit(xy)}`,
          tabindex: '-1',
        },
        unit(xy),
      );
      b.addEventListener('click', () => pick(x, y));
      b.addEventListener('keydown', (e) => {
        const moves: Record<string, [number, number]> = {
          ArrowUp: [-1, 0],
          ArrowDown: [1, 0],
          ArrowLeft: [0, -1],
          ArrowRight: [0, 1],
        };
        const m = moves[e.key];
        if (!m) return;
        e.preventDefault();
        e.stopPropagation();
        const nr = (r + m[0] + 8) % 8;
        const nc = (c + m[1] + 8) % 8;
        cells.get(`${Q8_ELEMENTS[nr]},${Q8_ELEMENTS[nc]}`)?.focus();
      });
      cells.set(`${x},${y}`, b);
      row.append(h('td', { class: `sign-${xy.startsWith('-') ? 'minus' : 'plus'}` }, b));
    });
    body.append(row);
  });
  table.append(body);
  return {
    element: h('div', { class: 'cayley-wrap' }, table),
    show(x, y) {
      for (const [key, b] of cells) {
        const on = key === `${x},${y}`;
        b.setAttribute('aria-pressed', String(on));
        // One tab stop for the table (the chosen cell); arrows move within it.
        b.tabIndex = on ? 0 : -1;
      }
    },
  };
}

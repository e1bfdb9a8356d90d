/**
 * A list of labelled formulas that a panel redraws often (vanishing points, ellipses): each row
 * is plain words that wrap, then its formula. Rows are kept by id and their formulas patched in
 * place, so a drag re-typesets only what changed, on renderMath's throttle.
 */
import type { Tex } from '../render/katex';
import { renderMath } from '../render/katex';
import { h } from './panel';

export interface FormulaRow {
  readonly id: string;
  readonly label: string;
  readonly tex: Tex;
}

export interface FormulaList {
  readonly element: HTMLElement;
  show(rows: readonly FormulaRow[]): void;
}

export function formulaList(attrs: Record<string, string>, display = false): FormulaList {
  const element = h('ul', { class: 'formula-list', ...attrs });
  const items = new Map<string, { li: HTMLElement; label: HTMLElement; math: HTMLElement }>();
  return {
    element,
    show(rows) {
      const keep = new Set(rows.map((r) => r.id));
      for (const [id, item] of items)
        if (!keep.has(id)) {
          item.li.remove();
          items.delete(id);
        }
      rows.forEach((row, i) => {
        let item = items.get(row.id);
        if (!item) {
          const label = h('span', { class: 'formula-label' });
          const math = h('div', { class: 'math' });
          item = { li: h('li', { 'data-row': row.id }, label, math), label, math };
          items.set(row.id, item);
        }
        if (item.label.textContent !== row.label) item.label.textContent = row.label;
        renderMath(item.math, row.tex, { display });
        if (element.children[i] !== item.li)
          element.insertBefore(item.li, element.children[i] ?? null);
      });
    },
  };
}

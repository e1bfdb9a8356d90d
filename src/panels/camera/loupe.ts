/**
 * The loupe: a magnified copy of what lies under a line's end while it is placed, in a circle
 * at the picture's top corner away from the point. It copies the picture's layers when shown
 * (without their names and hooks) and follows the point as it moves.
 */
import { svgEl } from '../panel';
import type { CameraFrame } from './frame';

/** SVG units across the loupe: about four times larger than the picture at its default size. */
const SPAN = 60;

export interface Loupe {
  show(x: number, y: number, frame: CameraFrame | null): void;
  hide(): void;
  /** Copies the layers again after a redraw, if the loupe is showing. */
  refresh(frame: CameraFrame): void;
}

export function createLoupe(wrap: HTMLElement, sources: () => readonly SVGGElement[]): Loupe {
  const loupe = svgEl('svg', { class: 'loupe', 'aria-hidden': 'true' });
  const content = svgEl('g');
  const crossH = svgEl('line', { class: 'loupe-cross' });
  const crossV = svgEl('line', { class: 'loupe-cross' });
  loupe.append(content, crossH, crossV);
  wrap.append(loupe);
  let at: { x: number; y: number } | null = null;
  const set = (el: SVGElement, attrs: Record<string, number>): void => {
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  };
  const show = (x: number, y: number, frame: CameraFrame | null): void => {
    at = { x, y };
    content.replaceChildren(...sources().map((g) => g.cloneNode(true)));
    // A picture only: none of the originals' names or hooks.
    for (const el of content.querySelectorAll('title')) el.remove();
    for (const el of content.querySelectorAll('[data-line], [data-extension], [data-photo]'))
      for (const a of ['data-line', 'data-extension', 'data-photo', 'data-dir'])
        el.removeAttribute(a);
    loupe.setAttribute('viewBox', `${x - SPAN / 2} ${y - SPAN / 2} ${SPAN} ${SPAN}`);
    set(crossH, { x1: x - SPAN / 2, x2: x + SPAN / 2, y1: y, y2: y });
    set(crossV, { x1: x, x2: x, y1: y - SPAN / 2, y2: y + SPAN / 2 });
    wrap.classList.toggle('loupe-left', frame ? x > frame.width / 2 : false);
    wrap.classList.add('loupe-on');
  };
  return {
    show,
    hide() {
      at = null;
      wrap.classList.remove('loupe-on');
      content.replaceChildren();
    },
    refresh(frame) {
      if (at) show(at.x, at.y, frame);
    },
  };
}

/**
 * How a view is used by touch, said once: on a touch screen a small card over the view shows a
 * finger and arrows with a line of words, until the view is first touched (or for 8 s once on
 * screen). The words are also in the view's description for a screen reader, on every screen.
 * Once a page has shown the hint of one view, the others show theirs only until that view is
 * touched: a reader learns it once.
 */

/** What a finger does on a 3-D view (the contract of fingers.ts), in words. */
export const TOUCH_WORDS =
  'By touch: drag sideways to turn, then any way; press and hold, then drag, to move up and down; two fingers pinch to zoom; a swipe up or down scrolls the page.';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** A finger with a two-headed arrow across it: "drag sideways". */
function glyph(): SVGSVGElement {
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('viewBox', '0 0 40 24');
  svg.setAttribute('width', '40');
  svg.setAttribute('height', '24');
  svg.setAttribute('aria-hidden', 'true');
  const path = (d: string, cls: string): void => {
    const p = document.createElementNS(SVG_NS, 'path');
    p.setAttribute('d', d);
    p.setAttribute('class', cls);
    svg.append(p);
  };
  path('M4 8h32M4 8l5-4M4 8l5 4M36 8l-5-4M36 8l-5 4', 'touch-hint-arrow');
  path('M20 13a3 3 0 0 1 3 3v6h-6v-6a3 3 0 0 1 3-3z', 'touch-hint-finger');
  return svg;
}

let touchedOnce = false;

/** Puts the hint over `view` (a positioned element) on a touch screen. Returns its remover. */
export function showTouchHint(
  view: HTMLElement,
  words = 'Drag sideways to turn or orbit · hold, then drag any way · pinch to zoom',
): () => void {
  if (typeof matchMedia !== 'function' || !matchMedia('(any-pointer: coarse)').matches)
    return () => {};
  const card = document.createElement('p');
  card.className = 'touch-hint';
  card.setAttribute('aria-hidden', 'true');
  card.append(glyph(), document.createTextNode(words));
  view.append(card);
  let timer: ReturnType<typeof setTimeout> | undefined;
  const hide = (): void => {
    clearTimeout(timer);
    card.remove();
    view.removeEventListener('pointerdown', touched, true);
    seen?.disconnect();
  };
  const touched = (): void => {
    touchedOnce = true;
    hide();
  };
  view.addEventListener('pointerdown', touched, true);
  // The clock starts when the view is on screen; a reader who has touched a view before sees
  // the others' hints only briefly.
  const seen =
    typeof IntersectionObserver === 'undefined'
      ? null
      : new IntersectionObserver((entries) => {
          if (!entries.some((e) => e.isIntersecting) || timer !== undefined) return;
          timer = setTimeout(hide, touchedOnce ? 3000 : 8000);
        });
  seen?.observe(view);
  return hide;
}

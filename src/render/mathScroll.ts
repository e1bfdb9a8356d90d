/**
 * A formula wider than its box (even in its narrowest form) scrolls sideways, inside a region
 * the keyboard can reach and a screen reader names, with a visible cue (the `scrolls` class).
 */

/** Whether the element's content is wider than its box (beyond a pixel of rounding). */
export const overflows = (element: HTMLElement): boolean =>
  element.scrollWidth > element.clientWidth + 1;

/** A formula wider than its box scrolls, inside a region the keyboard can reach. */
export function markScroller(element: HTMLElement, scrolls: boolean): void {
  if (scrolls === element.classList.contains('scrolls')) return;
  element.classList.toggle('scrolls', scrolls);
  if (scrolls) {
    element.tabIndex = 0;
    element.setAttribute('role', 'region');
    element.setAttribute('aria-label', 'Formula (scrolls sideways)');
  } else {
    element.removeAttribute('tabindex');
    element.removeAttribute('role');
    element.removeAttribute('aria-label');
  }
}

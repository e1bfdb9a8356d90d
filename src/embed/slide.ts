/**
 * Pointing at part of a panel for a tour (`el.spotlight`), and, in presentation mode, showing it
 * as a slide: the part that holds the target is the only part shown, and of it only the target
 * and what the step names beside it (`keep`); if that is still taller than the screen, it takes a
 * smaller form — laid out at its own width, then drawn smaller (CSS `zoom`) — so that no slide
 * ever scrolls.
 */

/** Room left free above and below a slide (CSS px). */
const SLIDE_MARGIN = 28;
/** A slide is never drawn smaller than this: below it, type on a projector is lost. */
const MIN_SCALE = 0.45;
/**
 * Narrower than this (a phone), a slide is never drawn smaller: its type would be too small to
 * read in the hand, and a finger scrolls it (the card stays in reach at the screen's edge).
 */
const MIN_FIT_WIDTH = 600;
/** Nor on a screen lower than this (a phone held sideways): the card beside it, a finger scrolls. */
const MIN_FIT_HEIGHT = 500;

const slides = new WeakMap<ShadowRoot, ResizeObserver>();

/** A slide drawn at its own size again: no zoom, no width of its own. */
function drawnAsIs(part: HTMLElement): void {
  part.style.removeProperty('zoom');
  part.style.removeProperty('width');
}

/** Clears what `spotlight` marked. */
function clear(root: ShadowRoot): void {
  for (const el of root.querySelectorAll('.spotlight')) el.classList.remove('spotlight');
  for (const el of root.querySelectorAll('.on-slide')) el.classList.remove('on-slide');
  for (const el of root.querySelectorAll('.holds-slide')) el.classList.remove('holds-slide');
  for (const el of root.querySelectorAll<HTMLElement>('.part.slide')) {
    el.classList.remove('slide');
    delete el.dataset.widened;
    drawnAsIs(el);
  }
  slides.get(root)?.disconnect();
  slides.delete(root);
}

function find(root: ShadowRoot, selector: string): Element | null {
  try {
    return root.querySelector(selector);
  } catch {
    return null; // not a valid selector
  }
}

/**
 * Rings the element `selector` names inside `root` and scrolls it into view; marks the part that
 * holds it as the slide, with it and each element of `keep` in that part on the slide (their
 * ancestors hold it). null clears. Returns whether the target was found.
 */
export function spotlightIn(
  host: HTMLElement,
  root: ShadowRoot,
  selector: string | null,
  keep: readonly string[] = [],
): boolean {
  clear(root);
  if (!selector) return true;
  const target = find(root, selector);
  if (!target) return false;
  target.classList.add('spotlight');
  const part = target.closest<HTMLElement>('.part');
  if (part) {
    part.classList.add('slide');
    const shown = [target, ...keep.map((k) => find(root, k))].filter(
      (el): el is Element => !!el && part.contains(el),
    );
    for (const el of shown) {
      el.classList.add('on-slide');
      for (let up = el.parentElement; up && up !== part; up = up.parentElement)
        up.classList.add('holds-slide');
    }
    if (host.hasAttribute('present')) {
      fitSlide(host, part);
      // Typesetting, a figure drawn, the window resized: fitted again.
      const again = new ResizeObserver(() => fitSlide(host, part));
      for (const el of shown) again.observe(el);
      slides.set(root, again);
    }
  }
  const reduce = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
  const fitted = part && host.hasAttribute('present');
  if (fitted) part.scrollIntoView({ behavior: 'auto', block: 'start' });
  else target.scrollIntoView({ behavior: reduce ? 'auto' : 'smooth', block: 'center' });
  return true;
}

/**
 * The scale at which a slide of natural height `height` fits `room`: 1 if it fits as it is,
 * never below MIN_SCALE.
 */
export function slideScale(height: number, room: number): number {
  if (!(height > 0) || !(room > 0)) return 1;
  return Math.max(MIN_SCALE, Math.min(1, room / height));
}

/** Whether something on the slide scrolls sideways (a matrix wider than its column, say). */
function scrollsSideways(part: HTMLElement): boolean {
  for (const el of part.querySelectorAll<HTMLElement>('.on-slide .math, .on-slide .table-scroll'))
    if (el.scrollWidth > el.clientWidth + 1) return true;
  return false;
}

/**
 * Draws the slide `part` so that it fits the window: at scale 1 if it fits as it is; else laid
 * out at its own width (a picture keeps its shape) and drawn smaller; and where something on it
 * would scroll sideways, laid out wider still and drawn smaller to the same width.
 */
function fitSlide(host: HTMLElement, part: HTMLElement): void {
  if (!host.hasAttribute('present') || !part.isConnected) return;
  const zoom = parseFloat(part.style.zoom) || 1;
  const room = part.parentElement?.clientWidth ?? part.getBoundingClientRect().width;
  if (room < MIN_FIT_WIDTH || innerHeight < MIN_FIT_HEIGHT) {
    drawnAsIs(part);
    return;
  }
  let width = part.style.width ? parseFloat(part.style.width) : room;
  // Two steps wider at most: a layout whose columns do not grow with its width gains nothing.
  const widened = Number(part.dataset.widened ?? 0);
  if (widened < 2 && scrollsSideways(part) && room / (width * 1.15) >= MIN_SCALE) {
    width *= 1.15;
    part.dataset.widened = String(widened + 1);
  }
  const height = part.getBoundingClientRect().height / zoom;
  const scale = Math.min(slideScale(height, innerHeight - 2 * SLIDE_MARGIN), room / width);
  if (
    Math.abs(scale - zoom) < 0.005 &&
    Math.abs(width - (parseFloat(part.style.width) || room)) < 1
  )
    return;
  if (scale >= 1 && width <= room) {
    drawnAsIs(part);
    return;
  }
  part.style.width = `${width}px`;
  part.style.zoom = String(scale);
}

/** Presentation ended: every slide drawn at its own size again (the marks stay, unused). */
export function leaveSlides(root: ShadowRoot): void {
  for (const el of root.querySelectorAll<HTMLElement>('.part.slide')) {
    delete el.dataset.widened;
    drawnAsIs(el);
  }
  slides.get(root)?.disconnect();
  slides.delete(root);
}

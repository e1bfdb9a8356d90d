/**
 * Formulas far from the screen keep their MathML (what a screen reader reads, and what a search
 * in the page finds) but not KaTeX's HTML: a big formula's HTML is hundreds of elements (a
 * product of matrices, 600), which the page must style and lay out at every change. When a
 * formula is more than a screen and a half away, its HTML is taken out of the page and a box of
 * exactly its size stands in its place, so nothing moves; the HTML comes back before the formula
 * nears the screen. A parked HTML is still patched when its numbers change (katexSlots.ts), so
 * coming back costs no typesetting.
 */
import { onPageEvent } from './pageEvents';

/** How far from the screen a formula's HTML stays on the page (above and below). */
const MARGIN = '150% 0px';
/** Formulas with fewer elements than this in their HTML are not worth parking. */
const MIN_ELEMENTS = 40;

interface Parked {
  /** KaTeX's HTML, off the page. */
  readonly html: HTMLElement;
  /** The box of its size in its place. */
  readonly stand: HTMLElement;
}

/** Each formula's parked HTML, by the formula's element. */
const parked = new WeakMap<HTMLElement, Parked>();
/** What is observed for each formula (its HTML or its stand), and whose it is. */
const watched = new WeakMap<HTMLElement, HTMLElement>();
const ownerOf = new WeakMap<Element, HTMLElement>();
/** Formulas measured while parked: measured again when they come back. */
const stale = new WeakSet<HTMLElement>();

let isBusy: (element: HTMLElement) => boolean = () => false;
let onReturn: (element: HTMLElement) => void = () => {};

/**
 * How the typesetting tells parking about itself: `busy`, a formula is being typeset or measured
 * (never parked then); `returned`, a formula measured while parked came back (measure it).
 */
export function configureParking(hooks: {
  busy: (element: HTMLElement) => boolean;
  returned: (element: HTMLElement) => void;
}): void {
  isBusy = hooks.busy;
  onReturn = hooks.returned;
}

/** Between `beforeprint` and `afterprint` nothing is parked: a printed page shows every formula. */
let printing = false;
onPageEvent('window', 'beforeprint', () => (printing = true));
onPageEvent('window', 'afterprint', () => (printing = false));

/** Parked formulas, for `parkedCount` and `unparkAll`. */
const all = new Set<HTMLElement>();

/** KaTeX's HTML of a display formula, when it is big enough to park. */
function bigHtml(element: HTMLElement): HTMLElement | null {
  const html = element.querySelector<HTMLElement>('.katex-display > .katex > .katex-html');
  return html && html.getElementsByTagName('*').length >= MIN_ELEMENTS ? html : null;
}

const far =
  typeof IntersectionObserver === 'undefined'
    ? null
    : new IntersectionObserver(
        (entries) => {
          // Every size is read before anything is written: one layout at most.
          const toPark: {
            element: HTMLElement;
            html: HTMLElement;
            height: number;
            width: number;
          }[] = [];
          const toReturn: HTMLElement[] = [];
          for (const entry of entries) {
            const target = entry.target as HTMLElement;
            const element = ownerOf.get(target);
            if (!element || watched.get(element) !== target || !target.isConnected) continue;
            const stands = parked.get(element)?.stand === target;
            if (stands && entry.isIntersecting) toReturn.push(element);
            else if (!stands && !entry.isIntersecting && !printing && !isBusy(element)) {
              // Only a formula that scrolls sideways (mathScroll.ts) is wider than its box: its
              // stand takes its width, so that its scroll bar stays. No other size is read.
              const wide = element.classList.contains('scrolls');
              toPark.push({
                element,
                html: target,
                height: entry.boundingClientRect.height,
                width: wide ? target.scrollWidth : 0,
              });
            }
          }
          for (const element of toReturn) unpark(element);
          for (const { element, html, height, width } of toPark) park(element, html, height, width);
        },
        { rootMargin: MARGIN },
      );

/** Every formula whose HTML or stand is observed: an observer holds its targets alive. */
const observed = new Set<HTMLElement>();

function watch(element: HTMLElement, target: HTMLElement | null): void {
  const before = watched.get(element);
  if (before === target) return;
  if (before) far?.unobserve(before);
  if (!target) {
    watched.delete(element);
    observed.delete(element);
    return;
  }
  watched.set(element, target);
  ownerOf.set(target, element);
  observed.add(element);
  far?.observe(target);
}

/**
 * Lets go of every formula off the page (its panel was removed): no longer parked, no longer
 * observed, so that nothing here keeps its nodes alive.
 */
export function forgetDetachedParked(): void {
  for (const element of [...observed]) {
    if (element.isConnected) continue;
    all.delete(element);
    parked.delete(element);
    watch(element, null);
  }
}

function park(element: HTMLElement, html: HTMLElement, height: number, width: number): void {
  const stand = document.createElement('span');
  stand.className = 'katex-html';
  stand.setAttribute('aria-hidden', 'true');
  stand.dataset.parked = '';
  stand.style.height = `${height}px`;
  if (width) stand.style.width = `${width}px`;
  html.replaceWith(stand);
  parked.set(element, { html, stand });
  all.add(element);
  watch(element, stand);
}

/** Puts a parked formula's HTML back (at once: for measuring, printing, or a test that reads it). */
export function unpark(element: HTMLElement): void {
  const p = parked.get(element);
  if (!p) return;
  parked.delete(element);
  all.delete(element);
  if (p.stand.isConnected) p.stand.replaceWith(p.html);
  watch(element, p.html.isConnected ? p.html : null);
  if (stale.has(element)) {
    stale.delete(element);
    onReturn(element);
  }
}

/**
 * Watches a formula just typeset (or measured: `again`, to be told at once whether it is far)
 * for parking: its old HTML, parked or not, is forgotten when it was typeset anew.
 */
export function watchParking(element: HTMLElement, again = false): void {
  const p = parked.get(element);
  if (p && element.contains(p.stand)) return;
  if (p) {
    parked.delete(element);
    all.delete(element);
  }
  stale.delete(element);
  const html = bigHtml(element);
  // Observed anew, the observer reports at once whether it is far (after being busy, say).
  if (again && html && watched.get(element) === html) watch(element, null);
  watch(element, html);
}

/** Whether a formula's HTML is parked (its sizes then are its stand's, not to be measured). */
export const isParked = (element: HTMLElement): boolean => parked.has(element);

/** Marks a parked formula to be measured when its HTML comes back. */
export function measureOnReturn(element: HTMLElement): void {
  stale.add(element);
}

/** The formula's parked HTML (where patches of its numbers go), or null. */
export const parkedHtml = (element: HTMLElement): HTMLElement | null =>
  parked.get(element)?.html ?? null;

/** Puts every parked HTML back (printing; tests that read the HTML). */
export function unparkAll(): void {
  for (const element of [...all]) unpark(element);
}

// A stand keeps the height its formula had when parked: when fonts arrive (KaTeX's own, whose
// glyphs are not the fallback's size), every parked formula comes back to be laid out with them,
// and is parked again, at its new height, if it is still far from the screen.
onPageEvent('fonts', 'loadingdone', unparkAll);

/** How many formulas have their HTML parked now. */
export const parkedCount = (): number => all.size;

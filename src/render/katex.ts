/**
 * Typesetting readouts with KaTeX (its stylesheet and fonts: ./katexStyles.ts). Readouts that
 * keep changing are typeset on a throttle, within a time budget per frame.
 */
import katex from 'katex';

/**
 * A formula, or the same formula in forms from the widest to the narrowest (a product of
 * matrices in a row, then stacked; equations side by side, then one under another). The first
 * form that fits its box's width is shown; if none does, the last scrolls sideways in a box the
 * keyboard can reach, with a visible cue.
 */
export type Tex = string | readonly string[];

interface Typeset {
  /** The forms, joined: what is shown when nothing changed. */
  key: string;
  forms: readonly string[];
  display: boolean;
  /** The form shown, and the box's width when it was chosen. */
  form: number;
  width: number;
  /** When it was last typeset (performance.now()). */
  at: number;
}

const typeset = new WeakMap<Element, Typeset>();
const pending = new Map<HTMLElement, { forms: readonly string[]; display: boolean }>();
let flushFrame = 0;

/**
 * The shortest time between two typesettings of one readout while its value keeps changing
 * (a drag, an animation): about seven a second, which the eye can still read. The 3-D view
 * beside it follows every frame.
 */
const MATH_INTERVAL_MS = 150;
/** Time per animation frame spent on typesetting readouts that are waiting. */
const FRAME_BUDGET_MS = 4;

/** Chooses again when a box's width changes (a column narrowed, a phone turned). */
const resizes =
  typeof ResizeObserver === 'undefined'
    ? null
    : new ResizeObserver((entries) => {
        for (const entry of entries) {
          const element = entry.target as HTMLElement;
          const last = typeset.get(element);
          if (!last || !element.isConnected) continue;
          if (last.forms.length < 2) {
            // One form (typeset perhaps before it was on the page): only whether it scrolls.
            markScroller(element, element.clientWidth > 0 && overflows(element));
            continue;
          }
          if (Math.abs(element.clientWidth - last.width) < 1) continue;
          typesetNow(element, last.forms, last.display, 0);
        }
      });

/**
 * Elements whose form was chosen by measuring. KaTeX's fonts arrive after the first typesetting,
 * and glyphs change width when they do: every such element chooses again then.
 */
const measured = new Set<HTMLElement>();
/** Elements with one form: only whether they must scroll can change. */
const singles = new Set<HTMLElement>();
let fontsWatched = false;
function refitAll(): void {
  for (const element of [...measured]) {
    const last = typeset.get(element);
    if (!element.isConnected || !last) {
      measured.delete(element);
      continue;
    }
    typesetNow(element, last.forms, last.display, 0);
  }
}
/**
 * Every formula chooses its form again, and whether it scrolls: for a change of type size that
 * no box's width shows (presentation mode, say).
 */
export function refitMath(): void {
  refitAll();
  for (const element of [...singles]) {
    if (!element.isConnected) {
      singles.delete(element);
      continue;
    }
    markScroller(element, element.clientWidth > 0 && overflows(element));
  }
}

function watchFonts(): void {
  if (fontsWatched || typeof document === 'undefined' || !document.fonts) return;
  fontsWatched = true;
  document.fonts.addEventListener('loadingdone', refitAll);
}

const overflows = (element: HTMLElement): boolean => element.scrollWidth > element.clientWidth + 1;

/**
 * Typesets the first of `forms`, from `from` on, that fits the element's width (measured after
 * each); marks the element as a keyboard scroller when even the last does not fit.
 */
function typesetNow(
  element: HTMLElement,
  forms: readonly string[],
  display: boolean,
  from: number,
): void {
  delete element.dataset.pending;
  let form = Math.min(from, forms.length - 1);
  for (;;) {
    katex.render(forms[form]!, element, {
      displayMode: display,
      throwOnError: false,
      trust: false,
      strict: 'ignore',
      output: 'htmlAndMathml',
    });
    if (form === forms.length - 1 || !element.isConnected || !overflows(element)) break;
    form++;
  }
  const width = element.clientWidth;
  typeset.set(element, {
    key: forms.join('\u0000'),
    forms,
    display,
    form,
    width,
    at: performance.now(),
  });
  if (forms.length > 1) {
    resizes?.observe(element);
    measured.add(element);
    watchFonts();
  } else {
    singles.add(element);
    // A formula typeset before it is on the page is measured when it gets its size.
    if (!element.isConnected || width === 0) resizes?.observe(element);
  }
  markScroller(element, element.isConnected && width > 0 && overflows(element));
}

/** A formula wider than its box scrolls, inside a region the keyboard can reach. */
function markScroller(element: HTMLElement, scrolls: boolean): void {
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

/** Typesets waiting readouts, oldest first, within a budget per frame (at least one). */
function flush(): void {
  flushFrame = 0;
  const start = performance.now();
  let done = 0;
  for (const [element, job] of [...pending]) {
    if (!element.isConnected) {
      pending.delete(element);
      continue;
    }
    const last = typeset.get(element)?.at ?? -Infinity;
    if (start - last < MATH_INTERVAL_MS) continue;
    if (done > 0 && performance.now() - start > FRAME_BUDGET_MS) break;
    pending.delete(element);
    typesetNow(element, job.forms, job.display, typeset.get(element)?.form ?? 0);
    done++;
  }
  if (pending.size) flushFrame = requestAnimationFrame(flush);
}

/**
 * Typesets `tex` into `element`, only when it differs from what is already there. A readout
 * that changes again within `MATH_INTERVAL_MS` of its last typesetting waits (marked
 * `data-pending`) and is typeset with its latest value a moment later, within a time budget per
 * frame, so a drag stays fluid; the first change after a pause is typeset at once. Errors show
 * as KaTeX's red source text rather than throwing (throwOnError: false); no \href or \url.
 * Given several forms (`Tex`), it shows the widest that fits.
 */
export function renderMath(
  element: HTMLElement,
  tex: Tex,
  options: { display?: boolean } = {},
): void {
  const display = options.display ?? false;
  const forms = typeof tex === 'string' ? [tex] : tex;
  const last = typeset.get(element);
  if (last?.key === forms.join('\u0000')) {
    if (pending.delete(element)) delete element.dataset.pending;
    return;
  }
  // While a value changes, keep the form chosen last (a narrower one only if it must).
  const from = last && last.forms.length === forms.length ? last.form : 0;
  if (!last || performance.now() - last.at >= MATH_INTERVAL_MS) {
    pending.delete(element);
    typesetNow(element, forms, display, from);
    return;
  }
  pending.set(element, { forms, display });
  element.dataset.pending = '';
  if (!flushFrame) flushFrame = requestAnimationFrame(flush);
}

/** Typesets every waiting readout now (for printing, and for tests that read them). */
export function flushMath(): void {
  for (const [element, job] of [...pending]) {
    pending.delete(element);
    if (element.isConnected)
      typesetNow(element, job.forms, job.display, typeset.get(element)?.form ?? 0);
  }
}

/** The same, strict: throws on any TeX error (for tests of authored formulas). */
export function renderMathStrict(tex: string): string {
  return katex.renderToString(tex, { throwOnError: true, strict: 'error', trust: false });
}

// A change of type size that no box's width shows (presentation mode): choose forms again.
if (typeof window !== 'undefined')
  window.addEventListener('perspective-lab:refit', () => requestAnimationFrame(refitMath));

// A printed page shows every readout with its latest value.
if (typeof window !== 'undefined') window.addEventListener('beforeprint', flushMath);

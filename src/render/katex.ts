/**
 * Typesetting readouts with KaTeX (its stylesheet and fonts: ./katexStyles.ts). What each
 * readout shows is kept in one registry (katexReadouts.ts); when readouts are typeset is
 * katexSchedule.ts's, how each chooses its form katexMeasure.ts's, the MathML after a patch
 * katexMathml.ts's, and formulas far from the screen are parked by katexParking.ts.
 */
import katex from 'katex';
import { counters } from './counters';
import { findSlots, patchSlots, render } from './katexSlots';
import { configureParking, forgetDetachedParked, unparkAll, watchParking } from './katexParking';
import type { Typeset } from './katexReadouts';
import {
  PANEL_REMOVED_EVENT,
  forgetDetached,
  formShown,
  markWaiting,
  readouts,
} from './katexReadouts';
import { FormChooser } from './katexMeasure';
import { mathmlLater, writeMathml } from './katexMathml';
import { MATH_INTERVAL_MS, TypesetSchedule } from './katexSchedule';
import { markScroller, overflows } from './mathScroll';
import { noteChange, pace } from './pace';
import { trackDue, trackPending } from './settle';
import { onPageEvent } from './pageEvents';

/**
 * A formula, or the same formula in forms from the widest to the narrowest (a product of
 * matrices in a row, then stacked; equations side by side, then one under another). The first
 * form that fits its box's width is shown; if none does, the last scrolls sideways in a box the
 * keyboard can reach, with a visible cue.
 */
export type Tex = string | readonly string[];

const schedule = new TypesetSchedule(typesetNow);
const chooser = new FormChooser({
  typesetNow,
  arrive: (element, forms, display, chooseNow) =>
    schedule.arrive(element, forms, display, chooseNow),
  armStill,
});

/**
 * Puts the numbers of `forms` into the formula shown, if it differs from it in numbers alone
 * (patchSlots): a number that got longer has it measured after the frame, and the MathML waits
 * for stillness. Returns false when it must be typeset in full.
 */
function patchNumbers(element: HTMLElement, last: Typeset, forms: readonly string[]): boolean {
  const slots = last.slots;
  const tex = forms[last.form];
  if (!slots || tex === undefined || forms.length !== last.forms.length) return false;
  const patched = patchSlots(slots, tex);
  if (!patched) return false;
  if (patched.grew) chooser.measureAfterFrame(element);
  mathmlLater(slots);
  armStill();
  counters.typeset.patched++;
  last.key = forms.join('\u0000');
  last.forms = forms;
  last.at = performance.now();
  return true;
}

/**
 * How long values must be still before what waits for stillness is done: the MathML of
 * patched formulas, readouts off the screen, and formulas narrowed during a drag.
 */
const STILL_MS = 250;
let stillTimer: ReturnType<typeof setTimeout> | 0 = 0;

/** Does what waits for stillness once nothing has changed for `STILL_MS`. */
function armStill(): void {
  if (stillTimer) clearTimeout(stillTimer);
  stillTimer = setTimeout(whenStill, STILL_MS);
}

function whenStill(): void {
  stillTimer = 0;
  typesetHidden();
  widenNarrowed();
  writeMathml(retypeset);
}

/** Typesets a formula again in the form it shows (its MathML's signs changed). */
function retypeset(element: HTMLElement, last: Typeset): void {
  typesetNow(element, last.forms, last.display, last.form);
}

/**
 * Formulas shown in a narrower form while values changed: a drag keeps the form chosen last,
 * taking a narrower one only when the numbers grow past the box. Once the values are still each
 * chooses from the widest form again, as a fresh page would for the same values.
 */
function widenNarrowed(): void {
  for (const element of [...readouts.narrowed]) {
    readouts.narrowed.delete(element);
    const last = readouts.typeset.get(element);
    if (!last || last.form === 0 || !element.isConnected || readouts.hidden.has(element)) continue;
    typesetNow(element, last.forms, last.display, 0);
  }
}

/**
 * Readouts off the screen wait, marked `data-pending`, while their values keep changing: laying
 * out and painting what nobody sees cost a drag's frames more than the view. Each is typeset
 * when it nears the screen, or once the values are still (so that a screen reader, or a search
 * in the page, finds the latest numbers a moment after a drag).
 */
const nearness =
  typeof IntersectionObserver === 'undefined'
    ? null
    : new IntersectionObserver(
        (entries) => {
          for (const entry of entries) {
            const element = entry.target as HTMLElement;
            readouts.near.set(element, entry.isIntersecting);
            const job = readouts.hidden.get(element);
            if (!entry.isIntersecting || !job) continue;
            readouts.hidden.delete(element);
            typesetNow(element, job.forms, job.display, formShown(element), true);
          }
        },
        { rootMargin: '100px' },
      );

function typesetHidden(): void {
  for (const [element, job] of [...readouts.hidden]) {
    readouts.hidden.delete(element);
    if (element.isConnected) typesetNow(element, job.forms, job.display, formShown(element), true);
    else delete element.dataset.pending;
  }
}

/**
 * Typesets the first of `forms`, from `from` on, that fits the element's width (measured after
 * each); marks the element as a keyboard scroller when even the last does not fit. `live`: the
 * value keeps changing (a drag), so a change of numbers alone is patched in place, and anything
 * else keeps the form shown and is measured after the frame, when reading its width makes the
 * browser lay out nothing more; a form that no longer fits gives way to the next one then.
 * `later`: typeset `forms[from]` and choose after the frame, as for a drag (a formula's first
 * typesetting: reading a width right after it would make the browser lay out the whole page
 * once per formula, hundreds of times while a page of panels loads).
 */
function typesetNow(
  element: HTMLElement,
  forms: readonly string[],
  display: boolean,
  from: number,
  live = false,
  later = false,
): void {
  delete element.dataset.pending;
  const last = readouts.typeset.get(element);
  // A formula still narrow while values change again (its last widening was at a pause when the
  // numbers were long) tries its widest form at the next pause too.
  if (live && from > 0) {
    readouts.narrowed.add(element);
    armStill();
  }
  const same =
    live &&
    last !== undefined &&
    last.display === display &&
    last.forms.length === forms.length &&
    last.width > 0 &&
    element.isConnected;
  if (same && patchNumbers(element, last, forms)) return;
  let form = Math.min(from, forms.length - 1);
  if (same || later) {
    render(element, forms[form]!, display);
    remember(element, forms, display, form, last?.width ?? 0);
    if (element.isConnected) {
      // Until its form is chosen after the frame, a formula wider than its box is clipped, not
      // a region that scrolls without being reachable by the keyboard.
      if (later) element.classList.add('choosing');
      chooser.measureAfterFrame(element, live);
    }
    return;
  }
  for (;;) {
    render(element, forms[form]!, display);
    if (form === forms.length - 1 || !element.isConnected || !overflows(element)) break;
    form++;
  }
  const width = element.clientWidth;
  const shown = element.isConnected && width > 0;
  const scroll = shown ? element.scrollWidth : 0;
  remember(element, forms, display, form, width);
  markScroller(element, shown && scroll > width + 1);
}

function remember(
  element: HTMLElement,
  forms: readonly string[],
  display: boolean,
  form: number,
  width: number,
): void {
  readouts.typeset.set(element, {
    key: forms.join('\u0000'),
    forms,
    display,
    form,
    width,
    at: performance.now(),
    slots: findSlots(element, forms[form]!),
  });
  nearness?.observe(element);
  watchParking(element);
  chooser.watch(element, forms.length, width);
}

// A panel shows itself once none of its formulas waits to be typeset or measured.
trackPending(() => [
  ...readouts.arrivals.keys(),
  ...readouts.unmeasured.keys(),
  ...readouts.widthsRead.keys(),
]);
// Readouts waiting for their beat, and what waits for the values to be still, are work due.
trackDue(() => schedule.waiting || stillTimer !== 0);
// A formula is parked off the page (its HTML, far from the screen) only when nothing waits to
// measure it; one measured while parked is measured again when it comes back.
configureParking({
  busy: (element) =>
    readouts.unmeasured.has(element) ||
    readouts.widthsRead.has(element) ||
    readouts.arrivals.has(element) ||
    element.classList.contains('choosing'),
  returned: (element) => chooser.measureAfterFrame(element, false),
});

/**
 * Typesets `tex` into `element`, only when it differs from what is already there. A readout
 * that changes again soon after its last typesetting (within `MATH_INTERVAL_MS`, or in the same
 * beat of the pace) waits (marked `data-pending`) and is typeset with its latest value at the
 * next beat, within a time budget per frame, so a drag stays fluid; the first change after a
 * pause is typeset at once. A readout off the screen waits until it nears it, or until the
 * values are still. Errors show as KaTeX's red source text rather than throwing
 * (throwOnError: false); no \href or \url. Given several forms (`Tex`), it shows the widest
 * that fits.
 */
export function renderMath(
  element: HTMLElement,
  tex: Tex,
  options: { display?: boolean } = {},
): void {
  const display = options.display ?? false;
  const forms = typeof tex === 'string' ? [tex] : tex;
  const last = readouts.typeset.get(element);
  if (last?.key === forms.join('\u0000')) {
    if (readouts.pending.delete(element) || readouts.hidden.delete(element))
      delete element.dataset.pending;
    return;
  }
  if (!last || readouts.arrivals.has(element)) {
    // Never typeset yet, or waiting to choose its form again: the newest value, in its turn.
    schedule.arrive(element, forms, display);
    return;
  }
  noteChange();
  if (readouts.near.get(element) === false && element.isConnected) {
    readouts.pending.delete(element);
    readouts.hidden.set(element, { forms, display });
    markWaiting(element);
    armStill();
    return;
  }
  readouts.hidden.delete(element);
  // While a value changes, keep the form chosen last (a narrower one only if it must).
  const from = last.forms.length === forms.length ? last.form : 0;
  const now = performance.now();
  if (pace.wait(last.at, now, MATH_INTERVAL_MS) === 0) {
    pace.wrote(now);
    readouts.pending.delete(element);
    typesetNow(element, forms, display, from, true);
    return;
  }
  schedule.atBeat(element, { forms, display });
}

/**
 * Every formula chooses its form again, and whether it scrolls: for a change of type size that
 * no box's width shows (presentation mode, say).
 */
export function refitMath(): void {
  chooser.refitAll();
}

/** Typesets every waiting readout now (for printing, and for tests that read them). */
export function flushMath(): void {
  for (const [element, job] of [...readouts.arrivals, ...readouts.pending]) {
    readouts.arrivals.delete(element);
    readouts.pending.delete(element);
    if (element.isConnected) typesetNow(element, job.forms, job.display, formShown(element));
  }
  typesetHidden();
  writeMathml(retypeset);
  unparkAll();
}

/** The same, strict: throws on any TeX error (for tests of authored formulas). */
export function renderMathStrict(tex: string): string {
  return katex.renderToString(tex, { throwOnError: true, strict: 'error', trust: false });
}

// KaTeX's fonts arriving change glyphs' widths: every formula measured chooses its form again.
onPageEvent('fonts', 'loadingdone', () => chooser.refitMeasured());
// A panel left the page: its formulas are let go.
onPageEvent('window', PANEL_REMOVED_EVENT, () => {
  forgetDetached();
  forgetDetachedParked();
});
// A change of type size that no box's width shows (presentation mode): choose forms again.
onPageEvent('window', 'perspective-lab:refit', () => requestAnimationFrame(refitMath));
// A printed page shows every readout with its latest value.
onPageEvent('window', 'beforeprint', flushMath);

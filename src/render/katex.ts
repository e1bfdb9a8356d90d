/**
 * Typesetting readouts with KaTeX (its stylesheet and fonts: ./katexStyles.ts). Readouts that
 * keep changing are typeset on a throttle, within a time budget per frame.
 */
import katex from 'katex';
import { counters } from './counters';
import type { Slots } from './katexSlots';
import { findSlots, patchSlots, render, writeSlotsMathml } from './katexSlots';
import {
  configureParking,
  isParked,
  measureOnReturn,
  unparkAll,
  watchParking,
} from './katexParking';
import { markScroller, overflows } from './mathScroll';
import { noteChange, pace } from './pace';
import { beginWork, runInSlices, trackDue, trackPending, workProgressed } from './settle';
import { onPageEvent } from './pageEvents';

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
  /** Where its numbers are, when every number could be found (else null: typeset in full). */
  slots: Slots | null;
}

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
  if (patched.grew) measureAfterFrame(element);
  mathmlLater(slots);
  counters.typeset.patched++;
  last.key = forms.join('\u0000');
  last.forms = forms;
  last.at = performance.now();
  return true;
}

/**
 * How long values must be still before what waits for stillness is done: the MathML of
 * patched formulas, and readouts off the screen.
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
  writeMathml();
}

/**
 * Formulas shown in a narrower form while values changed: a drag keeps the form chosen last,
 * taking a narrower one only when the numbers grow past the box. Once the values are still each
 * chooses from the widest form again, as a fresh page would for the same values.
 */
const narrowed = new Set<HTMLElement>();

function widenNarrowed(): void {
  for (const element of [...narrowed]) {
    narrowed.delete(element);
    const last = typeset.get(element);
    if (!last || last.form === 0 || !element.isConnected || hidden.has(element)) continue;
    typesetNow(element, last.forms, last.display, 0);
  }
}

/**
 * Formulas whose MathML still shows older numbers than their HTML. Chromium lays MathML out
 * (KaTeX's is clipped to a pixel, for screen readers), and while a value keeps changing that
 * layout cost as much as the rest of the frame's; it is written once the numbers are still,
 * or before printing. A screen reader reads the readout when the drag is over.
 */
const staleMathml = new Set<Slots>();

function mathmlLater(slots: Slots): void {
  staleMathml.add(slots);
  armStill();
}

/** Puts every formula's latest numbers into its MathML (text nodes kept: only their text). */
function writeMathml(): void {
  for (const slots of [...staleMathml]) {
    if (!slots.mathml[0]?.isConnected) continue;
    if (slots.resigned) {
      // A sign in the MathML is a structure of its own (an <mo> beside the <mn>, in a row):
      // typeset again, once.
      const last = typeset.get(slots.element);
      if (last?.slots === slots) typesetNow(slots.element, last.forms, last.display, last.form);
      continue;
    }
    writeSlotsMathml(slots);
  }
  staleMathml.clear();
}

/**
 * Readouts off the screen wait, marked `data-pending`, while their values keep changing: laying
 * out and painting what nobody sees cost a drag's frames more than the view. Each is typeset
 * when it nears the screen, or once the values are still (so that a screen reader, or a search
 * in the page, finds the latest numbers a moment after a drag).
 */
const hidden = new Map<HTMLElement, { forms: readonly string[]; display: boolean }>();
/** Whether a typeset readout is near the screen, from the observer below (unknown: near). */
const near = new WeakMap<Element, boolean>();
const nearness =
  typeof IntersectionObserver === 'undefined'
    ? null
    : new IntersectionObserver(
        (entries) => {
          for (const entry of entries) {
            const element = entry.target as HTMLElement;
            near.set(element, entry.isIntersecting);
            const job = hidden.get(element);
            if (!entry.isIntersecting || !job) continue;
            hidden.delete(element);
            typesetNow(element, job.forms, job.display, typeset.get(element)?.form ?? 0, true);
          }
        },
        { rootMargin: '100px' },
      );

function typesetHidden(): void {
  for (const [element, job] of [...hidden]) {
    hidden.delete(element);
    if (element.isConnected)
      typesetNow(element, job.forms, job.display, typeset.get(element)?.form ?? 0, true);
    else delete element.dataset.pending;
  }
}

const typeset = new WeakMap<Element, Typeset>();
const pending = new Map<HTMLElement, { forms: readonly string[]; display: boolean }>();
let flushFrame = 0;

/**
 * The shortest time between two typesettings of one readout while its value keeps changing (a
 * drag, an animation); they are typeset at the start of each beat of the pace the fields keep
 * too (pace.ts): about seven a second, which the eye can still read, or every
 * `FRAMES_PER_WRITE` frames when frames are slow. The 3-D view beside them follows every frame.
 */
const MATH_INTERVAL_MS = 100;
/** Time per animation frame spent on typesetting readouts that are waiting. */
const FRAME_BUDGET_MS = 4;

/**
 * Chooses again when a box's width changes (a column narrowed, a phone turned). Every width is
 * read before anything is written, so the browser lays the page out once, not once a formula.
 */
const resizes =
  typeof ResizeObserver === 'undefined'
    ? null
    : new ResizeObserver((entries) => {
        const read = entries.map((entry) => {
          const element = entry.target as HTMLElement;
          const last = typeset.get(element);
          const single = !!last && last.forms.length < 2 && element.isConnected;
          // A parked formula's sizes are its stand's: measured when its HTML is back.
          if (single && isParked(element)) measureOnReturn(element);
          return {
            element,
            last,
            width: element.clientWidth,
            over: single && !isParked(element) && overflows(element),
          };
        });
        for (const { element, last, width, over } of read) {
          if (!last || !element.isConnected) continue;
          if (last.forms.length < 2) {
            if (isParked(element)) continue;
            // One form (typeset perhaps before it was on the page): only whether it scrolls.
            markScroller(element, width > 0 && over);
            continue;
          }
          if (Math.abs(width - last.width) < 1) continue;
          const now = latest(element, last);
          // Off the screen, chosen after the frame, all in one layout (not one each).
          typesetNow(element, now.forms, now.display, 0, false, near.get(element) === false);
        }
      });

/**
 * What a readout should show now: the value waiting to be typeset, if one is (taken from the
 * queue, as it is typeset now), else what it shows.
 */
function latest(
  element: HTMLElement,
  last: Typeset,
): { forms: readonly string[]; display: boolean } {
  const job = pending.get(element) ?? hidden.get(element);
  if (!job) return last;
  pending.delete(element);
  hidden.delete(element);
  return job;
}

/**
 * Elements whose form was chosen by measuring. KaTeX's fonts arrive after the first typesetting,
 * and glyphs change width when they do: every such element chooses again then.
 */
const measured = new Set<HTMLElement>();
/** Elements with one form: only whether they must scroll can change. */
const singles = new Set<HTMLElement>();
function refitAll(): void {
  for (const element of [...measured]) {
    const last = typeset.get(element);
    if (!element.isConnected || !last) {
      measured.delete(element);
      continue;
    }
    const now = latest(element, last);
    // Again in slices (a page of panels holds hundreds), each on show choosing its form at once;
    // those away from the screen after a frame, all measured in one layout.
    arrive(element, now.forms, now.display, near.get(element) !== false);
  }
}
/**
 * Every formula chooses its form again, and whether it scrolls: for a change of type size that
 * no box's width shows (presentation mode, say). Every width is read before anything is written.
 */
export function refitMath(): void {
  refitAll();
  for (const element of [...singles]) if (!element.isConnected) singles.delete(element);
  for (const element of singles) if (isParked(element)) measureOnReturn(element);
  const read = [...singles]
    .filter((element) => !isParked(element))
    .map((element) => ({
      element,
      over: element.clientWidth > 0 && overflows(element),
    }));
  for (const { element, over } of read) markScroller(element, over);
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
  const last = typeset.get(element);
  // A formula still narrow while values change again (its last widening was at a pause when the
  // numbers were long) tries its widest form at the next pause too.
  if (live && from > 0) {
    narrowed.add(element);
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
      measureAfterFrame(element, live);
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
  typeset.set(element, {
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
  if (forms.length > 1) {
    resizes?.observe(element);
    measured.add(element);
  } else {
    singles.add(element);
    // A formula typeset before it is on the page is measured when it gets its size.
    if (!element.isConnected || width === 0) resizes?.observe(element);
  }
}

/**
 * Formulas to measure once the frame is drawn (each with whether its value keeps changing), and
 * the work that marks it (settle.ts) while that is arranged.
 */
const unmeasured = new Map<HTMLElement, boolean>();
let measuring: (() => void) | null = null;

/**
 * Measures `element` just after the next frame is drawn (a task queued from an animation
 * frame runs after that frame's layout and paint), so that reading its width lays out nothing.
 */
function measureAfterFrame(element: HTMLElement, live = true): void {
  unmeasured.set(element, (unmeasured.get(element) ?? false) || live);
  if (measuring) return;
  measuring = beginWork();
  requestAnimationFrame(() => setTimeout(measureWaiting, 0));
}

/**
 * Reads every waiting formula's width first, then acts on what it read: a form that does not
 * fit gives way to the next one (measured after the next frame in turn); a formula whose value
 * keeps changing tries its widest form again once still.
 */
function measureWaiting(): void {
  const done = measuring;
  measuring = null;
  for (const [element] of unmeasured) if (isParked(element)) measureOnReturn(element);
  const read = [...unmeasured]
    .filter(([element]) => element.isConnected && !isParked(element))
    .map(([element, live]) => ({
      element,
      live,
      width: element.clientWidth,
      scroll: element.scrollWidth,
    }));
  unmeasured.clear();
  for (const { element, live, width, scroll } of read) {
    const last = typeset.get(element);
    element.classList.remove('choosing');
    if (!last || width === 0) continue;
    last.width = width;
    const over = scroll > width + 1;
    if (over && last.form < last.forms.length - 1) {
      typesetNow(
        element,
        last.forms,
        last.display,
        last.form + 1,
        false,
        near.get(element) === false,
      );
      if (live) {
        narrowed.add(element);
        armStill();
      }
    } else markScroller(element, over);
    // Measured: it may be parked now, if it is far from the screen.
    watchParking(element, true);
  }
  done?.();
  workProgressed();
}

/**
 * Formulas never typeset yet, with their latest value: a page of panels asks for hundreds at
 * once as it loads. They are typeset in slices that yield to the browser (settle.ts), so that
 * the reader's scroll and clicks are answered between them; each chooses its form after a frame.
 */
const arrivals = new Map<
  HTMLElement,
  { forms: readonly string[]; display: boolean; chooseNow: boolean }
>();
let arriving = false;
// A panel shows itself once none of its formulas waits to be typeset or measured.
trackPending(() => [...arrivals.keys(), ...unmeasured.keys()]);
// Readouts waiting for their beat, and what waits for the values to be still, are work due.
trackDue(() => pending.size > 0 || stillTimer !== 0);
// A formula is parked off the page (its HTML, far from the screen) only when nothing waits to
// measure it; one measured while parked is measured again when it comes back.
configureParking({
  busy: (element) =>
    unmeasured.has(element) || arrivals.has(element) || element.classList.contains('choosing'),
  returned: (element) => measureAfterFrame(element, false),
});

/**
 * Queues `element` for typesetting in slices. `chooseNow`: it is on show (typeset before), so its
 * form is chosen at once, by measuring, rather than after a frame in which the reader would see
 * the widest form before the one that fits; a first typesetting happens behind the placeholder.
 */
function arrive(
  element: HTMLElement,
  forms: readonly string[],
  display: boolean,
  chooseNow = false,
): void {
  const waiting = arrivals.get(element);
  arrivals.set(element, { forms, display, chooseNow: chooseNow || !!waiting?.chooseNow });
  if (element.dataset.pending === undefined) element.dataset.pending = '';
  if (arriving) return;
  arriving = true;
  void runInSlices(() => {
    const next = arrivals.entries().next();
    if (next.done) {
      arriving = false;
      return false;
    }
    const [element, job] = next.value;
    arrivals.delete(element);
    // Typeset on or off the page: a panel may build a formula before it puts it in place.
    typesetNow(element, job.forms, job.display, 0, false, !job.chooseNow);
    counters.typeset.sliced++;
    workProgressed();
    return true;
  });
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
    if (pace.wait(last, start, MATH_INTERVAL_MS) > 0) continue;
    if (done > 0 && performance.now() - start > FRAME_BUDGET_MS) break;
    pace.wrote(start);
    pending.delete(element);
    typesetNow(element, job.forms, job.display, typeset.get(element)?.form ?? 0, true);
    done++;
  }
  if (pending.size) flushFrame = requestAnimationFrame(flush);
}

/**
 * Typesets `tex` into `element`, only when it differs from what is already there. A readout
 * that changes again soon after its last typesetting (within `MATH_INTERVAL_MS`, or in the same
 * beat of the pace) waits (marked `data-pending`) and is typeset with its latest value at the
 * next beat, within a time budget per frame, so a drag stays fluid; the first change after a
 * pause is typeset at once. A readout off the screen waits until it nears it, or until the
 * values are still. Errors show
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
    if (pending.delete(element) || hidden.delete(element)) delete element.dataset.pending;
    return;
  }
  if (!last || arrivals.has(element)) {
    // Never typeset yet, or waiting to choose its form again: the newest value, in its turn.
    arrive(element, forms, display);
    return;
  }
  noteChange();
  if (last && near.get(element) === false && element.isConnected) {
    pending.delete(element);
    hidden.set(element, { forms, display });
    if (element.dataset.pending === undefined) element.dataset.pending = '';
    armStill();
    return;
  }
  hidden.delete(element);
  // While a value changes, keep the form chosen last (a narrower one only if it must).
  const from = last && last.forms.length === forms.length ? last.form : 0;
  const now = performance.now();
  if (pace.wait(last.at, now, MATH_INTERVAL_MS) === 0) {
    pace.wrote(now);
    pending.delete(element);
    typesetNow(element, forms, display, from, true);
    return;
  }
  pending.set(element, { forms, display });
  if (element.dataset.pending === undefined) element.dataset.pending = '';
  if (!flushFrame) flushFrame = requestAnimationFrame(flush);
}

/** Typesets every waiting readout now (for printing, and for tests that read them). */
export function flushMath(): void {
  for (const [element, job] of [...arrivals, ...pending]) {
    arrivals.delete(element);
    pending.delete(element);
    if (element.isConnected)
      typesetNow(element, job.forms, job.display, typeset.get(element)?.form ?? 0);
  }
  typesetHidden();
  writeMathml();
  unparkAll();
}

/** The same, strict: throws on any TeX error (for tests of authored formulas). */
export function renderMathStrict(tex: string): string {
  return katex.renderToString(tex, { throwOnError: true, strict: 'error', trust: false });
}

// KaTeX's fonts arriving change glyphs' widths: every formula measured chooses its form again.
onPageEvent('fonts', 'loadingdone', refitAll);
// A change of type size that no box's width shows (presentation mode): choose forms again.
onPageEvent('window', 'perspective-lab:refit', () => requestAnimationFrame(refitMath));

// A printed page shows every readout with its latest value.
onPageEvent('window', 'beforeprint', flushMath);

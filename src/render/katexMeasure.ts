/**
 * Choosing a formula's form by measuring: the widest of its forms that fits its box. Widths are
 * read after a frame has been drawn (reading them then lays out nothing), all of them before
 * anything is written, so the browser lays the page out once, not once a formula. A formula
 * chooses again when its box's width changes (a column narrowed, a phone turned), when KaTeX's
 * fonts arrive (glyphs change width) and when the type size changes with no box's width
 * showing it (presentation mode).
 */
import { counters } from './counters';
import { isParked, measureOnReturn, watchParking } from './katexParking';
import type { Job, TypesetNow, WidthRead } from './katexReadouts';
import { latest, readouts } from './katexReadouts';
import { markScroller, overflows } from './mathScroll';
import { SLICE_MS, beginWork, runInSlices, workProgressed } from './settle';

/** What the chooser asks of the typesetter (katex.ts). */
export interface Typesetter {
  /** Typesets a readout (katex.ts). */
  readonly typesetNow: TypesetNow;
  /** Queues a formula to be typeset in slices (`chooseNow`: on show, choose at once). */
  arrive(
    element: HTMLElement,
    forms: readonly string[],
    display: boolean,
    chooseNow: boolean,
  ): void;
  /** Asks for what waits for the values to be still. */
  armStill(): void;
}

export class FormChooser {
  readonly #typesetter: Typesetter;
  readonly #resizes: ResizeObserver | null;
  /** The work (settle.ts) that marks measuring arranged for after the next frame. */
  #measuring: (() => void) | null = null;
  /** Whether the widths read are being acted on, in slices. */
  #acting = false;

  constructor(typesetter: Typesetter) {
    this.#typesetter = typesetter;
    this.#resizes =
      typeof ResizeObserver === 'undefined'
        ? null
        : new ResizeObserver((entries) => this.#resized(entries));
  }

  /** Whether measuring is arranged (a panel is not shown whole before it is done). */
  get measuring(): boolean {
    return this.#measuring !== null;
  }

  /**
   * Follows a formula just typeset: one of several forms chooses again at every change of its
   * box's width; one with one form is measured when it first gets a size.
   */
  watch(element: HTMLElement, forms: number, width: number): void {
    if (forms > 1) {
      this.#resizes?.observe(element);
      readouts.measured.add(element);
    } else {
      readouts.singles.add(element);
      // A formula typeset before it is on the page is measured when it gets its size.
      if (!element.isConnected || width === 0) this.#resizes?.observe(element);
    }
  }

  #resized(entries: ResizeObserverEntry[]): void {
    const read = entries.map((entry) => {
      const element = entry.target as HTMLElement;
      const last = readouts.typeset.get(element);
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
      // Its first measuring is arranged for after this frame already (an observer's first
      // report comes in the frame after a formula is typeset): nothing more to do here.
      if (readouts.unmeasured.has(element)) continue;
      const now: Job = latest(element, last);
      // Off the screen, or never measured (not yet shown at a form of its choosing): chosen
      // after the frame, all in one layout (not one each).
      this.#typesetter.typesetNow(
        element,
        now.forms,
        now.display,
        0,
        false,
        readouts.near.get(element) === false || last.width === 0,
      );
    }
  }

  /**
   * Every formula chosen by measuring chooses again (KaTeX's fonts arrived): in slices, as a
   * page of panels holds hundreds; each on show choosing its form at once, those away from the
   * screen after a frame, all measured in one layout.
   */
  refitMeasured(): void {
    for (const element of [...readouts.measured]) {
      const last = readouts.typeset.get(element);
      if (!element.isConnected || !last) {
        readouts.measured.delete(element);
        continue;
      }
      const now = latest(element, last);
      this.#typesetter.arrive(
        element,
        now.forms,
        now.display,
        readouts.near.get(element) !== false,
      );
    }
  }

  /**
   * Every formula chooses its form again, and whether it scrolls: for a change of type size that
   * no box's width shows (presentation mode, say). Every width is read before anything is written.
   */
  refitAll(): void {
    this.refitMeasured();
    const singles = readouts.singles;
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
   * Measures `element` just after the next frame is drawn (a task queued from an animation
   * frame runs after that frame's layout and paint), so that reading its width lays out nothing.
   * `live`: its value keeps changing.
   */
  measureAfterFrame(element: HTMLElement, live = true): void {
    const unmeasured = readouts.unmeasured;
    unmeasured.set(element, (unmeasured.get(element) ?? false) || live);
    if (this.#measuring) return;
    this.#measuring = beginWork();
    requestAnimationFrame(() => setTimeout(() => this.#measureWaiting(), 0));
  }

  /**
   * Reads every waiting formula's width first, all in one layout; then, in slices that yield to
   * the browser (a formula that takes its next form is typeset and measured again, some tens of
   * milliseconds each on a narrow page where many do), acts on what it read: a form that does not
   * fit gives way to the next one (measured after the next frame in turn); a formula whose value
   * keeps changing tries its widest form again once still.
   */
  #measureWaiting(): void {
    const done = this.#measuring;
    this.#measuring = null;
    const unmeasured = readouts.unmeasured;
    for (const [element] of unmeasured) if (isParked(element)) measureOnReturn(element);
    const read = [...unmeasured]
      .filter(([element]) => element.isConnected && !isParked(element))
      .map(([element, live]) => ({
        element,
        live,
        width: element.clientWidth,
        scroll: element.scrollWidth,
        typeset: readouts.typeset.get(element),
      }));
    unmeasured.clear();
    for (const { element, ...width } of read) readouts.widthsRead.set(element, width);
    if (!this.#acting && readouts.widthsRead.size) {
      this.#acting = true;
      // One narrower form a slice (the step itself runs on through the cheap acts). The acting
      // ends with the run, however it ends (a step that throws is reported as the page's
      // error), so the next widths read start it anew.
      void runInSlices(() => this.#actOnSome(), 0).finally(() => (this.#acting = false));
    }
    done?.();
    workProgressed();
  }

  /**
   * Acts on the widths read (`#measureWaiting`), in their order, until one formula has taken a
   * narrower form (typeset anew and, on show, measured at once: the costly act) or `SLICE_MS`
   * have passed; false once none is left.
   */
  #actOnSome(): boolean {
    const start = performance.now();
    for (;;) {
      const next = readouts.widthsRead.entries().next();
      if (next.done) {
        workProgressed();
        return false;
      }
      const [element, read] = next.value;
      readouts.widthsRead.delete(element);
      const narrowed = this.#act(element, read);
      if (narrowed || performance.now() - start >= SLICE_MS) {
        workProgressed();
        return true;
      }
    }
  }

  /** Acts on one formula's width as read; true if it took a narrower form. */
  #act(element: HTMLElement, { live, width, scroll, typeset }: WidthRead): boolean {
    const last = readouts.typeset.get(element);
    // Typeset again since its width was read: that typesetting arranged its own choosing.
    if (!last || last !== typeset || !element.isConnected) return false;
    element.classList.remove('choosing');
    if (width === 0) return false;
    last.width = width;
    const over = scroll > width + 1;
    const narrower = over && last.form < last.forms.length - 1;
    if (narrower) {
      counters.typeset.narrower++;
      this.#typesetter.typesetNow(
        element,
        last.forms,
        last.display,
        last.form + 1,
        false,
        readouts.near.get(element) === false,
      );
      if (live) {
        readouts.narrowed.add(element);
        this.#typesetter.armStill();
      }
    } else markScroller(element, over);
    // Measured: it may be parked now, if it is far from the screen.
    watchParking(element, true);
    return narrower;
  }
}

/**
 * When readouts are typeset. A page of panels asks for hundreds of first typesettings as it
 * loads: they are done in slices that yield to the browser (settle.ts), so that the reader's
 * scroll and clicks are answered between them. A readout that changes again soon after its last
 * typesetting waits for the next beat of the pace the fields keep too (pace.ts), and the
 * readouts waiting are typeset within a time budget per frame, so a drag stays fluid.
 */
import { counters } from './counters';
import type { Job, TypesetNow } from './katexReadouts';
import { formShown, markWaiting, readouts } from './katexReadouts';
import { pace } from './pace';
import { runInSlices, workProgressed } from './settle';

/**
 * The shortest time between two typesettings of one readout while its value keeps changing (a
 * drag, an animation); they are typeset at the start of each beat of the pace: about seven a
 * second, which the eye can still read, or every `FRAMES_PER_WRITE` frames when frames are
 * slow. The 3-D view beside them follows every frame.
 */
export const MATH_INTERVAL_MS = 100;

/** Time per animation frame spent on typesetting readouts that are waiting. */
const FRAME_BUDGET_MS = 4;

export class TypesetSchedule {
  readonly #typesetNow: TypesetNow;
  #arriving = false;
  #flushFrame = 0;

  constructor(typesetNow: TypesetNow) {
    this.#typesetNow = typesetNow;
  }

  /** Whether readouts wait for their beat (a frame is asked for). */
  get waiting(): boolean {
    return readouts.pending.size > 0;
  }

  /**
   * Queues `element` for typesetting in slices. `chooseNow`: it is on show (typeset before), so
   * its form is chosen at once, by measuring, rather than after a frame in which the reader would
   * see the widest form before the one that fits; a first typesetting happens behind the
   * placeholder.
   */
  arrive(
    element: HTMLElement,
    forms: readonly string[],
    display: boolean,
    chooseNow = false,
  ): void {
    const arrivals = readouts.arrivals;
    const waiting = arrivals.get(element);
    arrivals.set(element, { forms, display, chooseNow: chooseNow || !!waiting?.chooseNow });
    markWaiting(element);
    if (this.#arriving) return;
    this.#arriving = true;
    void runInSlices(() => {
      const next = arrivals.entries().next();
      if (next.done) {
        this.#arriving = false;
        return false;
      }
      const [element, job] = next.value;
      arrivals.delete(element);
      // Typeset on or off the page: a panel may build a formula before it puts it in place.
      this.#typesetNow(element, job.forms, job.display, 0, false, !job.chooseNow);
      counters.typeset.sliced++;
      workProgressed();
      return true;
    });
  }

  /** Keeps `job` for `element` until its beat; typeset then with whatever value is latest. */
  atBeat(element: HTMLElement, job: Job): void {
    readouts.pending.set(element, job);
    markWaiting(element);
    if (!this.#flushFrame) this.#flushFrame = requestAnimationFrame(() => this.#flush());
  }

  /** Typesets waiting readouts, oldest first, within a budget per frame (at least one). */
  #flush(): void {
    this.#flushFrame = 0;
    const pending = readouts.pending;
    const start = performance.now();
    let done = 0;
    for (const [element, job] of [...pending]) {
      if (!element.isConnected) {
        pending.delete(element);
        continue;
      }
      const last = readouts.typeset.get(element)?.at ?? -Infinity;
      if (pace.wait(last, start, MATH_INTERVAL_MS) > 0) continue;
      if (done > 0 && performance.now() - start > FRAME_BUDGET_MS) break;
      pace.wrote(start);
      pending.delete(element);
      this.#typesetNow(element, job.forms, job.display, formShown(element), true);
      done++;
    }
    if (pending.size) this.#flushFrame = requestAnimationFrame(() => this.#flush());
  }
}

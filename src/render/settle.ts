/**
 * Work a page is still doing in pieces (formulas waiting for their first typesetting, their
 * widths waiting to be read after a frame), and running such work in slices that yield to the
 * browser, so that no task blocks the reader's page for long. Free of three.js and KaTeX: the
 * loader waits on it to reveal a panel whole.
 */

let busy = 0;
let waiters: (() => void)[] = [];

/**
 * Marks that work has begun; the function returned marks it done (once, however often it is
 * called). `whenSettled` resolves when no work is marked.
 */
export function beginWork(): () => void {
  busy++;
  let done = false;
  return () => {
    if (done) return;
    done = true;
    busy--;
    if (busy === 0) {
      const woken = waiters;
      waiters = [];
      for (const wake of woken) wake();
    }
  };
}

/** Whether no work is marked now. */
export function settled(): boolean {
  return busy === 0;
}

/** Resolves once no work is marked (at once if none is), or after `timeoutMs` regardless. */
export function whenSettled(timeoutMs = Infinity): Promise<void> {
  if (busy === 0) return Promise.resolve();
  return new Promise((resolve) => {
    let timer: ReturnType<typeof setTimeout> | 0 = 0;
    const wake = (): void => {
      clearTimeout(timer);
      resolve();
    };
    waiters.push(wake);
    if (Number.isFinite(timeoutMs))
      timer = setTimeout(() => {
        waiters = waiters.filter((w) => w !== wake);
        resolve();
      }, timeoutMs);
  });
}

/** The time one slice of work may take before it yields to the browser, ms. */
export const SLICE_MS = 8;

interface Scheduler {
  yield?: () => Promise<void>;
}

/**
 * Lets the browser run what is waiting (input first, then a frame if one is due) before the
 * work goes on: `scheduler.yield()` where the browser has it, else a new task.
 */
export function yieldToBrowser(): Promise<void> {
  const scheduler = (globalThis as { scheduler?: Scheduler }).scheduler;
  if (scheduler?.yield) return scheduler.yield();
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/**
 * Runs `step` until it returns false, in slices of about `SLICE_MS` each (at least one step a
 * slice), yielding to the browser between slices. The work counts as begun until it ends. An
 * exception from `step` ends the work and reaches the page's error handler.
 */
export function runInSlices(step: () => boolean, budgetMs = SLICE_MS): Promise<void> {
  const done = beginWork();
  const slice = async (): Promise<void> => {
    try {
      for (;;) {
        const start = performance.now();
        let more = step();
        while (more && performance.now() - start < budgetMs) more = step();
        if (!more) return;
        await yieldToBrowser();
      }
    } finally {
      done();
    }
  };
  return slice();
}

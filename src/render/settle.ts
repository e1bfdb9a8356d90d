/**
 * Work a page is still doing in pieces (formulas waiting for their first typesetting, their
 * widths waiting to be read after a frame), and running such work in slices that yield to the
 * browser, so that no task blocks the reader's page for long. Free of three.js and KaTeX: the
 * loader waits on it to reveal a panel whole.
 */

let busy = 0;

/** What the page's work in pieces still waits to do, element by element (katex.ts's queues). */
const pendingSources = new Set<() => Iterable<Element>>();

/** Registers a source of elements still waiting for work (their first typesetting, say). */
export function trackPending(source: () => Iterable<Element>): void {
  pendingSources.add(source);
}

/** Whether any element inside `root` still waits for work. */
export function pendingWithin(root: Node): boolean {
  for (const source of pendingSources)
    for (const el of source()) if (root.contains(el)) return true;
  return false;
}

/** Waiters for a part of the page: each looks again whenever a piece of work ends. */
const partWaiters = new Set<() => void>();

/**
 * Resolves once nothing inside `root` waits for work any more (at once if nothing does), or
 * after `timeoutMs` regardless: a panel shows itself when its own formulas are done, not those
 * of every panel of the page.
 */
export function whenSettledWithin(root: Node, timeoutMs = Infinity): Promise<void> {
  if (!pendingWithin(root)) return Promise.resolve();
  return new Promise((resolve) => {
    let timer: ReturnType<typeof setTimeout> | 0 = 0;
    const finish = (): void => {
      clearTimeout(timer);
      partWaiters.delete(check);
      resolve();
    };
    const check = (): void => {
      if (!pendingWithin(root)) finish();
    };
    partWaiters.add(check);
    if (Number.isFinite(timeoutMs)) timer = setTimeout(finish, timeoutMs);
  });
}

/** Tells the waiters for parts of the page that some work has ended. */
export function workProgressed(): void {
  for (const check of [...partWaiters]) check();
}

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
  };
}

/**
 * Sources of work that is due but not marked: each says whether something of its own is
 * scheduled to happen without further input (a view's draw asked for, a field waiting for its
 * beat, a spoken summary waiting for quiet).
 */
const dueSources = new Set<() => boolean>();

/**
 * Registers `isDue`, asked by `whenSettled` whether its owner still has work scheduled; the
 * function returned unregisters it (call it when the owner is destroyed).
 */
export function trackDue(isDue: () => boolean): () => void {
  dueSources.add(isDue);
  return () => dueSources.delete(isDue);
}

/** Whether any work is marked or due. */
export function working(): boolean {
  if (busy > 0) return true;
  for (const isDue of dueSources) if (isDue()) return true;
  return false;
}

/** How many animation frames in a row must start with nothing due before `whenSettled` resolves. */
const QUIET_FRAMES = 2;

/** The next animation frame, or 100 ms where none comes (a tab in the background). */
function nextFrame(): Promise<void> {
  return new Promise((resolve) => {
    const timer = setTimeout(resolve, 100);
    if (typeof requestAnimationFrame === 'function')
      requestAnimationFrame(() => {
        clearTimeout(timer);
        resolve();
      });
  });
}

/**
 * Resolves once no work is marked or due (`working()` false) at the start of `QUIET_FRAMES`
 * animation frames in a row — what an observer reports about the last frame (its visibility, a
 * new size) has been delivered by then — or after `timeoutMs` regardless. Never rejects.
 */
export async function whenSettled(timeoutMs = Infinity): Promise<void> {
  const end = performance.now() + timeoutMs;
  let quiet = 0;
  while (quiet < QUIET_FRAMES && performance.now() < end) {
    await nextFrame();
    quiet = working() ? 0 : quiet + 1;
  }
}

/** The time one slice of work may take before it yields to the browser, ms. */
export const SLICE_MS = 8;

interface Scheduler {
  yield?: () => Promise<void>;
}

/**
 * Lets the browser run what is waiting before the work goes on: input first (`scheduler.yield()`
 * where the browser has it, else a new task). `scheduler.yield` puts the work back ahead of the
 * browser's frame, so after `FRAME_AFTER_MS` of work the next slice waits for a frame to be drawn.
 */
export function yieldToBrowser(workedMs = 0): Promise<void> {
  if (workedMs >= FRAME_AFTER_MS && typeof requestAnimationFrame === 'function')
    return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
  const scheduler = (globalThis as { scheduler?: Scheduler }).scheduler;
  if (scheduler?.yield) return scheduler.yield();
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/** How much work in slices goes on before the browser is let draw a frame, ms. */
export const FRAME_AFTER_MS = 40;

/**
 * Runs `step` until it returns false, in slices of about `SLICE_MS` each (at least one step a
 * slice), yielding to the browser between slices. The work counts as begun until it ends. An
 * exception from `step` ends the work and reaches the page's error handler.
 */
export function runInSlices(step: () => boolean, budgetMs = SLICE_MS): Promise<void> {
  const done = beginWork();
  const slice = async (): Promise<void> => {
    try {
      let since = performance.now();
      for (;;) {
        const start = performance.now();
        let more = step();
        while (more && performance.now() - start < budgetMs) more = step();
        if (!more) return;
        const worked = performance.now() - since;
        await yieldToBrowser(worked);
        if (worked >= FRAME_AFTER_MS) since = performance.now();
      }
    } finally {
      done();
    }
  };
  return slice();
}

/**
 * Durations of named steps — the vector picture's redraw, each solid view's draw — collected
 * only while a benchmark has switched them on (`npm run bench`, through
 * `PerspectiveLabElement.timings`). Off, a step costs one branch.
 */
let enabled = false;
const samples = new Map<string, number[]>();

/** Switches collection on or off; either way the collected samples are dropped. */
export function setTimings(on: boolean): void {
  enabled = on;
  samples.clear();
}

/** The start of a timed step: a timestamp while collecting, else 0. */
export function timingStart(): number {
  return enabled ? performance.now() : 0;
}

/** Records the step `name` begun at `start` (from `timingStart`). */
export function timingEnd(name: string, start: number): void {
  if (!enabled || !start) return;
  const list = samples.get(name);
  const ms = performance.now() - start;
  if (list) list.push(ms);
  else samples.set(name, [ms]);
}

/** Runs `fn` as the step `name`. */
export function timed<T>(name: string, fn: () => T): T {
  const start = timingStart();
  try {
    return fn();
  } finally {
    timingEnd(name, start);
  }
}

/** The samples collected so far, in milliseconds, by step. */
export function timings(): Record<string, number[]> {
  return Object.fromEntries([...samples].map(([k, v]) => [k, [...v]]));
}

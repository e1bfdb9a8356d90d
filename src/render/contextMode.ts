/**
 * Whether the page's 3-D views draw through contexts of their own (`'own'`, the default) or all
 * through the one shared renderer (`'shared'`, for pages that ask with `webgl="shared"`). A
 * module without three.js, so that the element can set it before any 3-D code loads.
 */
export type ContextMode = 'own' | 'shared';

let mode: ContextMode = 'own';
const listeners = new Set<(m: ContextMode) => void>();

export function contextMode(): ContextMode {
  return mode;
}

/** Sets the page's mode; views that hold contexts of their own give them back for 'shared'. */
export function setContextMode(m: ContextMode): void {
  if (m === mode) return;
  mode = m;
  for (const fn of [...listeners]) fn(m);
}

/** Calls `fn` when the mode changes. */
export function onContextMode(fn: (m: ContextMode) => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

/**
 * The page-wide events the render layer follows (printing, fonts arriving, a panel presenting,
 * a pointer pressed anywhere). Modules say here what they follow; nothing is attached to the
 * page until an element asks (`usePageEvents`, in its connectedCallback), and everything is
 * detached again when the last element leaves the page. Importing the package attaches nothing.
 */

/** Where an event is heard: the window, or the document's font set. */
export type PageTarget = 'window' | 'fonts';

interface Handler {
  readonly target: PageTarget;
  readonly type: string;
  readonly listener: () => void;
  readonly capture: boolean;
}

const handlers: Handler[] = [];
let users = 0;

function targetOf(target: PageTarget): EventTarget | null {
  if (target === 'window') return typeof window === 'undefined' ? null : window;
  return typeof document === 'undefined' ? null : (document.fonts ?? null);
}

function attach(h: Handler): void {
  targetOf(h.target)?.addEventListener(h.type, h.listener, h.capture);
}

function detach(h: Handler): void {
  targetOf(h.target)?.removeEventListener(h.type, h.listener, h.capture);
}

/**
 * Follows `type` on `target` with `listener` while any element is on the page (at once, if one
 * is). `capture` listens in the capture phase (a press seen before anything stops it).
 */
export function onPageEvent(
  target: PageTarget,
  type: string,
  listener: () => void,
  capture = false,
): void {
  const h = { target, type, listener, capture };
  handlers.push(h);
  if (users > 0) attach(h);
}

/**
 * Attaches every page event followed (for the first user); the function returned detaches them
 * when the last user is done (once, however often it is called).
 */
export function usePageEvents(): () => void {
  if (users++ === 0) handlers.forEach(attach);
  let released = false;
  return () => {
    if (released) return;
    released = true;
    if (--users === 0) handlers.forEach(detach);
  };
}

/** How many users the page events have (for leak tests). */
export const pageEventUsers = (): number => users;

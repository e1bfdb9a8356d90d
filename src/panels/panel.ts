/**
 * What every panel is: a view of one store, mounted into a container in a shadow root.
 * Panels read `store.state` and `store.derived`, change the state only through
 * `store.setState`, and draw again when told.
 */
import type { LabStore } from '../state';
import type { InputName } from '../state/inputs';
import { inputValues } from '../state/inputs';
import { trackDue } from '../render/settle';

export interface PanelContext {
  /** The store of the panel's group. */
  readonly store: LabStore;
  /** Where the panel draws; it owns everything inside. */
  readonly container: HTMLElement;
  /** Shows a message about bad input (not an exception): the state is left as it was. */
  readonly report: (message: string | null) => void;
}

export interface Panel {
  /** Draws the current state. Called after every change and once after mounting. */
  update(): void;
  /** Frees everything the panel holds (listeners, GPU resources, timers). */
  destroy(): void;
}

export type PanelFactory = (context: PanelContext) => Panel;

/**
 * Sets an element's text only when it differs: a write of the same text still costs a style
 * and layout pass, and readouts are written every frame of a drag.
 */
export function setText(el: Node, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/** Sets an attribute only when it differs (see `setText`). */
export function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

/** Creates an element with attributes and children. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') el.textContent = v;
    else el.setAttribute(k, v);
  }
  el.append(...children);
  return el;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** Creates an SVG element with attributes. */
export function svgEl<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number> = {},
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

/**
 * A gate that opens only when what a part of a panel draws from has changed since it last
 * opened (and the first time): the `inputs` it shows (state/inputs.ts, where each is named once)
 * and, given `own`, values of the panel's own (a step of a construction, say). Parts of a group
 * skip redrawing for changes that are not theirs — a drag of the t need not redraw Airy's plots.
 */
export function changeGate(
  store: LabStore,
  inputs: readonly InputName[],
  own: () => readonly unknown[] = () => [],
): () => boolean {
  let last: string | null = null;
  return () => {
    const now = JSON.stringify([...inputValues(store.state, store.derived, inputs), ...own()]);
    if (now === last) return false;
    last = now;
    return true;
  };
}

/** How far beyond the window a panel counts as near: it is brought up to date before it shows. */
export const NEAR_MARGIN = '400px 0px';

/** How long the state must be still before a panel that is near the screen, not on it, catches up. */
export const NEAR_STILL_MS = 200;

/**
 * A panel that draws only while it is on the screen: an article may hold twenty panels of one
 * group, and a change made in one should cost what the visible ones need. A panel off screen
 * remembers that it is behind. It catches up at once when it comes onto the screen or within
 * `NEAR_MARGIN` of it (someone is scrolling to it), before the page is printed, and, while it
 * is near, once the state has been still for `NEAR_STILL_MS`: a drag in the panel above it costs
 * it nothing until the drag pauses, and it is current before it is scrolled into view. Until the
 * first visibility reports arrive it counts as on the screen.
 */
export function whileVisible(panel: Panel, root: Element): Panel {
  if (typeof IntersectionObserver === 'undefined') return panel;
  let onScreen = true;
  let near = true;
  let behind = false;
  let timer: ReturnType<typeof setTimeout> | null = null;
  const stopWaiting = (): void => {
    if (timer === null) return;
    clearTimeout(timer);
    timer = null;
  };
  const catchUp = (): void => {
    stopWaiting();
    if (!behind) return;
    behind = false;
    panel.update();
  };
  const whenStill = (): void => {
    stopWaiting();
    timer = setTimeout(() => {
      timer = null;
      if (near) catchUp();
    }, NEAR_STILL_MS);
  };
  // The last report for the one element observed is the current one.
  const intersecting = (entries: IntersectionObserverEntry[]): boolean =>
    entries[entries.length - 1]?.isIntersecting ?? false;
  const nearby = new IntersectionObserver(
    (entries) => {
      const was = near;
      near = intersecting(entries);
      if (near && !was) catchUp();
      if (!near) stopWaiting();
    },
    { rootMargin: NEAR_MARGIN },
  );
  const shown = new IntersectionObserver((entries) => {
    onScreen = intersecting(entries);
    if (onScreen) catchUp();
  });
  nearby.observe(root);
  shown.observe(root);
  window.addEventListener('beforeprint', catchUp);
  // Catching up once still is work due (settle.ts).
  const untrack = trackDue(() => timer !== null);
  return {
    update() {
      if (onScreen) {
        stopWaiting();
        behind = false;
        panel.update();
        return;
      }
      behind = true;
      if (near) whenStill();
    },
    destroy() {
      stopWaiting();
      untrack();
      nearby.disconnect();
      shown.disconnect();
      window.removeEventListener('beforeprint', catchUp);
      panel.destroy();
    },
  };
}

/** How long the state must be still before a panel's summary is spoken. */
export const SUMMARY_QUIET_MS = 500;

export interface LiveSummary {
  /** A visually hidden, polite live region: the panel's one voice for screen readers. */
  readonly element: HTMLElement;
  /**
   * Says `text` once the panel has been still for SUMMARY_QUIET_MS, if focus is in `within`;
   * given a function, calls it only then.
   */
  say(text: string | (() => string)): void;
  destroy(): void;
}

/**
 * A panel's spoken summary (WCAG 4.1.3): one polite region per panel, in words, written only
 * after the state has been still for half a second and only while focus is inside the panel
 * (so that a change made in one panel is spoken once, not by every panel of its group). Drags
 * and pointer moves say nothing until they settle.
 */
export function liveSummary(within: () => Element | null): LiveSummary {
  const element = h('p', { class: 'visually-hidden live-summary', 'aria-live': 'polite' });
  let timer: ReturnType<typeof setTimeout> | null = null;
  let pending: string | (() => string) | null = null;
  const focusInside = (): boolean => {
    const root = within();
    if (!root) return false;
    let active = (root.getRootNode() as Document | ShadowRoot).activeElement;
    while (active?.shadowRoot?.activeElement) active = active.shadowRoot.activeElement;
    return !!active && root.contains(active);
  };
  // A summary that will be spoken (focus is inside) is work due (settle.ts).
  const untrack = trackDue(() => timer !== null && focusInside());
  return {
    element,
    say(text) {
      pending = text;
      if (timer) clearTimeout(timer);
      timer = setTimeout(() => {
        timer = null;
        if (pending !== null && focusInside()) {
          const text = typeof pending === 'string' ? pending : pending();
          if (text !== element.textContent) element.textContent = text;
        }
        pending = null;
      }, SUMMARY_QUIET_MS);
    },
    destroy() {
      if (timer) clearTimeout(timer);
      untrack();
    },
  };
}

/**
 * The `<perspective-lab>` custom element (../shared/embed-api.md). It renders into an open
 * shadow root, shares a store with the elements of its `group`, and never throws into the
 * host page: bad attribute values are reported in the panel and the last valid state stays.
 */
import type { LabState, LabStore, PanelName, StateInput } from '../state';
import { PANEL_NAMES, STATE_KEYS, acquireStore, groupCount, releaseStore } from '../state';
import { View3D } from '../render/view3d';
import { contextsCreated, lastDraw } from '../render/sharedRenderer';
import { setTimings, timings } from '../render/timing';
import type { Derived } from '../state';
import type { Panel } from '../panels';
import { PANELS, panelCss } from '../panels';
import { h } from '../panels/panel';
import { constructSheet, katexCss, registerKatexFonts } from '../render/katex';

let sharedSheet: CSSStyleSheet | null | undefined;

const STATE_ATTRIBUTES: readonly string[] = [...STATE_KEYS, 'preset'];

export class PerspectiveLabElement extends HTMLElement {
  static #mounted = 0;

  /** Counts for leak tests and diagnostics: live views, mounted panels, groups, WebGL contexts. */
  static debug(): {
    views: number;
    panels: number;
    groups: number;
    contexts: number;
    lastDraw: { triangles: number; calls: number };
  } {
    return {
      views: View3D.live,
      panels: PerspectiveLabElement.#mounted,
      groups: groupCount(),
      contexts: contextsCreated(),
      lastDraw: { ...lastDraw },
    };
  }

  /**
   * For benchmarks: `timings(true)` starts collecting the durations of timed steps (the vector
   * picture's redraw, each solid view's draw), `timings(false)` stops; each call returns what
   * was collected before it, in milliseconds, by step.
   */
  static timings(collect?: boolean): Record<string, number[]> {
    const collected = timings();
    if (collect !== undefined) setTimings(collect);
    return collected;
  }

  static get observedAttributes(): string[] {
    return ['panel', 'group', 'aspect', ...STATE_ATTRIBUTES];
  }

  #store: LabStore | null = null;
  #group: string | null = null;
  #panel: Panel | null = null;
  #unsubscribe: (() => void) | null = null;
  #status: HTMLElement | null = null;
  #body: HTMLElement | null = null;
  #attributeErrors = new Map<string, string>();

  /** The current state: a frozen plain object of the state keys. */
  get state(): LabState {
    return this.#ensureStore().state;
  }

  /** What the panels display (embed-api.md). */
  get derived(): Derived {
    return this.#ensureStore().derived;
  }

  /** Validates and applies; on bad input throws a RangeError naming the key and changes nothing. */
  setState(partial: StateInput): void {
    this.#ensureStore().setState(partial);
  }

  /**
   * Points at part of the panel for a tour: scrolls it into view and rings it. `selector` is a
   * CSS selector inside the shadow root (e.g. '[data-readout="table1"]'); null clears it.
   * Returns whether something was found.
   */
  spotlight(selector: string | null): boolean {
    const root = this.shadowRoot;
    if (!root) return false;
    for (const el of root.querySelectorAll('.spotlight')) el.classList.remove('spotlight');
    if (!selector) return true;
    let target: Element | null;
    try {
      target = root.querySelector(selector);
    } catch {
      return false; // not a valid selector
    }
    if (!target) return false;
    target.classList.add('spotlight');
    const reduce = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    target.scrollIntoView({ behavior: reduce ? 'auto' : 'smooth', block: 'center' });
    return true;
  }

  /** Applies what it can of text values (attributes, URLs); returns the refusals. Never throws. */
  applyText(input: Readonly<Record<string, string>>): string[] {
    const errors = this.#ensureStore().applyLenient(input);
    this.#report(errors.length ? errors.join(' · ') : null);
    return errors;
  }

  connectedCallback(): void {
    try {
      registerKatexFonts(this.ownerDocument);
      if (!this.shadowRoot) {
        const root = this.attachShadow({ mode: 'open' });
        // One constructed stylesheet shared by every element (strict-CSP safe), else a <style>.
        sharedSheet ??= constructSheet(`${katexCss}\n${panelCss}`);
        if (sharedSheet) root.adoptedStyleSheets = [sharedSheet];
        else {
          const style = h('style', {});
          style.textContent = `${katexCss}\n${panelCss}`;
          root.append(style);
        }
        this.#status = h('p', { class: 'status', role: 'status', 'aria-live': 'polite' });
        this.#body = h('div', { class: 'body' });
        root.append(this.#status, this.#body);
      }
      this.#applyAspect();
      this.#connectStore();
      this.#mount();
    } catch (e) {
      this.#report(`The panel could not start: ${e instanceof Error ? e.message : String(e)}`);
      if (import.meta.env.DEV) console.error(e);
    }
  }

  disconnectedCallback(): void {
    this.#unmount();
    this.#disconnectStore();
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    if (!this.isConnected || !this.#store) return;
    try {
      if (name === 'aspect') {
        this.#applyAspect();
      } else if (name === 'panel') {
        this.#unmount();
        this.#mount();
      } else if (name === 'group') {
        this.#unmount();
        this.#disconnectStore();
        this.#connectStore();
        this.#mount();
      } else if (value !== null) {
        // Removing an attribute leaves the state as it is.
        this.#applyAttributes({ [name]: value });
      }
    } catch (e) {
      this.#report(e instanceof Error ? e.message : String(e));
    }
  }

  /** `aspect="16/9"` (or "1.5"): the width-to-height ratio of the panel's views. */
  #applyAspect(): void {
    const text = this.getAttribute('aspect');
    if (text === null) {
      this.style.removeProperty('--pl-aspect');
      return;
    }
    const m = /^\s*(\d+(?:\.\d+)?)\s*(?:[/:]\s*(\d+(?:\.\d+)?))?\s*$/.exec(text);
    const ratio = m ? Number(m[1]) / (m[2] ? Number(m[2]) : 1) : NaN;
    if (!(ratio >= 0.25 && ratio <= 4)) {
      this.#report(
        `aspect: expected a ratio such as 16/9 or 1.5 between 0.25 and 4, got "${text.slice(0, 32)}"`,
      );
      return;
    }
    this.style.setProperty('--pl-aspect', String(ratio));
  }

  #ensureStore(): LabStore {
    if (!this.#store) this.#connectStore();
    return this.#store!;
  }

  #connectStore(): void {
    if (this.#store) return;
    this.#group = this.getAttribute('group');
    this.#store = acquireStore(this.#group);
    // Joining a group adopts its state; this element's own attributes then apply to all.
    const own: Record<string, string> = {};
    for (const key of STATE_ATTRIBUTES) {
      const v = this.getAttribute(key);
      if (v !== null) own[key] = v;
    }
    if (Object.keys(own).length) this.#applyAttributes(own);
    this.#unsubscribe = this.#store.subscribe((state) => {
      this.#panel?.update();
      this.dispatchEvent(
        new CustomEvent('statechange', { detail: state, bubbles: true, composed: true }),
      );
    });
  }

  #applyAttributes(input: Record<string, string>): void {
    for (const k of Object.keys(input)) this.#attributeErrors.delete(k);
    const errors = this.#store!.applyLenient(input);
    for (const message of errors)
      this.#attributeErrors.set(message.split(':')[0] ?? message, message);
    this.#report(
      this.#attributeErrors.size ? [...this.#attributeErrors.values()].join(' · ') : null,
    );
  }

  #disconnectStore(): void {
    this.#unsubscribe?.();
    this.#unsubscribe = null;
    if (this.#store) releaseStore(this.#group);
    this.#store = null;
  }

  #mount(): void {
    if (!this.#body || !this.#store) return;
    const name = (this.getAttribute('panel') ?? 'lab').trim() as PanelName;
    const factory = (PANEL_NAMES as readonly string[]).includes(name) ? PANELS[name] : null;
    if (!factory) {
      this.#report(`panel: expected one of ${PANEL_NAMES.join(', ')}, got "${name.slice(0, 32)}"`);
      return;
    }
    const container = h('div', { class: 'panel-root', 'data-panel': name });
    this.#body.append(container);
    this.#panel = factory({ store: this.#store, container, report: (m) => this.#report(m) });
    PerspectiveLabElement.#mounted++;
    this.#panel.update();
  }

  #unmount(): void {
    if (this.#panel) PerspectiveLabElement.#mounted--;
    this.#panel?.destroy();
    this.#panel = null;
    if (this.#body) this.#body.textContent = '';
  }

  #report(message: string | null): void {
    if (this.#status) this.#status.textContent = message ?? '';
    else if (message) console.error(`<perspective-lab>: ${message}`);
  }
}

/** Defines `<perspective-lab>` once per page. */
export function definePerspectiveLab(): void {
  if (!customElements.get('perspective-lab'))
    customElements.define('perspective-lab', PerspectiveLabElement);
}

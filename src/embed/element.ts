/**
 * The `<perspective-lab>` custom element (docs/embed-api.md). It renders into an open shadow
 * root, shares a store with the elements of its `group`, loads its panel's code on first use,
 * and never throws into the host page: bad attribute values are reported in the panel and the
 * last valid state stays.
 */
import { leaveSlides, spotlightIn } from './slide';
import { StatusLine } from './statusLine';
import type { LabState, LabStore, PanelName, StateInput } from '../state';
import {
  PANEL_NAMES,
  STATE_KEYS,
  acquireStore,
  groupCount,
  rangeMessage,
  releaseStore,
} from '../state';
import { setContextMode } from '../render/contextMode';
import { counters } from '../render/counters';
import { setTimings, timings } from '../render/timing';
import { whenSettled, working } from '../render/settle';
import { usePageEvents } from '../render/pageEvents';
import type { Derived } from '../state';
import type { LoadingPanel } from '../panels';
import { mountPanel, panelCss } from '../panels';
import { h } from '../panels/panel';
import { constructSheet, katexRules, registerKatexFonts } from '../render/katexStyles';

let sharedSheet: CSSStyleSheet | null | undefined;

/** The longest `whenSettled` waits for the page's work in pieces (a tab in the background). */
const SETTLE_WAIT_MS = 5000;

const STATE_ATTRIBUTES: readonly string[] = [...STATE_KEYS, 'preset'];

/** The element's colour scheme: `auto` follows the reader's `prefers-color-scheme`. */
export type Theme = 'auto' | 'light' | 'dark';
const THEMES: readonly Theme[] = ['auto', 'light', 'dark'];

/**
 * What the element is built on: HTMLElement in a browser; where there is no DOM (a server build
 * importing the package: Astro, Next.js, SvelteKit) a bare class, so that importing defines
 * nothing and throws nothing.
 */
const ElementBase: typeof HTMLElement =
  typeof HTMLElement === 'undefined'
    ? (Object as unknown as typeof HTMLElement) // a class of nothing: never constructed there
    : HTMLElement;

/**
 * An interactive figure of the article: one panel (or the whole lab) with its controls, views
 * and live readouts.
 *
 * @tag perspective-lab
 * @summary A live figure of "Perspective Drawing of Simple Shapes with Notes on Calculating Rotations".
 *
 * @attr {lab|rotation|gimbal|compose|q8|scene|picture|camera|airy|projective} panel - Which panel to show (default `lab`, every panel, linked).
 * @attr {string} group - Elements with the same group on a page share one state.
 * @attr {string} aspect - Width-to-height ratio of the panel's 3-D views, such as `16/9` or `1.5`.
 * @attr {auto|light|dark} theme - The colour scheme; `auto` (the default) follows `prefers-color-scheme`.
 * @attr {boolean} present - Presentation mode: large type and thick lines for a projector.
 * @attr {own|shared} webgl - How the page's 3-D views draw: `own` (the default), each view on or near the screen through a WebGL context of its own (at most 8 on the page); `shared`, every view through one context, copied into the view (set on any element, it applies to the whole page). An addition.
 * @attr {string} preset - One of the article's worked examples (`eq9`, `table1`, `fig7`, …); applied first.
 * @attr {euler|axis|quat} mode - The representation being edited.
 * @attr {string} order - Euler sequence, one of the 12 orders (`ZYX`, `XYX`, …), letters in the order applied.
 * @attr {extrinsic|intrinsic} frame - Global or body axes.
 * @attr {string} angles - Euler angles in degrees, `a1,a2,a3`.
 * @attr {string} axis - Rotation axis `x,y,z`.
 * @attr {string} angle - Rotation angle about `axis`, in degrees.
 * @attr {string} quat - Quaternion `w,x,y,z`.
 * @attr {boxes|arches|t|wheels} scene - What stands in the 3-D world.
 * @attr {string} eye - Viewer position `x,y,z` (x right, y up, z forward).
 * @attr {string} yaw - Viewer's turn to the right, in degrees.
 * @attr {string} pitch - Viewer's look up, in degrees.
 * @attr {string} d - Distance of the picture plane (> 0).
 * @attr {linear|airy|stereographic|equidistant|equal-area|orthographic|equirectangular|mercator|pannini} projection - The picture's map of the sphere of directions: linear perspective (Eq 1), Airy's (Eq 26), or another of §1's and §4's family.
 * @attr {string} balance - Airy's balance radius in degrees, in [0, 180).
 * @attr {string} fov - Field of view of the picture, in degrees, in (0, 360).
 * @attr {string} thetaMax - Edge of the Airy map, in degrees, in (0, 180).
 * @attr {string} perturb - Perturbation `a,n` of Airy's r(θ): a·sin(nπθ/θmax).
 * @attr {sine|bump} perturbShape - The family of the perturbation.
 * @attr {string} p - The compose panel's first turn: polar angle, azimuth, angle (degrees).
 * @attr {string} q - The compose panel's second turn: polar angle, azimuth, angle (degrees).
 * @attr {string} wheel - The wheels scene's wheel: x, y, z, axle yaw, axle tilt.
 * @attr {string} element - The q8 panel's selected element of the quaternion group: `1`, `-1`, `i`, `-i`, `j`, `-j`, `k`, `-k`, or the article's `I`, `A`, `A2`, `A3`, `B`, `AB`, `A2B`, `A3B`.
 * @attr {string} times - The q8 panel's right-hand factor of the product shown, named as for `element`.
 * @attr {off|parallel|cross|anaglyph} stereo - Two eyes (§1): one eye, a side-by-side pair for parallel or crossed viewing, or a red–cyan anaglyph.
 * @attr {string} separation - The distance between the eyes in metres, in (0, 1] (default 0.065).
 * @attr {string} lines - The camera panel's drawn lines, `x:u1,v1,u2,v2[,u3,v3…];z:…`, each two or more points along one straight edge of the scene's x, y or z, in picture coordinates.
 * @attr {string} principal - The camera panel's principal point when fewer than three directions have lines: `centre` or `u,v`.
 * @attr {string} lens - The camera panel's lens: `none`, `fit` (k₁ from lines of three or more points) or a number k₁ (radial distortion ρ(1 + k₁ρ²), in picture units).
 * @attr {string} circle - The camera panel's five points on the image of a circle lying flat, `u1,v1,…,u5,v5` (an addition).
 * @attr {pascal|brianchon|desargues|riemann} figure - What the projective panel's board shows (§1, Fig 4).
 * @attr {string} hexagon - The projective panel's six angles round the board's circle (degrees), in the hexagon's order: Pascal's points or Brianchon's touching points.
 * @attr {string} triangles - The projective panel's Desargues triangles A, B, C, A′, B′, C′ in board coordinates, `x1,y1,…,x6,y6`.
 * @attr {string} board - The projective panel's board: its centre `x,y,z` in the world, its yaw and its tilt from lying flat (degrees).
 *
 * @fires {CustomEvent<LabState>} statechange - Once with the initial state when the element joins the page, then after every change from any source; `detail` is the state. Bubbles and is composed.
 *
 * @cssprop [--pl-accent=#1f5fbf (dark #8ab4ff)] - Accent: selected buttons, focus rings, the edited representation.
 * @cssprop [--pl-ink=#1d1d1f (dark #e8e6e1)] - Text colour.
 * @cssprop [--pl-muted=#53565e (dark #b4b7bf)] - Secondary text: labels, captions, hints.
 * @cssprop [--pl-paper=#fbfaf7 (dark #17191e)] - Panel background.
 * @cssprop [--pl-field=#ffffff (dark #23262d)] - Background of fields, plots and pictures.
 * @cssprop [--pl-line=#d8d6cf (dark #3d414a)] - Borders and rules.
 * @cssprop [--pl-font=system-ui, sans-serif] - Font family of the panel's text (formulas keep KaTeX's fonts).
 * @cssprop [--pl-font-size=15px] - Base font size.
 * @cssprop [--pl-radius=10px] - Corner radius of the panel.
 * @cssprop [--pl-picture-max-height=none] - The picture panel's picture at most this tall (e.g. `calc(100svh - 80px)`): narrower then, its shape kept.
 *
 * @csspart panel - Each panel's box (the lab has several).
 * @csspart controls - A panel's controls.
 * @csspart view - A 3-D view.
 * @csspart picture - The picture panel's SVG picture.
 * @csspart readouts - A panel's live formulas.
 * @csspart plot - A plot of the airy panel.
 * @csspart status - The line that reports bad attribute values.
 */
export class PerspectiveLabElement extends ElementBase {
  static #mounted = 0;
  /** Gives back this element's use of the page events (pageEvents.ts). */
  #releasePage: (() => void) | null = null;

  /** Counts for leak tests and diagnostics: live views, mounted panels, groups, WebGL contexts. */
  static debug(): {
    views: number;
    panels: number;
    groups: number;
    contexts: number;
    ownContexts: number;
    maxOwnContexts: number;
    software: boolean;
    lastDraw: { triangles: number; calls: number };
    typeset: { full: number; patched: number };
    /** Steps of pipeline making run on a software rasteriser, each in a short task (pipelineWarmup.ts). */
    pipelineSteps: number;
    /** Whether anything on the page is still due (what `whenSettled` waits for). */
    working: boolean;
  } {
    return {
      views: counters.views,
      panels: PerspectiveLabElement.#mounted,
      groups: groupCount(),
      contexts: counters.contexts,
      ownContexts: counters.ownContexts,
      maxOwnContexts: counters.maxOwnContexts,
      software: counters.software,
      lastDraw: { ...counters.lastDraw },
      typeset: { ...counters.typeset },
      pipelineSteps: counters.pipelineSteps,
      working: working(),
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
    return ['panel', 'group', 'aspect', 'theme', 'present', 'webgl', ...STATE_ATTRIBUTES];
  }

  #store: LabStore | null = null;
  #group: string | null = null;
  #panel: LoadingPanel | null = null;
  #unsubscribe: (() => void) | null = null;
  #body: HTMLElement | null = null;
  #shell: HTMLElement | null = null;
  readonly #statusLine = new StatusLine();

  /** The current state: a frozen plain object of the state keys. */
  get state(): LabState {
    return this.#ensureStore().state;
  }

  /** What the panels display (embed-api.md). */
  get derived(): Derived {
    return this.#ensureStore().derived;
  }

  /**
   * Settles once the panel's code has loaded and it has drawn (for the lab: every part, which
   * this starts loading). Never rejects: a part that fails to load says so in the panel.
   */
  whenLoaded(): Promise<void> {
    const panel = this.#panel;
    return panel ? panel.loadAll().then(() => panel.loaded) : Promise.resolve();
  }

  /**
   * Settles once nothing on the page is due any more and two frames have passed so: the work in
   * pieces (first typesettings, formulas choosing their forms again after a change of size),
   * every 3-D view's draw that was asked for (its fine redraw too), fields and readouts waiting
   * for their beat, and a spoken summary waiting for quiet. The panel then shows what it will go
   * on showing until something changes. Never rejects; settles after a few seconds regardless
   * (an animation that goes on, a tab in the background).
   */
  whenSettled(): Promise<void> {
    return whenSettled(SETTLE_WAIT_MS);
  }

  /** Validates and applies; on bad input throws a RangeError naming the key and changes nothing. */
  setState(partial: StateInput): void {
    this.#ensureStore().setState(partial);
  }

  /**
   * Points at part of the panel for a tour: scrolls it into view and rings it. `selector` is a
   * CSS selector inside the shadow root (e.g. '[data-readout="table1"]'); null clears it.
   * In presentation mode the part that holds it is shown as a slide, with it and the elements
   * `keep` names beside it, drawn smaller if need be so that it fits the screen (slide.ts).
   * Returns whether something was found.
   */
  spotlight(selector: string | null, keep: readonly string[] = []): boolean {
    const root = this.shadowRoot;
    return root ? spotlightIn(this, root, selector, keep) : false;
  }

  /** Applies what it can of text values (attributes, URLs); returns the refusals. Never throws. */
  applyText(input: Readonly<Record<string, string>>): string[] {
    if (input === null || typeof input !== 'object')
      return [
        `applyText expects an object of state keys and their text, got ${input === null ? 'null' : typeof input}`,
      ];
    const errors = this.#ensureStore().applyLenient(input);
    this.#statusLine.keys(Object.keys(input), errors);
    return errors;
  }

  connectedCallback(): void {
    // The page events the panels follow (printing, fonts arriving), while an element is here.
    this.#releasePage ??= usePageEvents();
    try {
      if (this.getAttribute('webgl') === 'shared') setContextMode('shared');
      registerKatexFonts(this.ownerDocument);
      if (!this.shadowRoot) {
        const root = this.attachShadow({ mode: 'open' });
        // One constructed stylesheet shared by every element (strict-CSP safe), else a <style>.
        sharedSheet ??= constructSheet(`${katexRules}\n${panelCss}`);
        if (sharedSheet) root.adoptedStyleSheets = [sharedSheet];
        else {
          const style = h('style', {});
          style.textContent = `${katexRules}\n${panelCss}`;
          root.append(style);
        }
        const status = h('p', {
          class: 'status',
          role: 'status',
          'aria-live': 'polite',
          part: 'status',
        });
        this.#statusLine.attach(status);
        this.#body = h('div', { class: 'body' });
        // The shell resets every inherited property at the shadow boundary (styles.css).
        this.#shell = h('div', { class: 'shell' }, status, this.#body);
        root.append(this.#shell);
      }
      this.#applyAspect();
      this.#applyTheme();
      // Moved, not removed: still mounted, nothing to do (see disconnectedCallback).
      if (this.#panel && this.#store) return;
      this.#connectStore();
      this.#mount();
    } catch (e) {
      this.#report(`The panel could not start: ${e instanceof Error ? e.message : String(e)}`);
      if (import.meta.env.DEV) console.error(e);
    }
  }

  /**
   * Leaving the page. An element that a framework, an editor or a script only moves (removed
   * and put back within one task: `appendChild` to another parent, a keyed list reordered) is
   * back before the microtask runs, and keeps its store, its group, its panel and what it drew;
   * one that stays away is taken down then.
   */
  disconnectedCallback(): void {
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.#unmount();
      this.#disconnectStore();
      this.#releasePage?.();
      this.#releasePage = null;
    });
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    if (name === 'webgl') {
      // One context for the page from now on (the views give theirs back); `own` is the default.
      if (value === 'shared') setContextMode('shared');
      return;
    }
    if (!this.isConnected || !this.#store) return;
    try {
      if (name === 'present') {
        if (value === null && this.shadowRoot) leaveSlides(this.shadowRoot);
        // Larger type: every formula chooses its form again once the new size is laid out
        // (render/katex.ts listens; the element itself does not load KaTeX).
        window.dispatchEvent(new Event('perspective-lab:refit'));
      } else if (name === 'aspect') {
        this.#applyAspect();
      } else if (name === 'theme') {
        this.#applyTheme();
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
      this.#statusLine.attribute(name, rangeMessage(e));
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
      this.#statusLine.attribute(
        'aspect',
        `aspect: expected a ratio such as 16/9 or 1.5 between 0.25 and 4, got "${text.slice(0, 32)}"`,
      );
      return;
    }
    this.#statusLine.attribute('aspect', null);
    this.style.setProperty('--pl-aspect', String(ratio));
  }

  /**
   * `theme` = auto · light · dark (styles.css reads the attribute itself); anything else is
   * reported and reads as `auto`.
   */
  #applyTheme(): void {
    const text = this.getAttribute('theme');
    const theme = text?.trim().toLowerCase() ?? 'auto';
    const ok = (THEMES as readonly string[]).includes(theme);
    // The theme as read (` dark ` is dark): styles.css follows the shell's data-theme.
    if (ok && theme !== 'auto') this.#shell?.setAttribute('data-theme', theme);
    else this.#shell?.removeAttribute('data-theme');
    this.#statusLine.attribute(
      'theme',
      ok ? null : `theme: expected one of ${THEMES.join(', ')}, got "${(text ?? '').slice(0, 32)}"`,
    );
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
      this.#announce(state);
    });
    // The initial state, once, for a host that keeps its own copy (a framework's listener,
    // attached before the element joined the page, hears it): after this task's attributes.
    const store = this.#store;
    queueMicrotask(() => {
      if (this.#store === store) this.#announce(store.state);
    });
  }

  #announce(state: LabState): void {
    this.dispatchEvent(
      new CustomEvent('statechange', { detail: state, bubbles: true, composed: true }),
    );
  }

  #applyAttributes(input: Record<string, string>): void {
    this.#statusLine.keys(Object.keys(input), this.#store!.applyLenient(input));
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
    if (!(PANEL_NAMES as readonly string[]).includes(name)) {
      this.#statusLine.attribute(
        'panel',
        `panel: expected one of ${PANEL_NAMES.join(', ')}, got "${name.slice(0, 32)}"`,
      );
      return;
    }
    this.#statusLine.attribute('panel', null);
    const container = h('div', { class: 'panel-root', 'data-panel': name });
    this.#body.append(container);
    this.#panel = mountPanel(name, {
      store: this.#store,
      container,
      report: (m) => this.#report(m),
    });
    PerspectiveLabElement.#mounted++;
  }

  #unmount(): void {
    if (this.#panel) PerspectiveLabElement.#mounted--;
    this.#panel?.destroy();
    this.#panel = null;
    if (this.#body) this.#body.textContent = '';
  }

  /** A panel's message (a field's refusal, say), or null once it has nothing to say. */
  #report(message: string | null): void {
    this.#statusLine.panel(message);
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'perspective-lab': PerspectiveLabElement;
  }
  interface HTMLElementEventMap {
    /** `<perspective-lab>`: after every change from any source; `detail` is the new state. */
    statechange: CustomEvent<LabState>;
  }
}

/** Defines `<perspective-lab>` once per page; where there is no DOM, does nothing. */
export function definePerspectiveLab(): void {
  if (typeof customElements === 'undefined') return;
  if (!customElements.get('perspective-lab'))
    customElements.define('perspective-lab', PerspectiveLabElement);
}

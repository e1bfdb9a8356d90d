/**
 * Where a 3-D view's picture goes: through a WebGL context of its canvas's own (viewContexts.ts,
 * at most eight a page) or, in the one-context mode and past the cap, through the page's shared
 * renderer (sharedRenderer.ts), copied into a 2-D canvas — the view's canvas itself in the
 * one-context mode, else a copy under it, so that the canvas can still take a context of its
 * own when one is freed.
 */
import type { WebGLRenderer } from 'three';
import { contextMode } from './contextMode';
import type { SharedRenderer } from './sharedRenderer';
import { getSharedRenderer } from './sharedRenderer';
import type { ContextClient } from './viewContexts';
import { contextFor, releaseContext } from './viewContexts';

/** How long a view waits for its context to come back before it draws through the shared one. */
export const PENDING_MS = 600;

/** A context of the view's own, ready to draw through. */
export interface OwnRenderer {
  readonly renderer: WebGLRenderer;
  readonly lost: boolean;
}

export class ViewSurface {
  readonly #box: HTMLElement;
  readonly #canvas: HTMLCanvasElement;
  readonly #client: ContextClient;
  readonly #restored: () => void;
  /** The canvas has had a WebGL context of its own (so it can never take a 2-D one). */
  #hadGl = false;
  /** The canvas has had a 2-D context (the one-context mode), so it can never take WebGL. */
  #had2d = false;
  /** Where the shared renderer's picture goes once the canvas has had a WebGL context. */
  #copy: HTMLCanvasElement | null = null;
  /** Since when the view's context has been on its way back. */
  #pendingSince: number | undefined;
  #stopRestore: (() => void) | null = null;

  /**
   * `box` holds `canvas` (a copy goes under it); `client` is what the contexts ask of the view;
   * `restored` asks for a draw when the shared renderer's lost context comes back.
   */
  constructor(
    box: HTMLElement,
    canvas: HTMLCanvasElement,
    client: ContextClient,
    restored: () => void,
  ) {
    this.#box = box;
    this.#canvas = canvas;
    this.#client = client;
    this.#restored = restored;
  }

  /**
   * What to draw through now: the view's own context; 'wait' while its context is on its way
   * back (for up to `PENDING_MS`: should the browser be slow to give it back, the shared
   * renderer draws meanwhile, so a view never stays blank); or null for the shared renderer.
   */
  own(): OwnRenderer | 'wait' | null {
    const own = this.#had2d ? null : contextFor(this.#client, this.#canvas);
    if (own !== 'pending') {
      this.#pendingSince = undefined;
      if (own) this.#hadGl = true;
      return own;
    }
    this.#pendingSince ??= performance.now();
    return performance.now() - this.#pendingSince < PENDING_MS ? 'wait' : null;
  }

  /** Notes a draw through the view's own context: the copy, if any, is hidden under it. */
  drewOwn(): void {
    if (this.#copy) this.#copy.hidden = true;
  }

  /** The page's shared renderer (null when WebGL cannot start), followed for its restores. */
  shared(): SharedRenderer | null {
    const shared = getSharedRenderer();
    if (shared && !this.#stopRestore) this.#stopRestore = shared.onRestore(this.#restored);
    return shared;
  }

  /** The 2-D canvas the shared renderer's picture is copied into. */
  copyTarget(): HTMLCanvasElement {
    if (!this.#hadGl && (this.#had2d || contextMode() === 'shared')) {
      this.#had2d = true;
      return this.#canvas;
    }
    if (!this.#copy) {
      // Under the view's own canvas (which keeps the pointer, the focus and the name).
      this.#copy = document.createElement('canvas');
      this.#copy.className = 'copy';
      this.#copy.setAttribute('aria-hidden', 'true');
      this.#box.prepend(this.#copy);
    }
    this.#copy.hidden = false;
    // The copy sizes itself from its CSS box, which is the view canvas's.
    return this.#copy;
  }

  /** Gives the view's context back and stops following the shared renderer. */
  dispose(): void {
    this.#stopRestore?.();
    releaseContext(this.#client);
  }
}

/**
 * A 3-D view: a canvas on screen, a camera with orbit controls, and a scene drawn on demand,
 * into the canvas through a WebGL context of the view's own (viewContexts.ts) or, in the
 * one-context mode and past the cap of contexts, through the page's shared renderer, copied
 * into a 2-D canvas. When WebGL is unavailable the view says why, and the rest of the panel
 * keeps working.
 */
import {
  AmbientLight,
  Color,
  DirectionalLight,
  Mesh,
  PerspectiveCamera,
  Scene,
  Vector3,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { getSharedRenderer, webglFailure } from './sharedRenderer';
import { counters } from './counters';
import type { ContextClient } from './viewContexts';
import { contextFor, releaseContext, softwareRendering } from './viewContexts';
import { contextMode } from './contextMode';
import { CornerMask } from './cornerMask';
import { lettersOf } from './labelSet';
import type { ViewDrag } from './viewDrags';
import { ViewDrags } from './viewDrags';
import { TOUCH_WORDS, showTouchHint } from './touchHint';
import { ProgramGate, takeHeavyDraw, type CompilingRenderer } from './drawGates';
import { trackDue } from './settle';

export interface View3DOptions {
  /** What the view shows, in words: its accessible name. */
  readonly label: string;
  /**
   * What the view's keys do. A view with keys is a tab stop with role `application` (so that a
   * screen reader in browse mode lets its keys through) and this help linked to it by
   * `aria-describedby`; a view without keys is a picture (role `img`) and no tab stop.
   */
  readonly keys?: string;
  readonly cameraPosition?: readonly [number, number, number];
  readonly fov?: number;
  readonly background?: string;
}

let viewIds = 0;

/** How long a view is still before it is drawn again at twice the resolution. */
const FINE_DELAY_MS = 200;

/** How long a view waits for its context to come back before it draws through the shared one. */
const PENDING_MS = 600;

/** How long a view is still before what it shows is written out in words. */
const DESCRIBE_DELAY_MS = 250;

const PAUSED =
  'The 3-D view paused: the graphics context was lost. It resumes when the browser restores it.';

export class View3D {
  readonly element: HTMLDivElement;
  readonly canvas: HTMLCanvasElement;
  readonly scene = new Scene();
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  /** Called before each draw (to update the scene from the state). */
  beforeDraw: (() => void) | null = null;
  #frame = 0;
  #resize: ResizeObserver;
  #visibility: IntersectionObserver | null = null;
  /** True while the view is on (or near) the screen; only then does it draw. */
  #visible = typeof IntersectionObserver === 'undefined';
  #dirty = true;
  #wheel: (e: WheelEvent) => void;
  #stopRestore: (() => void) | null = null;
  #message: HTMLElement;
  #now: HTMLElement;
  /** The canvas has had a WebGL context of its own (so it can never take a 2-D one). */
  #hadGl = false;
  /** The canvas has had a 2-D context (the one-context mode), so it can never take WebGL. */
  #had2d = false;
  /** Where the shared renderer's picture goes once the canvas has had a WebGL context. */
  #copy: HTMLCanvasElement | null = null;
  readonly #client: ContextClient = {
    visible: () => this.#visible,
    lostChanged: (lost) => {
      this.#message.textContent = lost ? PAUSED : '';
      if (!lost) this.requestDraw();
    },
    released: () => this.requestDraw(),
  };
  /**
   * The canvas's size on the page (CSS px), from the resize observer: reading it from the
   * canvas in a frame whose readouts have just changed would make the browser lay out early.
   */
  #width = 0;
  #height = 0;
  #sized = false;
  /** The radius of the canvas's corners (CSS px): the box's, inside its border. */
  #radius = 0;
  readonly #corners = new CornerMask();
  readonly #drags: ViewDrags;
  #hideHint: () => void = () => {};
  #fineNext = false;
  #fineTimer: ReturnType<typeof setTimeout> | undefined;
  /** When the view last drew at its everyday resolution (performance.now()). */
  #lastDraw = 0;
  /** The renderer of the context this view last drew through (a new one draws fine at once). */
  #drawnBy: unknown = null;
  /** Its programs, compiled for each renderer before its first draw through it. */
  readonly #programs = new ProgramGate();
  /** Since when the view's context has been on its way back (see `drawNow`). */
  #pendingSince: number | undefined;
  /** Destroyed: a draw asked for before (a program compiled, a heavy draw put off) does nothing. */
  #destroyed = false;
  /** A draw asked for in a frame to come: after a heavy draw of another view, or a context's return. */
  #waiting = 0;
  /** Unregisters the view from what `whenSettled` waits for (settle.ts). */
  readonly #untrack: () => void;
  #said: string | (() => string) = '';
  #describing: ReturnType<typeof setTimeout> | undefined;
  draws = 0;

  constructor(options: View3DOptions) {
    counters.views++;
    this.element = document.createElement('div');
    this.element.className = 'view3d';
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('aria-label', options.label);
    this.#message = document.createElement('p');
    this.#message.className = 'view-message';
    // What the view now shows, in words (see `describe`), and, for a view with keys, its keys.
    this.#now = document.createElement('p');
    this.#now.className = 'visually-hidden';
    this.#now.id = `view-now-${++viewIds}`;
    const described = [this.#now.id];
    this.element.append(this.canvas, this.#message, this.#now);
    if (options.keys) {
      this.canvas.tabIndex = 0;
      this.canvas.setAttribute('role', 'application');
      this.canvas.setAttribute('aria-roledescription', '3-D view');
      const keys = document.createElement('p');
      keys.className = 'visually-hidden';
      keys.id = `view-keys-${viewIds}`;
      keys.textContent = `${options.keys} ${TOUCH_WORDS}`;
      this.element.append(keys);
      described.push(keys.id);
    } else {
      this.canvas.setAttribute('role', 'img');
    }
    this.canvas.setAttribute('aria-describedby', described.join(' '));
    if (options.keys) this.#hideHint = showTouchHint(this.element);

    this.camera = new PerspectiveCamera(options.fov ?? 40, 1, 0.05, 100);
    const [x, y, z] = options.cameraPosition ?? [2.7, 2.0, 4.0];
    this.camera.position.set(x, y, z);
    this.camera.lookAt(0, 0, 0);
    this.scene.background = options.background ? new Color(options.background) : null;
    this.scene.add(new AmbientLight('#ffffff', 1.4));
    const sun = new DirectionalLight('#ffffff', 2.2);
    sun.position.set(3, 5, 4);
    this.scene.add(sun);
    const fill = new DirectionalLight('#ffffff', 0.8);
    fill.position.set(-4, -2, -3);
    this.scene.add(fill);
    this.scene.add(this.#corners.mesh);

    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.target.set(0, 0, 0);
    this.controls.enablePan = false;
    // No scroll hijacking: the wheel scrolls the page; Ctrl + wheel (or a pinch) zooms the view.
    this.controls.enableZoom = false;
    this.#wheel = (e: WheelEvent) => {
      if (!e.ctrlKey) return;
      e.preventDefault();
      this.zoom(Math.exp(Math.max(-1, Math.min(1, e.deltaY * 0.01)) * 0.2));
    };
    this.canvas.addEventListener('wheel', this.#wheel, { passive: false });
    this.controls.minDistance = 2;
    this.controls.maxDistance = 20;
    this.controls.addEventListener('change', () => this.requestDraw());
    this.#drags = new ViewDrags(this);

    this.#resize = new ResizeObserver((entries) => {
      const box = entries[entries.length - 1]!.contentRect;
      this.#width = Math.round(box.width);
      this.#height = Math.round(box.height);
      this.#sized = true;
      // After layout, so the style is current and reading it costs nothing.
      const style = getComputedStyle(this.element);
      this.#radius = Math.max(
        0,
        (parseFloat(style.borderTopLeftRadius) || 0) - (parseFloat(style.borderTopWidth) || 0),
      );
      this.#corners.resize(this.#width, this.#height, this.#radius);
      this.requestDraw();
    });
    this.#resize.observe(this.canvas);
    this.#untrack = trackDue(() => this.#due());

    // WebGL starts lazily, when a view first nears the viewport; views off screen do not draw.
    if (typeof IntersectionObserver !== 'undefined') {
      this.#visibility = new IntersectionObserver(
        (entries) => {
          this.#visible = entries.some((e) => e.isIntersecting);
          if (this.#visible && this.#dirty) this.requestDraw();
        },
        { rootMargin: '200px' },
      );
      this.#visibility.observe(this.canvas);
    }
  }

  #ensureRenderer(): ReturnType<typeof getSharedRenderer> {
    const shared = getSharedRenderer();
    if (!shared) {
      this.#message.textContent = `3-D view unavailable: WebGL could not start (${webglFailure() || 'no WebGL'}). Every number and formula still works.`;
    } else if (!this.#stopRestore) {
      this.#stopRestore = shared.onRestore(() => this.requestDraw());
    }
    return shared;
  }

  /**
   * Says what the view now shows (its description, read with its name): the words, or a
   * function that makes them, called only once the view is still.
   */
  describe(text: string | (() => string)): void {
    // Written once the view is still for a moment: a screen reader reads it on demand, and a
    // write every frame of a drag would cost a layout pass each (and wording it, a little).
    this.#said = text;
    clearTimeout(this.#describing);
    this.#describing = setTimeout(() => {
      this.#describing = undefined;
      const said = typeof this.#said === 'string' ? this.#said : this.#said();
      if (this.#now.textContent !== said) this.#now.textContent = said;
    }, DESCRIBE_DELAY_MS);
  }

  /**
   * Counts a draw; the first is marked on the canvas (`data-drawn`), where a test or a host
   * can wait for the view's first picture instead of for a time.
   */
  #drew(): void {
    if (this.draws++ === 0) this.canvas.dataset.drawn = '';
  }

  /**
   * Whether a draw is on its way without further input: a frame asked for, a fine redraw armed,
   * programs compiling, a heavy draw or a context waited for, the description still to write.
   */
  #due(): boolean {
    return (
      !this.#destroyed &&
      (this.#frame !== 0 ||
        this.#fineTimer !== undefined ||
        this.#programs.compiling ||
        this.#waiting > 0 ||
        this.#describing !== undefined)
    );
  }

  /** Asks for a draw in `ms` ms (a frame, when `ms` is undefined), counted as due meanwhile. */
  #drawLater(ms?: number): void {
    this.#waiting++;
    const then = (): void => {
      this.#waiting--;
      this.requestDraw();
    };
    if (ms === undefined) requestAnimationFrame(then);
    else setTimeout(then, ms);
  }

  /** Schedules one draw on the next animation frame. */
  requestDraw(): void {
    this.#dirty = true;
    if (this.#destroyed || !this.#visible || this.#frame) return;
    this.#frame = requestAnimationFrame((time) => {
      this.#frame = 0;
      this.drawNow(time);
    });
  }

  /**
   * Whether a heavy draw (the first, or a fine one) must wait for the next frame, another view
   * having made one in this frame (`frameTime`: the animation frame's time; a draw outside a
   * frame never waits).
   */
  #waitForHeavy(heavy: boolean, frameTime: number | undefined): boolean {
    if (!heavy || frameTime === undefined) return false;
    if (takeHeavyDraw(frameTime)) return false;
    this.#dirty = true;
    this.#drawLater();
    return true;
  }

  /** Whether the scene's programs are ready for `renderer` (drawGates.ts); if not, a draw follows once they are. */
  #compiled(renderer: CompilingRenderer): boolean {
    return this.#programs.ready(
      renderer,
      this.scene,
      this.camera,
      () => this.beforeDraw?.(),
      () => this.requestDraw(),
    );
  }

  /**
   * Asks for the fine redraw once the view has not drawn for FINE_DELAY_MS: one timer, which
   * a drag's frames move on by writing the time of their draw, not by setting it again.
   */
  #armFine(ms: number): void {
    this.#fineTimer = setTimeout(() => {
      const still = performance.now() - this.#lastDraw;
      if (still < FINE_DELAY_MS) {
        this.#armFine(FINE_DELAY_MS - still);
        return;
      }
      this.#fineTimer = undefined;
      this.#fineNext = true;
      this.requestDraw();
    }, ms);
  }

  /** Draws immediately (`frameTime`: the animation frame it draws in, when it does). */
  drawNow(frameTime?: number): void {
    if (this.#destroyed || !this.#visible) return;
    if (!this.#sized) {
      // Before the resize observer's first report (read once, not in every frame).
      this.#width = this.canvas.clientWidth;
      this.#height = this.canvas.clientHeight;
    }
    if (this.#width === 0) return;
    let own = this.#had2d ? null : contextFor(this.#client, this.canvas);
    if (own === 'pending') {
      // Drawn when the context is back; should the browser be slow to give it back, through the
      // shared renderer meanwhile: a view never stays blank.
      this.#pendingSince ??= performance.now();
      if (performance.now() - this.#pendingSince < PENDING_MS) {
        this.#dirty = true;
        this.#drawLater(PENDING_MS);
        return;
      }
      own = null;
    } else this.#pendingSince = undefined;
    if (own?.lost) {
      this.#message.textContent = PAUSED;
      return;
    }
    this.#dirty = false;
    const aspect = this.#width / Math.max(1, this.#height);
    if (Math.abs(this.camera.aspect - aspect) > 1e-9) {
      this.camera.aspect = aspect;
      this.camera.updateProjectionMatrix();
    }
    // What is read from the camera before the render (a panel's beforeDraw, the letters'
    // anchors) sees where it is now: renderer.render() would bring it up to date only after.
    this.camera.updateMatrixWorld();
    if (own) {
      this.#hadGl = true;
      if (!this.#compiled(own.renderer)) {
        this.#dirty = true;
        return;
      }
      // The first draw through this context (the view's first, or after its context came back).
      const first = own.renderer !== this.#drawnBy;
      if (this.#waitForHeavy(first || this.#fineNext, frameTime)) return;
      // Without multisampling (a software rasteriser), a view that has been still for a moment
      // is drawn once more at twice the resolution, which the browser scales down: smooth
      // edges at rest, at no cost to the frames of a drag. A first draw is made fine at once:
      // on a reader's page the canvas is sized once, not at 1× and then again at 2× (each
      // size a new drawing buffer, and a new layer for the compositor).
      const fine = this.#fineNext || (softwareRendering() && first);
      this.#fineNext = false;
      if (softwareRendering() && !fine) {
        this.#lastDraw = performance.now();
        if (this.#fineTimer === undefined) this.#armFine(FINE_DELAY_MS);
      }
      const dpr = Math.min(window.devicePixelRatio || 1, 2) * (fine ? 2 : 1);
      const w = Math.max(1, Math.round(this.#width * dpr));
      const h = Math.max(1, Math.round(this.#height * dpr));
      if (this.canvas.width !== w || this.canvas.height !== h) own.renderer.setSize(w, h, false);
      this.beforeDraw?.();
      this.#markLetters();
      own.renderer.render(this.scene, this.camera);
      this.#drawnBy = own.renderer;
      counters.lastDraw.triangles = own.renderer.info.render.triangles;
      counters.lastDraw.calls = own.renderer.info.render.calls;
      if (this.#copy) this.#copy.hidden = true;
      if (fine) this.canvas.dataset.detail = 'fine';
      else delete this.canvas.dataset.detail;
      this.#drew();
      if (this.#message.textContent) this.#message.textContent = '';
      return;
    }
    if (this.#waitForHeavy(this.draws === 0, frameTime)) return;
    const shared = this.#ensureRenderer();
    if (!shared) return;
    this.beforeDraw?.();
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    const size = { width: this.#width * dpr, height: this.#height * dpr };
    if (shared.draw(this.scene, this.camera, this.#copyTarget(), size)) {
      this.#drew();
      if (this.#message.textContent) this.#message.textContent = '';
    } else if (shared.lost) {
      this.#message.textContent = PAUSED;
    }
  }

  /**
   * For tests and automation (when the canvas has `data-want-anchors`): where each letter of
   * the scene's letter meshes is on the canvas, CSS px, as `data-letters`.
   */
  #markLetters(): void {
    if (this.canvas.dataset.wantAnchors === undefined) return;
    this.scene.updateMatrixWorld(true);
    const at: Record<string, [number, number]> = {};
    this.scene.traverse((o) => {
      if (o.name !== 'letters' || !(o instanceof Mesh) || !o.visible) return;
      for (const l of lettersOf(o)) {
        const p = l.at.project(this.camera);
        at[l.text] = [((p.x + 1) / 2) * this.#width, ((1 - p.y) / 2) * this.#height];
      }
    });
    this.canvas.dataset.letters = JSON.stringify(at);
  }

  /** The 2-D canvas the shared renderer's picture is copied into. */
  #copyTarget(): HTMLCanvasElement {
    // The view's canvas itself only in the one-context mode; otherwise a copy under it, so that
    // the canvas can still take a context of its own when one is free.
    if (!this.#hadGl && (this.#had2d || contextMode() === 'shared')) {
      this.#had2d = true;
      return this.canvas;
    }
    if (!this.#copy) {
      // Under the view's own canvas (which keeps the pointer, the focus and the name).
      this.#copy = document.createElement('canvas');
      this.#copy.className = 'copy';
      this.#copy.setAttribute('aria-hidden', 'true');
      this.element.prepend(this.#copy);
    }
    this.#copy.hidden = false;
    // The copy sizes itself from its CSS box, which is the view canvas's.
    return this.#copy;
  }

  /**
   * Lets a drag that starts on something of the view's own (a handle, the object, a ring) take
   * the pointer instead of orbiting, by mouse, pen or finger (viewDrags.ts). Returns the function
   * that removes it.
   */
  onDrag<T>(drag: ViewDrag<T>): () => void {
    return this.#drags.add(drag);
  }

  /** Moves the camera towards (factor < 1) or away from the target, within the allowed distances. */
  zoom(factor: number): void {
    const offset = this.camera.position.clone().sub(this.controls.target).multiplyScalar(factor);
    const len = offset.length();
    if (len < this.controls.minDistance || len > this.controls.maxDistance) return;
    this.camera.position.copy(this.controls.target).add(offset);
    this.controls.update();
    this.requestDraw();
  }

  /** Orbits the camera about the target by small angles (keyboard equivalent of a drag). */
  orbit(dAzimuth: number, dPolar: number): void {
    const offset = new Vector3().subVectors(this.camera.position, this.controls.target);
    const r = offset.length();
    let az = Math.atan2(offset.x, offset.z) + dAzimuth;
    let pol = Math.acos(Math.max(-1, Math.min(1, offset.y / r))) + dPolar;
    pol = Math.max(0.05, Math.min(Math.PI - 0.05, pol));
    az = ((az + Math.PI) % (2 * Math.PI)) - Math.PI;
    offset.set(
      r * Math.sin(pol) * Math.sin(az),
      r * Math.cos(pol),
      r * Math.sin(pol) * Math.cos(az),
    );
    this.camera.position.copy(this.controls.target).add(offset);
    this.camera.lookAt(this.controls.target);
    this.controls.update();
    this.requestDraw();
  }

  destroy(): void {
    this.#destroyed = true;
    counters.views--;
    cancelAnimationFrame(this.#frame);
    clearTimeout(this.#describing);
    this.#untrack();
    clearTimeout(this.#fineTimer);
    this.#fineTimer = undefined;
    this.#resize.disconnect();
    this.#visibility?.disconnect();
    this.canvas.removeEventListener('wheel', this.#wheel);
    this.#stopRestore?.();
    releaseContext(this.#client);
    this.#corners.dispose();
    this.#drags.dispose();
    this.#hideHint();
    this.controls.dispose();
    this.element.remove();
  }
}

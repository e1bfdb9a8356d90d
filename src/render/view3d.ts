/**
 * A 3-D view: a canvas on screen, a camera with orbit controls, and a scene drawn on demand,
 * into the canvas through a WebGL context of the view's own (viewContexts.ts) or, in the
 * one-context mode and past the cap of contexts, through the page's shared renderer, copied
 * into a 2-D canvas. When WebGL is unavailable the view says why, and the rest of the panel
 * keeps working.
 */
import { Color, PerspectiveCamera, Scene } from 'three';
import type { WebGLRenderer } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { webglFailure } from './sharedRenderer';
import { counters } from './counters';
import type { ContextClient } from './viewContexts';
import { softwareRendering } from './viewContexts';
import type { OwnRenderer } from './viewSurface';
import { PENDING_MS, ViewSurface } from './viewSurface';
import { CornerMask } from './cornerMask';
import type { ViewDrag } from './viewDrags';
import { ViewDrags } from './viewDrags';
import { ProgramGate, takeHeavyDraw } from './drawGates';
import { warmPipelines } from './pipelineWarmup';
import { trackDue } from './settle';
import { ViewWords } from './viewWords';
import { addLights, orbitCamera, zoomCamera } from './viewCamera';
import { markLetters } from './viewLetters';
import { FineRedraw } from './fineRedraw';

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
  readonly #reach = (): void => {
    this.#reached = true;
  };
  #message: HTMLElement;
  readonly #words: ViewWords;
  /** Its own context, or the shared renderer's copy (viewSurface.ts). */
  readonly #surface: ViewSurface;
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
  /** The draw at twice the resolution once still, on a software rasteriser. */
  readonly #fine = new FineRedraw(() => this.requestDraw());
  /** The renderer of the context this view last drew through (a new one draws fine at once). */
  #drawnBy: unknown = null;
  /** Its programs, compiled for each renderer before its first draw through it. */
  readonly #programs = new ProgramGate();
  /** Destroyed: a draw asked for before (a program compiled, a heavy draw put off) does nothing. */
  #destroyed = false;
  /** A draw asked for in a frame to come: after a heavy draw of another view, or a context's return. */
  #waiting = 0;
  /** The reader has reached for the view (a pointer on it, a key) since its last warm-up ended: the next or present one stops. */
  #reached = false;
  /** Unregisters the view from what `whenSettled` waits for (settle.ts). */
  readonly #untrack: () => void;
  draws = 0;

  constructor(options: View3DOptions) {
    counters.views++;
    this.element = document.createElement('div');
    this.element.className = 'view3d';
    this.canvas = document.createElement('canvas');
    this.#message = document.createElement('p');
    this.#message.className = 'view-message';
    this.element.append(this.canvas, this.#message);
    // Its name and role, what it now shows in words (see `describe`), and its keys' help.
    this.#words = new ViewWords(this.element, this.canvas, options.label, options.keys);
    const client: ContextClient = {
      visible: () => this.#visible,
      lostChanged: (lost) => {
        this.#message.textContent = lost ? PAUSED : '';
        if (!lost) this.requestDraw();
      },
      released: () => this.requestDraw(),
    };
    this.#surface = new ViewSurface(this.element, this.canvas, client, () => this.requestDraw());

    this.camera = new PerspectiveCamera(options.fov ?? 40, 1, 0.05, 100);
    const [x, y, z] = options.cameraPosition ?? [2.7, 2.0, 4.0];
    this.camera.position.set(x, y, z);
    this.camera.lookAt(0, 0, 0);
    this.scene.background = options.background ? new Color(options.background) : null;
    addLights(this.scene);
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
    this.canvas.addEventListener('pointerdown', this.#reach);
    this.canvas.addEventListener('keydown', this.#reach);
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

  /**
   * Says what the view now shows (its description, read with its name): the words, or a
   * function that makes them, called only once the view is still (viewWords.ts).
   */
  describe(text: string | (() => string)): void {
    this.#words.describe(text);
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
        this.#fine.armed ||
        this.#programs.compiling ||
        this.#waiting > 0 ||
        this.#words.due)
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
  #compiled(renderer: WebGLRenderer): boolean {
    return this.#programs.ready(
      renderer,
      this.scene,
      this.camera,
      () => this.beforeDraw?.(),
      () => this.requestDraw(),
      softwareRendering() ? () => this.#warm(renderer) : undefined,
    );
  }

  /**
   * Makes the scene's pipelines one object at a time, on a software rasteriser
   * (pipelineWarmup.ts), with the canvas sized first for the draw that follows (a first draw
   * there is a fine one), so that the new drawing buffer's cost falls in a task of its own too.
   */
  #warm(renderer: WebGLRenderer): Promise<void> {
    if (this.#destroyed) return Promise.resolve();
    const [w, h] = this.#drawingSize(true);
    if (this.canvas.width !== w || this.canvas.height !== h) renderer.setSize(w, h, false);
    const over = (): void => {
      this.#reached = false;
    };
    const warming = warmPipelines(renderer, this.scene, this.camera, null, () => this.#reached);
    void warming.then(over, over);
    return warming;
  }

  /** The canvas's size in device pixels for an everyday draw, or a fine one (twice as fine). */
  #drawingSize(fine: boolean): [number, number] {
    const dpr = Math.min(window.devicePixelRatio || 1, 2) * (fine ? 2 : 1);
    return [
      Math.max(1, Math.round(this.#width * dpr)),
      Math.max(1, Math.round(this.#height * dpr)),
    ];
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
    const own = this.#surface.own();
    if (own === 'wait') {
      // Drawn when its context is back (or, should that be slow, through the shared renderer).
      this.#dirty = true;
      this.#drawLater(PENDING_MS);
      return;
    }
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
    if (own) this.#drawOwn(own, frameTime);
    else this.#drawShared(frameTime);
  }

  /** Draws through the view's own context (viewContexts.ts). */
  #drawOwn(own: OwnRenderer, frameTime: number | undefined): void {
    if (!this.#compiled(own.renderer)) {
      this.#dirty = true;
      return;
    }
    // The first draw through this context (the view's first, or after its context came back).
    const first = own.renderer !== this.#drawnBy;
    if (this.#waitForHeavy(first || this.#fine.next, frameTime)) return;
    // On a software rasteriser a still view is drawn again finely (fineRedraw.ts), and a first
    // draw is made fine at once: on a reader's page the canvas is sized once, not at 1× and then
    // at 2× (each size a new drawing buffer, and a new layer for the compositor).
    const fine = this.#fine.take() || (softwareRendering() && first);
    if (softwareRendering() && !fine) this.#fine.drewEveryday();
    const [w, h] = this.#drawingSize(fine);
    if (this.canvas.width !== w || this.canvas.height !== h) own.renderer.setSize(w, h, false);
    this.beforeDraw?.();
    markLetters(this.canvas, this.scene, this.camera, this.#width, this.#height);
    own.renderer.render(this.scene, this.camera);
    this.#drawnBy = own.renderer;
    counters.lastDraw.triangles = own.renderer.info.render.triangles;
    counters.lastDraw.calls = own.renderer.info.render.calls;
    this.#surface.drewOwn();
    if (fine) this.canvas.dataset.detail = 'fine';
    else delete this.canvas.dataset.detail;
    this.#drew();
    if (this.#message.textContent) this.#message.textContent = '';
  }

  /** Draws through the page's shared renderer, into a 2-D canvas (sharedRenderer.ts). */
  #drawShared(frameTime: number | undefined): void {
    const shared = this.#surface.shared();
    if (!shared) {
      this.#message.textContent = `3-D view unavailable: WebGL could not start (${webglFailure() || 'no WebGL'}). Every number and formula still works.`;
      return;
    }
    if (!shared.lost && !this.#compiled(shared.renderer)) {
      this.#dirty = true;
      return;
    }
    if (this.#waitForHeavy(this.draws === 0, frameTime)) return;
    this.beforeDraw?.();
    const [width, height] = this.#drawingSize(false);
    const size = { width, height };
    if (shared.draw(this.scene, this.camera, this.#surface.copyTarget(), size)) {
      this.#drew();
      if (this.#message.textContent) this.#message.textContent = '';
    } else if (shared.lost) {
      this.#message.textContent = PAUSED;
    }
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
    if (!zoomCamera(this.camera, this.controls, factor)) return;
    this.controls.update();
    this.requestDraw();
  }

  /** Orbits the camera about the target by small angles (keyboard equivalent of a drag). */
  orbit(dAzimuth: number, dPolar: number): void {
    orbitCamera(this.camera, this.controls, dAzimuth, dPolar);
    this.controls.update();
    this.requestDraw();
  }

  destroy(): void {
    this.#destroyed = true;
    counters.views--;
    cancelAnimationFrame(this.#frame);
    this.#words.dispose();
    this.#untrack();
    this.#fine.dispose();
    this.#resize.disconnect();
    this.#visibility?.disconnect();
    this.canvas.removeEventListener('wheel', this.#wheel);
    this.canvas.removeEventListener('pointerdown', this.#reach);
    this.canvas.removeEventListener('keydown', this.#reach);
    this.#surface.dispose();
    this.#corners.dispose();
    this.#drags.dispose();
    this.controls.dispose();
    this.element.remove();
  }
}

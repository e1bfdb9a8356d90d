/**
 * One WebGL renderer for every 3-D view on the page: browsers cap live WebGL contexts (Chrome
 * at 16), and an article may embed twenty panels. Each view owns an ordinary 2-D canvas on
 * screen; the shared renderer draws the view's scene off screen and the result is copied into
 * the view's canvas. Views draw on demand (after a change), never in a busy loop.
 */
import { Vector2, WebGLRenderer } from 'three';
import type { Camera, Scene } from 'three';
import { counters } from './counters';

export interface SharedRenderer {
  /**
   * Draws `scene` through `camera` into `target`, sized to its CSS box × devicePixelRatio, or to
   * `size` in device pixels (for a canvas off the page, such as one eye of a stereo pair).
   */
  draw(
    scene: Scene,
    camera: Camera,
    target: HTMLCanvasElement,
    size?: { readonly width: number; readonly height: number },
  ): boolean;
  /** True while the WebGL context is lost (views then keep their last picture). */
  readonly lost: boolean;
  /** Calls `fn` when a lost context comes back, so views can draw again. */
  onRestore(fn: () => void): () => void;
  readonly renderer: WebGLRenderer;
}

let shared: SharedRenderer | null | undefined;
let failure = '';

/** Why WebGL is unavailable, after `getSharedRenderer` returned null. */
export function webglFailure(): string {
  return failure;
}

/** The page's shared renderer, created on first use; null when WebGL is unavailable. */
export function getSharedRenderer(): SharedRenderer | null {
  if (shared !== undefined) return shared;
  try {
    const canvas = document.createElement('canvas');
    const renderer = new WebGLRenderer({
      canvas,
      antialias: true,
      alpha: true,
      preserveDrawingBuffer: false,
    });
    renderer.setPixelRatio(1); // sizes below are already in device pixels
    counters.contexts++;
    let lost = false;
    const restoreListeners = new Set<() => void>();
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault(); // allow restoration
      lost = true;
    });
    canvas.addEventListener('webglcontextrestored', () => {
      lost = false;
      for (const fn of [...restoreListeners]) fn();
    });
    shared = {
      renderer,
      get lost() {
        return lost;
      },
      onRestore(fn) {
        restoreListeners.add(fn);
        return () => restoreListeners.delete(fn);
      },
      draw(scene, camera, target, size) {
        if (lost) return false;
        const dpr = Math.min(window.devicePixelRatio || 1, 2);
        const w = Math.max(1, Math.round(size?.width ?? target.clientWidth * dpr));
        const h = Math.max(1, Math.round(size?.height ?? target.clientHeight * dpr));
        if (target.width !== w || target.height !== h) {
          target.width = w;
          target.height = h;
        }
        const have = renderer.getSize(tmp);
        if (have.x < w || have.y < h)
          renderer.setSize(Math.max(w, have.x), Math.max(h, have.y), false);
        renderer.setViewport(0, 0, w, h);
        renderer.setScissor(0, 0, w, h);
        renderer.setScissorTest(true);
        renderer.render(scene, camera);
        counters.lastDraw.triangles = renderer.info.render.triangles;
        counters.lastDraw.calls = renderer.info.render.calls;
        const ctx = target.getContext('2d');
        if (!ctx) return false;
        ctx.clearRect(0, 0, w, h);
        // The drawing is at the bottom-left of the (possibly larger) shared canvas.
        ctx.drawImage(canvas, 0, canvas.height - h, w, h, 0, 0, w, h);
        return true;
      },
    };
  } catch (e) {
    failure = e instanceof Error ? e.message : String(e);
    shared = null;
  }
  return shared;
}

const tmp = new Vector2();

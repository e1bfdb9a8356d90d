/**
 * What keeps a 3-D view's costly work from stalling the page: one heavy draw a frame on the
 * whole page (a view's first draw, which sizes its canvas, or a fine one at twice the
 * resolution), and each view's shader programs compiled before its first draw, without waiting
 * for them where the context compiles in parallel (KHR_parallel_shader_compile), and on a
 * software rasteriser its pipelines made one object at a time (pipelineWarmup.ts).
 */
import type { PerspectiveCamera, Scene } from 'three';

/**
 * The animation frame (its time) in which a view last made a heavy draw. A page of panels
 * coming on screen together would otherwise make them all in one long frame, and the reader's
 * scroll would wait for it.
 */
let heavyFrame = -1;

/**
 * Takes the page's one heavy draw of the frame at `frameTime`: true if it was free (and is now
 * taken), false if another view has made one in this frame already.
 */
export function takeHeavyDraw(frameTime: number): boolean {
  if (heavyFrame === frameTime) return false;
  heavyFrame = frameTime;
  return true;
}

/** What the gate needs of a three.js WebGLRenderer. */
export interface CompilingRenderer {
  compileAsync(s: Scene, c: PerspectiveCamera): Promise<unknown>;
}

/** A view's programs, compiled once for each renderer it draws through. */
export class ProgramGate {
  #compiledFor: unknown = null;
  #compiling = false;

  /** Whether programs are being compiled (a draw follows once they are). */
  get compiling(): boolean {
    return this.#compiling;
  }

  /**
   * Whether the scene's programs are compiled for `renderer`. If not, compiles them (calling
   * `before` first, so that the scene is complete), then runs `warm` if given (the pipelines of
   * a software rasteriser, pipelineWarmup.ts), and calls `then` once all is done. Should the
   * compile or the warming fail (a context lost meanwhile), `then` is called all the same: the
   * draw that follows finds out, and says so.
   */
  ready(
    renderer: CompilingRenderer,
    scene: Scene,
    camera: PerspectiveCamera,
    before: () => void,
    then: () => void,
    warm?: () => Promise<void>,
  ): boolean {
    if (this.#compiledFor === renderer) return true;
    if (this.#compiling) return false;
    this.#compiling = true;
    before();
    const done = (): void => {
      this.#compiling = false;
      this.#compiledFor = renderer;
      then();
    };
    const compiled = renderer.compileAsync(scene, camera);
    (warm ? compiled.then(warm) : compiled).then(done, done);
    return false;
  }
}

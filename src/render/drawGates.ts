/**
 * What keeps a 3-D view's costly work from stalling the page: one heavy draw a frame on the
 * whole page (a view's first draw, which sizes its canvas, or a fine one at twice the
 * resolution), and each view's shader programs compiled before its first draw, without waiting
 * for them where the context compiles in parallel (KHR_parallel_shader_compile), and given time
 * to compile behind the page where it cannot say (a software rasteriser).
 */
import type { PerspectiveCamera, Scene } from 'three';

/**
 * The animation frame (its time) in which a view last made a heavy draw. A page of panels
 * coming on screen together would otherwise make them all in one long frame, and the reader's
 * scroll would wait for it.
 */
let heavyFrame = -1;
/**
 * On a software rasteriser (counters.software), the least time between two heavy draws. The
 * GPU process draws on the CPU, behind the page: a draw asked for before the last one is done
 * waits for it at the next call that must read back (a canvas sized, a program's uniforms), and
 * the page's main thread waits with it. Paced, each is done by the time the next comes.
 */
const SOFTWARE_HEAVY_GAP_MS = 200;
let heavyAt = -Infinity;

/**
 * Takes the page's one heavy draw of the frame at `frameTime`: true if it was free (and is now
 * taken), false if another view has made one in this frame already (or, drawing in software,
 * too short a time ago).
 */
export function takeHeavyDraw(frameTime: number, software = false): boolean {
  if (heavyFrame === frameTime) return false;
  if (software && frameTime - heavyAt < SOFTWARE_HEAVY_GAP_MS && frameTime >= heavyAt) return false;
  heavyFrame = frameTime;
  heavyAt = frameTime;
  return true;
}

/**
 * Where a context cannot say whether a program is compiled without waiting for it (no
 * KHR_parallel_shader_compile: SwiftShader, llvmpipe), how long to leave each new program to
 * compile in the GPU process before the first draw asks for its uniforms (which waits for it).
 */
const BLIND_COMPILE_MS = 80;

/** What the gate needs of a three.js WebGLRenderer. */
export interface CompilingRenderer {
  compileAsync(s: Scene, c: PerspectiveCamera): Promise<unknown>;
  extensions: { has(name: string): boolean };
  info: { programs: readonly unknown[] | null };
}

/** A view's programs, compiled once for each renderer it draws through. */
export class ProgramGate {
  #compiledFor: unknown = null;
  #compiling = false;

  /**
   * Whether the scene's programs are compiled for `renderer`. If not, compiles them (calling
   * `before` first, so that the scene is complete) and calls `then` once they are.
   */
  ready(
    renderer: CompilingRenderer,
    scene: Scene,
    camera: PerspectiveCamera,
    before: () => void,
    then: () => void,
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
    const had = renderer.info.programs?.length ?? 0;
    const blind = !renderer.extensions.has('KHR_parallel_shader_compile');
    renderer.compileAsync(scene, camera).then(() => {
      const fresh = (renderer.info.programs?.length ?? 0) - had;
      if (blind && fresh > 0) setTimeout(done, fresh * BLIND_COMPILE_MS);
      else done();
    }, done);
    return false;
  }
}

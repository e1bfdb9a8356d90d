/**
 * A scene's pipelines, built one object at a time before its first draw through a context, in
 * tasks that yield to the browser.
 *
 * On a software rasteriser (SwiftShader, llvmpipe) the first draw of an object through a new
 * context costs the rasteriser a compile of its own (the pipeline of that program, that kind of
 * primitive and that blend): 20–70 ms an object here, 150–300 ms for a view's first picture.
 * The page waits for all of it in one task, at the first read of the picture (the compositor's
 * copy of the canvas). Drawn alone, one object after the other, each into one pixel of the
 * canvas and read back at once, the same work comes in pieces that each fit in a short task;
 * the view's real first draw then finds every pipeline made. On a real GPU pipelines are cheap,
 * and this is not used (view3d.ts asks for it only on a software rasteriser).
 */
import { Color, Vector4 } from 'three';
import type { Camera, Object3D, Scene, WebGLRenderer, WebGLRenderTarget } from 'three';
import { counters } from './counters';
import { beginWork, runInSlices, yieldToBrowser } from './settle';

/** What a scene draws: the objects that reach the renderer with a material of their own. */
function drawables(scene: Scene): Object3D[] {
  const found: Object3D[] = [];
  scene.traverseVisible((o) => {
    const kind = o as Object3D & {
      isMesh?: boolean;
      isLine?: boolean;
      isPoints?: boolean;
      isSprite?: boolean;
      material?: unknown;
    };
    if (kind.material && (kind.isMesh || kind.isLine || kind.isPoints || kind.isSprite))
      found.push(o);
  });
  return found;
}

const clearColor = new Color();
const pixel = new Uint8Array(4);
const targetScissor = new Vector4();

/**
 * Runs `work` with `renderer` aimed at one pixel, the bottom-left, of `target` (its first face,
 * for a cube) or of the canvas when `target` is null; the renderer's target and the target's
 * (or the canvas's) scissor are as they were afterwards.
 */
function inOnePixel(
  renderer: WebGLRenderer,
  target: WebGLRenderTarget | null,
  work: () => void,
): void {
  const before = renderer.getRenderTarget();
  const scissorTest = target?.scissorTest ?? false;
  if (target) {
    targetScissor.copy(target.scissor);
    target.scissor.set(0, 0, 1, 1);
    target.scissorTest = true;
  } else {
    renderer.setScissorTest(true);
    renderer.setScissor(0, 0, 1, 1);
  }
  renderer.setRenderTarget(target, 0);
  try {
    work();
  } finally {
    if (target) {
      target.scissor.copy(targetScissor);
      target.scissorTest = scissorTest;
    } else renderer.setScissorTest(false);
    renderer.setRenderTarget(before);
  }
}

/**
 * Draws `object` alone (the other drawables hidden, itself never culled), or the whole scene
 * when `object` is null, into one pixel of `target` or of the canvas (`inOnePixel`).
 */
function drawAlone(
  renderer: WebGLRenderer,
  scene: Scene,
  camera: Camera,
  object: Object3D | null,
  target: WebGLRenderTarget | null,
): void {
  const all = drawables(scene);
  const shown = all.map((o) => o.visible);
  const culled = object?.frustumCulled ?? true;
  if (object) {
    for (const o of all) o.visible = o === object;
    object.frustumCulled = false;
  }
  try {
    inOnePixel(renderer, target, () => renderer.render(scene, camera));
  } finally {
    if (object) object.frustumCulled = culled;
    all.forEach((o, i) => (o.visible = shown[i]!));
  }
}

/**
 * Reads back the canvas's bottom-left pixel, which waits for everything drawn before it, then
 * clears that pixel (the canvas shows nothing of the step).
 */
function readAndClear(renderer: WebGLRenderer): void {
  renderer.getClearColor(clearColor);
  const alpha = renderer.getClearAlpha();
  inOnePixel(renderer, null, () => {
    try {
      const gl = renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      renderer.setClearColor(0x000000, 0);
      renderer.clear();
    } finally {
      renderer.setClearColor(clearColor, alpha);
    }
  });
}

/**
 * Draws each visible object of `scene` alone through `renderer`, then the whole scene, into one
 * pixel — of `target` (its first face, for a cube map) when given, else of the canvas — and
 * reads a pixel of the canvas back after each, so that the rasteriser builds the pipelines (and
 * three.js links the programs) now, in that step; the steps start in a task of their own and
 * yield to the browser between them (settle.ts's slices). Objects are drawn alone even where the
 * camera does not see them. The canvas's pixel is cleared again after each step. The scene is
 * left as it was found (visibility and culling restored within the step that changed them), as
 * are the renderer's target, scissor and clear colour; a scene whose objects change between
 * steps is no harm: what was drawn has its pipeline, what was not is made at its first draw.
 *
 * Resolves once all has been drawn, or at once for an empty scene, or at the first step after
 * `stop` says true (the reader has reached for the view: input wins, and the draw that answers
 * it makes what is left); a lost context (reads return nothing) only makes the steps cheap. An
 * exception from three.js rejects it.
 */
export function warmPipelines(
  renderer: WebGLRenderer,
  scene: Scene,
  camera: Camera,
  target: WebGLRenderTarget | null = null,
  stop: () => boolean = () => false,
): Promise<void> {
  const objects = drawables(scene);
  if (objects.length === 0) return Promise.resolve();
  // First a step that only clears a pixel of the target, which makes it (and, in a context used
  // for the first time, the rasteriser's own first work) a task of its own. Then each object
  // alone, then all of them together: the rasteriser has work of its own, as long again, the
  // first time a scene's objects are drawn in one pass (measured: about 60 ms a view here,
  // whatever its size; a draw after it takes 2–20 ms).
  const steps: ('clear' | 'all' | Object3D)[] = ['clear', ...objects, 'all'];
  let next = 0;
  // Not in the task that asked (an animation frame, often, with other views' draws in it).
  const asked = beginWork();
  const step = (): boolean => {
    if (stop()) return false; // input came: the draw that answers it makes what is left
    const what = steps[next++]!;
    // (The canvas's pixel is cleared by readAndClear.)
    if (what === 'clear') {
      if (target) inOnePixel(renderer, target, () => renderer.clear());
    } else if (what === 'all') drawAlone(renderer, scene, camera, null, target);
    // (An object may have been taken out of the scene meanwhile.)
    else if (what.parent) drawAlone(renderer, scene, camera, what, target);
    readAndClear(renderer);
    counters.pipelineSteps++;
    return next < steps.length;
  };
  return yieldToBrowser().then(() => {
    const run = runInSlices(step);
    asked();
    return run;
  });
}

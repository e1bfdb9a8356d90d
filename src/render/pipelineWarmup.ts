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
import { Color } from 'three';
import type { Camera, Object3D, Scene, WebGLRenderer } from 'three';
import { runInSlices } from './settle';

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

/**
 * Draws each visible object of `scene` alone through `renderer` (its programs compiled already),
 * into the canvas's bottom-left pixel, and reads that pixel back, so that the rasteriser builds
 * the object's pipeline now, in this step; between steps the browser runs what waits. The pixel
 * is cleared again after each step. The scene is left as it was found (every object's
 * visibility restored within the step that changed it), and a scene whose objects change between
 * steps is no harm: what was drawn has its pipeline, what was not is made at the first draw.
 *
 * Resolves once every object has been drawn, or at once for an empty scene; a lost context
 * (reads return nothing) only makes the steps cheap.
 */
export function warmPipelines(
  renderer: WebGLRenderer,
  scene: Scene,
  camera: Camera,
): Promise<void> {
  const objects = drawables(scene);
  let next = 0;
  return runInSlices(() => {
    if (next >= objects.length) return false;
    const object = objects[next++]!;
    if (!object.parent) return next < objects.length; // taken out of the scene meanwhile
    const all = drawables(scene);
    const shown = all.map((o) => o.visible);
    for (const o of all) o.visible = o === object;
    renderer.getClearColor(clearColor);
    const alpha = renderer.getClearAlpha();
    renderer.setScissorTest(true);
    renderer.setScissor(0, 0, 1, 1);
    try {
      renderer.render(scene, camera);
      const gl = renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      renderer.setClearColor(0x000000, 0);
      renderer.clear();
    } finally {
      renderer.setClearColor(clearColor, alpha);
      renderer.setScissorTest(false);
      all.forEach((o, i) => (o.visible = shown[i]!));
    }
    return next < objects.length;
  });
}

/**
 * For tests and automation: where each letter of a scene's letter meshes is on its canvas.
 */
import type { PerspectiveCamera, Scene } from 'three';
import { Mesh } from 'three';
import { lettersOf } from './labelSet';

/**
 * When `canvas` has `data-want-anchors`, writes to its `data-letters` where each visible letter
 * of `scene` is, in CSS px of a `width` × `height` canvas, as `camera` sees it now.
 */
export function markLetters(
  canvas: HTMLCanvasElement,
  scene: Scene,
  camera: PerspectiveCamera,
  width: number,
  height: number,
): void {
  if (canvas.dataset.wantAnchors === undefined) return;
  scene.updateMatrixWorld(true);
  const at: Record<string, [number, number]> = {};
  scene.traverse((o) => {
    if (o.name !== 'letters' || !(o instanceof Mesh) || !o.visible) return;
    for (const l of lettersOf(o)) {
      const p = l.at.project(camera);
      at[l.text] = [((p.x + 1) / 2) * width, ((1 - p.y) / 2) * height];
    }
  });
  canvas.dataset.letters = JSON.stringify(at);
}

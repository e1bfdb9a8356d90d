/**
 * The rounded corners of a 3-D view, drawn in WebGL. A view's box has rounded corners; clipping
 * its canvas to them with CSS (`overflow: hidden` and `border-radius`, or a radius on the canvas)
 * makes the browser's compositor draw the canvas through an offscreen pass and a mask every
 * frame, which without a GPU cost about as much as drawing the canvas itself. Instead the view
 * draws its scene, then makes the four corners outside the rounded rectangle transparent: a few
 * triangles, one draw call, and the box's own rounded background shows there.
 */
import {
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Mesh,
  MeshBasicMaterial,
  NoBlending,
  OrthographicCamera,
  Scene,
} from 'three';
import type { WebGLRenderer } from 'three';

/** Segments of each quarter circle: at a radius of 7 px, closer than a pixel to the arc. */
const SEGMENTS = 8;

/**
 * The triangles (x, y, 0 per vertex, CSS px, y down) that cover the four corners of a
 * `width` × `height` rectangle outside its rounded version of radius `radius`: for each corner a
 * fan from the corner to its quarter circle. No triangles when the radius is 0 or less; the
 * radius is at most half the shorter side.
 */
export function cornerTriangles(width: number, height: number, radius: number): number[] {
  const r = Math.min(radius, width / 2, height / 2);
  if (!(r > 0)) return [];
  const out: number[] = [];
  // Each corner: the corner itself, the arc's centre, and the quadrant it faces.
  const corners: readonly (readonly [number, number, number, number])[] = [
    [0, 0, -1, -1],
    [width, 0, 1, -1],
    [width, height, 1, 1],
    [0, height, -1, 1],
  ];
  for (const [x, y, sx, sy] of corners) {
    const cx = x - sx * r;
    const cy = y - sy * r;
    for (let k = 0; k < SEGMENTS; k++) {
      const a0 = (k / SEGMENTS) * (Math.PI / 2);
      const a1 = ((k + 1) / SEGMENTS) * (Math.PI / 2);
      out.push(x, y, 0);
      out.push(cx + sx * r * Math.cos(a0), cy + sy * r * Math.sin(a0), 0);
      out.push(cx + sx * r * Math.cos(a1), cy + sy * r * Math.sin(a1), 0);
    }
  }
  return out;
}

export class CornerMask {
  readonly #scene = new Scene();
  readonly #camera = new OrthographicCamera(0, 1, 0, 1, -1, 1);
  readonly #geometry = new BufferGeometry();
  readonly #material = new MeshBasicMaterial({
    // Written as is, not blended: transparent black, what a cleared canvas holds.
    color: '#000000',
    transparent: true,
    opacity: 0,
    blending: NoBlending,
    depthTest: false,
    depthWrite: false,
    // The camera's y runs down the page, which turns the triangles over.
    side: DoubleSide,
  });
  #key = '';

  constructor() {
    const mesh = new Mesh(this.#geometry, this.#material);
    mesh.frustumCulled = false;
    this.#scene.add(mesh);
  }

  /**
   * Makes the corners of what `renderer` has just drawn transparent outside a rounded rectangle
   * of `radius` CSS px, on a canvas `width` × `height` CSS px (whatever its resolution). Nothing
   * is drawn for a radius of 0.
   */
  apply(renderer: WebGLRenderer, width: number, height: number, radius: number): void {
    const key = `${width}×${height}×${radius}`;
    if (key !== this.#key) {
      this.#key = key;
      this.#geometry.setAttribute(
        'position',
        new Float32BufferAttribute(cornerTriangles(width, height, radius), 3),
      );
      this.#camera.left = 0;
      this.#camera.right = width;
      // y down, as on the page.
      this.#camera.top = 0;
      this.#camera.bottom = height;
      this.#camera.updateProjectionMatrix();
    }
    if (this.#geometry.getAttribute('position').count === 0) return;
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    renderer.render(this.#scene, this.#camera);
    renderer.autoClear = autoClear;
  }

  dispose(): void {
    this.#geometry.dispose();
    this.#material.dispose();
  }
}

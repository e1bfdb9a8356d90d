/**
 * The rounded corners of a 3-D view, drawn in WebGL. A view's box has rounded corners; clipping
 * its canvas to them with CSS (`overflow: hidden` and `border-radius`, or a radius on the canvas)
 * makes the browser's compositor draw the canvas through an offscreen pass and a mask every
 * frame, which without a GPU cost about as much as drawing the canvas itself. Instead the view's
 * scene ends with the four corners outside the rounded rectangle made transparent: a few
 * triangles placed on the canvas itself, whatever the camera, drawn last in the scene's own
 * draw (one draw call more), and the box's own rounded background shows there.
 */
import {
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Mesh,
  NoBlending,
  ShaderMaterial,
  Vector2,
} from 'three';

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

/**
 * The corners as an object of the scene: `resize` gives it the canvas's size and the radius
 * (CSS px). It is drawn after everything else, ignores depth, writes transparent black (what a
 * cleared canvas holds) and is never hit by a ray.
 */
export class CornerMask {
  readonly mesh: Mesh<BufferGeometry, ShaderMaterial>;
  readonly #size = new Vector2(1, 1);
  #key = '';

  constructor() {
    const material = new ShaderMaterial({
      uniforms: { size: { value: this.#size } },
      // From CSS px on the canvas (y down) to clip space, whatever the camera.
      vertexShader: `uniform vec2 size;
void main() {
  vec2 p = position.xy / size * 2.0 - 1.0;
  gl_Position = vec4(p.x, -p.y, 0.0, 1.0);
}`,
      fragmentShader: 'void main() { gl_FragColor = vec4(0.0); }',
      // Written as is, not blended.
      transparent: true,
      blending: NoBlending,
      depthTest: false,
      depthWrite: false,
      // Turning y over turns the triangles over.
      side: DoubleSide,
    });
    this.mesh = new Mesh(new BufferGeometry(), material);
    this.mesh.name = 'corner mask';
    this.mesh.frustumCulled = false;
    this.mesh.renderOrder = Number.MAX_SAFE_INTEGER;
    this.mesh.raycast = () => {};
    this.mesh.visible = false;
  }

  /** The canvas's size and its corners' radius, CSS px; no corners for a radius of 0. */
  resize(width: number, height: number, radius: number): void {
    const key = `${width}×${height}×${radius}`;
    if (key === this.#key) return;
    this.#key = key;
    const triangles = cornerTriangles(width, height, radius);
    this.mesh.geometry.setAttribute('position', new Float32BufferAttribute(triangles, 3));
    this.mesh.geometry.computeBoundingSphere();
    this.#size.set(Math.max(1, width), Math.max(1, height));
    this.mesh.visible = triangles.length > 0;
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}

/**
 * Several letters that face the camera, drawn as one mesh: one texture holding every letter and
 * a quad per letter, turned towards the camera in the vertex shader as a sprite is. Without a
 * GPU every draw costs (the rotation view's six axis letters were six of its fifteen draws), so
 * a triad's three letters are one draw, and look the same as three sprites.
 */
import {
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Mesh,
  ShaderMaterial,
  Vector3,
} from 'three';
import type { Disposer } from './axes';

/** The side of one letter's cell in the texture, in texels. */
export const CELL = 128;

/** Draws `text` in `color`, italic and ringed in white, centred in the cell at `x`. */
export function drawLetter(
  ctx: CanvasRenderingContext2D,
  text: string,
  color: string,
  x: number,
): void {
  ctx.font = 'italic bold 84px Georgia, "Times New Roman", serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 10;
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.strokeText(text, x + CELL / 2, 68);
  ctx.fillStyle = color;
  ctx.fillText(text, x + CELL / 2, 68);
}

// As three.js's sprite (size in world units, scaled as the object is), for every quad at once:
// each corner is moved in view space from its letter's centre.
const VERTEX = /* glsl */ `
attribute vec2 corner;
varying vec2 vUv;
void main() {
  vUv = uv;
  vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
  vec2 scale = vec2(length(modelMatrix[0].xyz), length(modelMatrix[1].xyz));
  mvPosition.xy += corner * scale;
  gl_Position = projectionMatrix * mvPosition;
}`;

// The texture's colours as a sprite shows them, then the renderer's tone mapping and output
// colour space, as for every built-in material.
const FRAGMENT = /* glsl */ `
uniform sampler2D map;
varying vec2 vUv;
void main() {
  gl_FragColor = texture2D(map, vUv);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}`;

export interface Letter {
  readonly text: string;
  readonly color: string;
  /** The letter's centre, in the coordinates of the mesh's parent. */
  readonly at: Vector3;
}

export interface LetterQuads {
  /** Each letter's centre, once for each of its four corners (x, y, z). */
  readonly position: Float32Array;
  /** Each corner's offset from its centre in view space, in world units (x, y). */
  readonly corner: Float32Array;
  /** Each corner's place in the texture: letter i fills cell i of `cells` side by side. */
  readonly uv: Float32Array;
  /** Two triangles a letter, counter-clockwise as the camera sees them. */
  readonly index: readonly number[];
}

/**
 * The quads of letters centred at `centres`, `size` square, the i-th showing cell i of a texture
 * `cells` cells wide. Needs `cells` ≥ the number of letters; no letters give empty arrays.
 */
export function letterQuads(
  centres: readonly (readonly [number, number, number])[],
  size: number,
  cells: number,
): LetterQuads {
  const n = centres.length;
  const position = new Float32Array(n * 4 * 3);
  const corner = new Float32Array(n * 4 * 2);
  const uv = new Float32Array(n * 4 * 2);
  const index: number[] = [];
  const corners = [
    [-0.5, -0.5],
    [0.5, -0.5],
    [0.5, 0.5],
    [-0.5, 0.5],
  ] as const;
  centres.forEach((c, i) => {
    corners.forEach(([cx, cy], k) => {
      const v = i * 4 + k;
      position.set(c, v * 3);
      corner[v * 2] = cx * size;
      corner[v * 2 + 1] = cy * size;
      uv[v * 2] = (i + cx + 0.5) / cells;
      uv[v * 2 + 1] = cy + 0.5;
    });
    const v = i * 4;
    index.push(v, v + 1, v + 2, v, v + 2, v + 3);
  });
  return { position, corner, uv, index };
}

/** Each letter of a `labelSet` mesh with its centre in world coordinates (world matrices current). */
export function lettersOf(mesh: Mesh): { text: string; at: Vector3 }[] {
  const texts = (mesh.userData.letters ?? []) as string[];
  const position = mesh.geometry.getAttribute('position');
  return texts.map((text, i) => ({
    text,
    at: new Vector3().fromBufferAttribute(position, i * 4).applyMatrix4(mesh.matrixWorld),
  }));
}

/**
 * One mesh showing each letter at its place, `size` world units square, facing the camera;
 * drawn after the scene's other objects and over them (as the sprites were: never hidden by
 * what is in front). Not hit by raycasts: letters are never what a drag takes.
 */
export function labelSet(letters: readonly Letter[], disposer: Disposer, size = 0.3): Mesh {
  const n = letters.length;
  // A power of two wide, so that the texture has mipmaps on any WebGL.
  let cells = 1;
  while (cells < n) cells *= 2;
  const canvas = document.createElement('canvas');
  canvas.width = CELL * cells;
  canvas.height = CELL;
  const ctx = canvas.getContext('2d');
  if (ctx) letters.forEach((l, i) => drawLetter(ctx, l.text, l.color, i * CELL));

  const quads = letterQuads(
    letters.map((l) => l.at.toArray() as [number, number, number]),
    size,
    cells,
  );
  const geometry = disposer.add(new BufferGeometry());
  geometry.setAttribute('position', new BufferAttribute(quads.position, 3));
  geometry.setAttribute('corner', new BufferAttribute(quads.corner, 2));
  geometry.setAttribute('uv', new BufferAttribute(quads.uv, 2));
  geometry.setIndex([...quads.index]);
  const texture = disposer.add(new CanvasTexture(canvas));
  const material = disposer.add(
    new ShaderMaterial({
      uniforms: { map: { value: texture } },
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      transparent: true,
      depthTest: false,
      depthWrite: false,
    }),
  );
  const mesh = new Mesh(geometry, material);
  mesh.name = 'letters';
  mesh.userData.letters = letters.map((l) => l.text);
  mesh.renderOrder = 10;
  // Its vertices all sit at the letters' centres: the bounds would be too small to cull by.
  mesh.frustumCulled = false;
  mesh.raycast = () => {};
  return mesh;
}

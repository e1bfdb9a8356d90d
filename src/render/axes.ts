/**
 * Axis arrows with letter labels. The article's colours: x red, y yellow, z blue; each arrow
 * also carries its letter, so colour is never the only cue.
 */
import {
  BufferAttribute,
  CanvasTexture,
  Color,
  ConeGeometry,
  CylinderGeometry,
  Group,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  Sprite,
  SpriteMaterial,
  Vector3,
} from 'three';
import type { Texture, BufferGeometry } from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { CELL, drawLetter, labelSet } from './labelSet';

export const AXIS_COLORS = { x: '#d1432f', y: '#d9a400', z: '#2f6fd6' } as const;

/** Everything created here, to dispose of together. */
export class Disposer {
  readonly #items: { dispose(): void }[] = [];
  add<T extends { dispose(): void }>(item: T): T {
    this.#items.push(item);
    return item;
  }
  dispose(): void {
    for (const item of this.#items.splice(0)) item.dispose();
  }
}

/** A text label that always faces the camera. */
export function label(
  text: string,
  color: string,
  disposer: Disposer,
  size = 0.3,
  /** A numbered badge: the number in a white disc ringed in the colour (legible on any ring). */
  badge = false,
): Sprite {
  const canvas = document.createElement('canvas');
  canvas.width = CELL;
  canvas.height = CELL;
  const ctx = canvas.getContext('2d');
  if (ctx && badge) {
    ctx.beginPath();
    ctx.arc(64, 64, 54, 0, 2 * Math.PI);
    ctx.fillStyle = '#ffffff';
    ctx.fill();
    ctx.lineWidth = 12;
    ctx.strokeStyle = color;
    ctx.stroke();
    ctx.font = 'bold 72px system-ui, "Segoe UI", sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#111111';
    ctx.fillText(text, 64, 68);
  } else if (ctx) {
    drawLetter(ctx, text, color, 0);
  }
  const texture: Texture = disposer.add(new CanvasTexture(canvas));
  const material = disposer.add(
    new SpriteMaterial({ map: texture, depthTest: false, transparent: true }),
  );
  const sprite = new Sprite(material);
  sprite.scale.set(size, size, size);
  sprite.renderOrder = 10;
  return sprite;
}

/** The turn that takes +y to `dir`. */
const towards = (dir: Vector3): Quaternion =>
  new Quaternion().setFromUnitVectors(new Vector3(0, 1, 0), dir.clone().normalize());

/**
 * An arrow's shaft and head as one geometry, from the origin along `dir`, every vertex of the
 * colour given (a `color` attribute), so that several arrows can be merged into one draw.
 */
function arrowGeometry(
  dir: Vector3,
  length: number,
  radius: number,
  color: string,
): BufferGeometry {
  const shaft = new CylinderGeometry(radius, radius, length * 0.88, 12);
  shaft.translate(0, (length * 0.88) / 2, 0);
  const head = new ConeGeometry(radius * 3.2, length * 0.12, 16);
  head.translate(0, length * 0.94, 0);
  const merged = mergeGeometries([shaft, head])!;
  shaft.dispose();
  head.dispose();
  merged.applyMatrix4(new Matrix4().makeRotationFromQuaternion(towards(dir)));
  const rgb = new Color(color);
  const count = merged.getAttribute('position').count;
  const colors = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) rgb.toArray(colors, i * 3);
  merged.setAttribute('color', new BufferAttribute(colors, 3));
  return merged;
}

/** An arrow from the origin along `dir` with a label at its tip. */
export function arrow(
  dir: Vector3,
  length: number,
  color: string,
  text: string,
  disposer: Disposer,
  radius = 0.018,
  opacity = 1,
): Group {
  const g = new Group();
  const material = disposer.add(
    new MeshBasicMaterial({ vertexColors: true, transparent: opacity < 1, opacity }),
  );
  g.add(new Mesh(disposer.add(arrowGeometry(dir, length, radius, color)), material));
  g.add(tagAt(dir, length, text, color, disposer));
  return g;
}

/** How far beyond an arrow's tip its letter's centre is. */
const TAG_GAP = 0.16;

/** An arrow's letter, just beyond its tip. */
function tagAt(
  dir: Vector3,
  length: number,
  text: string,
  color: string,
  disposer: Disposer,
): Sprite {
  const tag = label(text, color, disposer);
  tag.position
    .copy(dir)
    .normalize()
    .multiplyScalar(length + TAG_GAP);
  return tag;
}

/**
 * Three labelled axes in two draws (without a GPU every draw costs): the three arrows are one
 * mesh, and the three letters, each just beyond its tip, another.
 */
export function axisTriad(
  letters: readonly [string, string, string],
  length: number,
  disposer: Disposer,
  radius = 0.018,
  opacity = 1,
): Group {
  const g = new Group();
  const colors = [AXIS_COLORS.x, AXIS_COLORS.y, AXIS_COLORS.z];
  const dirs = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)];
  const parts = dirs.map((d, i) => arrowGeometry(d, length, radius, colors[i]!));
  const geometry = disposer.add(mergeGeometries(parts)!);
  for (const part of parts) part.dispose();
  const material = disposer.add(
    new MeshBasicMaterial({ vertexColors: true, transparent: opacity < 1, opacity }),
  );
  g.add(new Mesh(geometry, material));
  const at = (d: Vector3): Vector3 => d.clone().multiplyScalar(length + TAG_GAP);
  g.add(
    labelSet(
      dirs.map((d, i) => ({ text: letters[i]!, color: colors[i]!, at: at(d) })),
      disposer,
    ),
  );
  return g;
}

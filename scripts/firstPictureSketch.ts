/**
 * What the first pictures (scripts/drawFirstPictures.ts) are drawn with: a pinhole camera like a 3-D
 * view's (a vertical field of view, looking at a target, y up) and a sketch that collects paths
 * and labels in the format of src/panels/firstPicture.ts, coordinates rounded to a tenth of a
 * unit of its view box.
 */
import type { Vec3 } from '../src/core';
import { cross, dot, normalize } from '../src/core';
import type { FirstPicture, FirstPictureStyle } from '../src/panels/firstPicture';
import type { ViewCamera } from '../src/panels/viewCameras';

export type Vec2 = readonly [number, number];

/** A point seen by the camera: where it falls in the view box, and how far ahead it lies. */
export interface Seen {
  readonly at: Vec2;
  readonly depth: number;
}

/**
 * The camera of a 3-D view (render/view3d.ts, src/panels/viewCameras.ts): at its position,
 * looking at its target, its field of view from the bottom of the view to its top, drawing into
 * a `width` × `height` box. Returns a function from a point of three.js's space to what the view
 * shows of it; a point behind the camera (depth ≤ 0) is returned at depth ≤ 0 and must not be
 * drawn.
 */
export function pinhole(
  { position, target, fov }: ViewCamera,
  width: number,
  height: number,
): (p: Vec3) => Seen {
  const f = normalize([target[0] - position[0], target[1] - position[1], target[2] - position[2]]);
  const r = normalize(cross(f, [0, 1, 0]));
  const u = cross(r, f);
  const t = Math.tan((fov * Math.PI) / 360);
  const aspect = width / height;
  return (p) => {
    const d: Vec3 = [p[0] - position[0], p[1] - position[1], p[2] - position[2]];
    const z = dot(d, f);
    const sx = dot(d, r) / (z * t * aspect);
    const sy = dot(d, u) / (z * t);
    return { at: [((sx + 1) / 2) * width, ((1 - sy) / 2) * height], depth: z };
  };
}

const round = (x: number): number => Math.round(x * 10) / 10;
const num = (x: number): string => String(round(x));

/** An SVG path through `points`, closed with Z when `closed`. */
export function pathThrough(points: readonly Vec2[], closed = false): string {
  return (
    points.map((p, i) => `${i ? 'L' : 'M'}${num(p[0])} ${num(p[1])}`).join('') + (closed ? 'Z' : '')
  );
}

/** A circle as a path of two arcs. */
export function circlePath(c: Vec2, radius: number): string {
  const r = num(radius);
  return `M${num(c[0] - radius)} ${num(c[1])}a${r} ${r} 0 1 0 ${num(2 * radius)} 0a${r} ${r} 0 1 0 ${num(-2 * radius)} 0Z`;
}

/** Collects a picture's paths and labels, each style written once. */
export class Sketch {
  readonly #styles: FirstPictureStyle[] = [];
  readonly #keys: string[] = [];
  readonly #paths: [number, string][] = [];
  readonly #labels: [number, string, number, number][] = [];

  constructor(
    readonly width: number,
    readonly height: number,
    readonly frame: FirstPicture['frame'],
    readonly label: string,
  ) {}

  #style(style: FirstPictureStyle): number {
    const key = JSON.stringify(style);
    let i = this.#keys.indexOf(key);
    if (i < 0) {
      i = this.#keys.push(key) - 1;
      this.#styles.push(style);
    }
    return i;
  }

  /** A path (ignored when empty: a part wholly clipped away). */
  path(d: string, style: FirstPictureStyle): this {
    if (d) this.#paths.push([this.#style(style), d]);
    return this;
  }

  /** A letter or short label, its middle at `at`. */
  text(text: string, at: Vec2, style: FirstPictureStyle): this {
    this.#labels.push([this.#style(style), text, round(at[0]), round(at[1])]);
    return this;
  }

  done(): FirstPicture {
    return {
      width: this.width,
      height: this.height,
      frame: this.frame,
      label: this.label,
      styles: this.#styles,
      paths: this.#paths,
      labels: this.#labels,
    };
  }
}

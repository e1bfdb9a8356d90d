/**
 * The picture panel's drawing surface: an 800 × 600 SVG in which picture coordinates (those of
 * Eq 1, v up) are scaled so that the field of view fills the pane.
 */
import type { Vec2, Vec3 } from '../../core';
import { airyRadius } from '../../core';
import type { Projector } from '../../core';
import type { LabState, World } from '../../state';

const DEG = Math.PI / 180;
export const W = 800;
export const H = 600;
const NS = 'http://www.w3.org/2000/svg';

/** Half the picture's width in picture units, for a projection and field of view. */
export function pictureExtent(state: LabState): number {
  const half = Math.min(state.fov / 2, state.projection === 'linear' ? 85 : 175) * DEG;
  return state.projection === 'linear'
    ? state.d * Math.tan(half)
    : state.d * airyRadius(half, state.balance * DEG);
}

export function svgEl<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number> = {},
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

/** One drawing of the picture: the state, its world, and the maps from scene to SVG. */
export interface PictureFrame {
  readonly state: LabState;
  readonly world: World;
  /** Picture units to SVG units. */
  readonly k: number;
  readonly X: (u: number) => number;
  readonly Y: (v: number) => number;
  readonly extent: number;
  readonly project: Projector;
  readonly toView: (p: Vec3) => Vec3;
  readonly dirToView: (d: Vec3) => Vec3;
}

/** A point of the picture under a pointer event on the SVG. */
export function pictureAt(svg: SVGSVGElement, state: LabState, e: PointerEvent): Vec2 {
  const r = svg.getBoundingClientRect();
  const k = (W / 2 - 20) / pictureExtent(state);
  const x = ((e.clientX - r.left) / r.width) * W;
  const y = ((e.clientY - r.top) / r.height) * H;
  return [(x - W / 2) / k, (H / 2 - y) / k];
}

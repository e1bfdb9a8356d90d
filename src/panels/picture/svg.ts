/**
 * The picture panel's drawing surface: an 800 × 600 SVG in which picture coordinates (those of
 * Eq 1, v up) are scaled so that the field of view fills the pane.
 */
import type { Vec2, Vec3 } from '../../core';
import { clipPolylines, pictureHalfWidth, projectPolyline, projector } from '../../core';
import type { Projector } from '../../core';
import type { LabState, World } from '../../state';
import { viewerOf } from '../../state';
import { DEG } from '../../core/units';

export const W = 800;
export const H = 600;
/** The margin, SVG units, between the picture's frame (its extent either side) and the pane's sides. */
export const MARGIN = 20;
/**
 * What an exported picture shows: the pane cut to the frame's width, so that half the image's
 * width is the picture's extent (d·tan(fov/2) in linear perspective), the frame the camera
 * panel assumes for a photo (half its width is 1 unit).
 */
export const EXPORT_FRAME = Object.freeze({ x: MARGIN, y: 0, width: W - 2 * MARGIN, height: H });

/** Half the picture's width in picture units, for a projection and field of view. */
export function pictureExtent(state: LabState): number {
  return pictureHalfWidth(state.projection, (state.fov / 2) * DEG, state.d, state.balance * DEG);
}

export { svgEl } from '../panel';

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
  const k = (W / 2 - MARGIN) / pictureExtent(state);
  const x = ((e.clientX - r.left) / r.width) * W;
  const y = ((e.clientY - r.top) / r.height) * H;
  return [(x - W / 2) / k, (H / 2 - y) / k];
}

/** The frame of one drawing of `world` as `state`'s viewer sees it. */
export function pictureFrame(state: LabState, world: World): PictureFrame {
  const { toView, dirToView } = viewerOf(state);
  const extent = pictureExtent(state);
  const k = (W / 2 - MARGIN) / extent;
  return {
    state,
    world,
    k,
    X: (u) => W / 2 + k * u,
    Y: (v) => H / 2 - k * v,
    extent,
    project: projector(state.projection, state.d, state.balance * DEG),
    toView,
    dirToView,
  };
}

export interface ScenePaths {
  /** The horizon: the image of every horizontal direction. */
  readonly horizon: string;
  readonly lines: readonly {
    readonly d: string;
    readonly color: string;
    readonly width: number;
    readonly id?: string;
  }[];
}

/**
 * The SVG paths of the horizon and of every line of the world, cut to the pane (and a margin):
 * far off, near the eye or behind it, images reach enormous coordinates that cost the renderer
 * dearly. The pane is the picture panel's W × H unless `pane` says otherwise.
 */
export function scenePaths(
  { state: s, world, k, X, Y, project, toView, dirToView }: PictureFrame,
  pane: { readonly width: number; readonly height: number } = { width: W, height: H },
): ScenePaths {
  const tol = 0.35 / k;
  const box = {
    minX: -(pane.width / 2 + 20) / k,
    maxX: (pane.width / 2 + 20) / k,
    minY: -(pane.height / 2 + 20) / k,
    maxY: (pane.height / 2 + 20) / k,
  };
  const pathOf = (parts: Vec2[][]): string =>
    clipPolylines(parts, box)
      .map((poly) =>
        poly.map((p, i) => `${i ? 'L' : 'M'}${X(p[0]).toFixed(2)},${Y(p[1]).toFixed(2)}`).join(''),
      )
      .join('');
  const dirs: Vec3[] = [];
  for (let i = 0; i <= 720; i++) {
    const a = -Math.PI + (2 * Math.PI * i) / 720;
    dirs.push(dirToView([Math.sin(a), 0, Math.cos(a)]));
  }
  const lines = [];
  for (const line of world.lines) {
    const d = pathOf(
      projectPolyline(line.points.map(toView), s.projection, project, tol, undefined, box),
    );
    if (d)
      lines.push({
        d,
        color: line.color,
        width: line.width ?? 1.2,
        ...(line.id ? { id: line.id } : {}),
      });
  }
  return {
    horizon: pathOf(projectPolyline(dirs, s.projection, project, tol, undefined, box)),
    lines,
  };
}

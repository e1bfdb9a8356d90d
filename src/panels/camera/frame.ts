/**
 * The camera panel's drawing surface: an SVG 800 units wide on which picture coordinates
 * (v up) are laid out. For the group's own picture it is the picture panel's frame exactly
 * (Eq 1's coordinates, 800 × 600, the field of view across 760 units); for a photo the centre
 * is (0, 0) and half the photo's width is 1 unit.
 */
import type { Vec2 } from '../../core';

export const FRAME_W = 800;

export interface CameraFrame {
  /** SVG units. */
  readonly width: number;
  readonly height: number;
  /** Picture units to SVG units. */
  readonly k: number;
  /** Half the frame's width and height in picture units (what the field of view spans). */
  readonly halfWidth: number;
  readonly halfHeight: number;
  readonly X: (u: number) => number;
  readonly Y: (v: number) => number;
  /** The picture point at SVG coordinates (x, y). */
  readonly at: (x: number, y: number) => Vec2;
}

function frameOf(height: number, k: number, halfWidth: number, halfHeight: number): CameraFrame {
  return {
    width: FRAME_W,
    height,
    k,
    halfWidth,
    halfHeight,
    X: (u) => FRAME_W / 2 + k * u,
    Y: (v) => height / 2 - k * v,
    at: (x, y) => [(x - FRAME_W / 2) / k, (height / 2 - y) / k],
  };
}

/** The group's own picture, `extent` picture units from the centre to the frame's side. */
export function ownFrame(extent: number): CameraFrame {
  const k = (FRAME_W / 2 - 20) / extent;
  return frameOf(600, k, extent, (600 / 2 - 20) / k);
}

/** A photo `w` × `h` pixels (as shown, upright): half its width is one unit. */
export function photoFrame(w: number, h: number): CameraFrame {
  const height = Math.round((FRAME_W * h) / w);
  return frameOf(height, FRAME_W / 2, 1, h / w);
}

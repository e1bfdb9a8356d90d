/**
 * A flat drawing of the projective plane in an SVG: a box of the plane's coordinates (v up)
 * scaled into the SVG, with what the plane has and a drawing lacks — whole lines (clipped to the
 * box) and points at infinity (an arrow at the edge, pointing their way).
 */
import type { PictureBox, Vec2, Vec3 } from '../../core';
import { clipPolylines } from '../../core';

export interface DrawingFrame {
  /** SVG width and height. */
  readonly width: number;
  readonly height: number;
  /** The plane's box shown. */
  readonly box: PictureBox;
  /** Plane to SVG. */
  readonly x: (u: number) => number;
  readonly y: (v: number) => number;
  /** SVG to plane. */
  readonly fromSvg: (x: number, y: number) => Vec2;
}

/** The frame that shows `halfWidth` either side of `centre` across a `width` × `height` SVG. */
export function drawingFrame(
  width: number,
  height: number,
  halfWidth: number,
  centre: Vec2 = [0, 0],
): DrawingFrame {
  const k = width / 2 / halfWidth;
  const halfHeight = height / 2 / k;
  return {
    width,
    height,
    box: {
      minX: centre[0] - halfWidth,
      maxX: centre[0] + halfWidth,
      minY: centre[1] - halfHeight,
      maxY: centre[1] + halfHeight,
    },
    x: (u) => width / 2 + (u - centre[0]) * k,
    y: (v) => height / 2 - (v - centre[1]) * k,
    fromSvg: (x, y) => [centre[0] + (x - width / 2) / k, centre[1] - (y - height / 2) / k],
  };
}

/** An SVG path's `d` for polylines of plane points, clipped to the frame. */
export function pathOf(frame: DrawingFrame, parts: readonly (readonly Vec2[])[]): string {
  const pad = (frame.box.maxX - frame.box.minX) * 0.02;
  const box = {
    minX: frame.box.minX - pad,
    maxX: frame.box.maxX + pad,
    minY: frame.box.minY - pad,
    maxY: frame.box.maxY + pad,
  };
  return clipPolylines(parts, box)
    .filter((p) => p.length > 1)
    .map(
      (p) =>
        `M${p.map((q) => `${frame.x(q[0]).toFixed(1)} ${frame.y(q[1]).toFixed(1)}`).join('L')}`,
    )
    .join('');
}

/** The part of the line a·u + b·v + c = 0 inside the frame (padded), or null. */
export function lineInFrame(frame: DrawingFrame, line: Vec3): [Vec2, Vec2] | null {
  const [a, b, c] = line;
  const { minX, maxX, minY, maxY } = frame.box;
  const span = Math.max(maxX - minX, maxY - minY);
  if (Math.hypot(a, b) <= 1e-12 * Math.abs(c)) return null; // the line at infinity
  // A point of the line nearest the box's centre, and its direction, then a long segment clipped.
  const cx = (minX + maxX) / 2;
  const cy = (minY + maxY) / 2;
  const n2 = a * a + b * b;
  const t = (a * cx + b * cy + c) / n2;
  const p: Vec2 = [cx - a * t, cy - b * t];
  const dir: Vec2 = [-b / Math.sqrt(n2), a / Math.sqrt(n2)];
  const far = 4 * span;
  const [seg] = clipPolylines(
    [
      [
        [p[0] - far * dir[0], p[1] - far * dir[1]],
        [p[0] + far * dir[0], p[1] + far * dir[1]],
      ],
    ],
    frame.box,
  );
  return seg && seg.length > 1 ? [seg[0]!, seg[seg.length - 1]!] : null;
}

/** Where a homogeneous point is for the drawing: a point in the box, one outside it, or a direction at infinity. */
export type Placed =
  | { readonly kind: 'inside'; readonly at: Vec2 }
  | { readonly kind: 'outside'; readonly at: Vec2 }
  | { readonly kind: 'infinity'; readonly towards: Vec2 };

export function place(frame: DrawingFrame, p: Vec3): Placed {
  const n = Math.hypot(...p);
  if (Math.abs(p[2]) <= 1e-9 * n) {
    const l = Math.hypot(p[0], p[1]);
    return { kind: 'infinity', towards: [p[0] / l, p[1] / l] };
  }
  const at: Vec2 = [p[0] / p[2], p[1] / p[2]];
  const { minX, maxX, minY, maxY } = frame.box;
  const inside = at[0] >= minX && at[0] <= maxX && at[1] >= minY && at[1] <= maxY;
  return { kind: inside ? 'inside' : 'outside', at };
}

/** The SVG point at the frame's edge (inset by `inset` SVG units) in the direction of `towards` from the centre. */
export function edgePoint(frame: DrawingFrame, towards: Vec2, inset = 14): [number, number] {
  const cx = frame.width / 2;
  const cy = frame.height / 2;
  const dx = towards[0];
  const dy = -towards[1];
  const k = Math.min(
    (cx - inset) / Math.max(1e-12, Math.abs(dx)),
    (cy - inset) / Math.max(1e-12, Math.abs(dy)),
  );
  return [cx + dx * k, cy + dy * k];
}

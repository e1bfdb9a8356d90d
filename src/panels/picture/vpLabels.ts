/**
 * Where the picture's vanishing-point labels go: a label's size at the picture's type (never
 * under 12 px on screen), the families one point serves in few words, and a place for each
 * label clear of the boxes, the points and the labels placed before it.
 */
import { H, W } from './svg';

/**
 * The families one vanishing point serves, in few words: "green, blue, red verticals" when their
 * names differ only in their first word, else the names in full, separated by semicolons.
 */
export function familyNames(labels: readonly string[]): string {
  if (labels.length <= 1) return labels[0] ?? '';
  const words = labels.map((l) => l.split(' '));
  const tail = words[0]!.slice(1).join(' ');
  if (tail && words.every((w) => w.length > 1 && w.slice(1).join(' ') === tail))
    return `${words.map((w) => w[0]).join(', ')} ${tail}`;
  return labels.join('; ');
}

/**
 * How much larger than the picture's 13 px type its labels are drawn, in the picture's units:
 * at least 12 px on screen however narrow the picture is shown (styles.css, svgUnit.ts).
 */
export function labelScale(layer: SVGGElement): number {
  const unit = parseFloat(layer.ownerSVGElement?.style.getPropertyValue('--unit') ?? '');
  return Number.isFinite(unit) && unit > 0 ? Math.max(1, (12 * unit) / 13) : 1;
}

/** A rectangle of the picture, in SVG units. */
export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  /** The ring it was tried in (placeLabel's candidates only). */
  r?: number;
}
const overlaps = (a: Box, b: Box): boolean =>
  a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;

/** Width of a label of `n` characters at the picture's 13 px type (generous: no overlap). */
export const labelWidth = (n: number): number => n * 7.6 + 6;
export const LABEL_H = 17;

/** The distances from its point at which a label is tried, nearest first. */
const RINGS = [8, 22, 40, 64, 96, 140, 200];
const OFFSETS = [
  [1, -1],
  [-1, -1],
  [1, 1],
  [-1, 1],
  [1, 0],
  [-1, 0],
  [0, -1],
  [0, 1],
] as const;

/**
 * A place for a label of size w × h near (x, y): the first of the candidate offsets, in rings
 * of growing distance, that stays inside the picture and clear of `taken` (points, arrows, other
 * labels) and of `soft` (the drawing). A label that must stay beside its point (`near`: the
 * farthest ring it may take) crosses the drawing rather than go further; otherwise it goes
 * further first. Falls back to the first candidate inside the picture.
 */
export function placeLabel(
  x: number,
  y: number,
  w: number,
  h: number,
  taken: readonly Box[],
  bounds: Box = { x0: 0, y0: 0, x1: W, y1: H },
  soft: readonly Box[] = [],
  near = Infinity,
): Box {
  const candidates: Box[] = [];
  for (const r of RINGS)
    for (const [dx, dy] of OFFSETS) {
      const x0 = dx > 0 ? x + r : dx < 0 ? x - r - w : x - w / 2;
      const y0 = dy > 0 ? y + r : dy < 0 ? y - r - h : y - h / 2;
      const box = { x0, y0, x1: x0 + w, y1: y0 + h, r };
      if (box.x0 < bounds.x0 || box.y0 < bounds.y0 || box.x1 > bounds.x1 || box.y1 > bounds.y1)
        continue;
      candidates.push(box);
    }
  const clear = (b: Box, of: readonly Box[]): boolean => !of.some((t) => overlaps(t, b));
  const within = candidates.filter((c) => (c.r ?? 0) <= near);
  const strip = ({ x0, y0, x1, y1 }: Box & { r?: number }): Box => ({ x0, y0, x1, y1 });
  const found =
    within.find((c) => clear(c, taken) && clear(c, soft)) ??
    (near < Infinity ? within.find((c) => clear(c, taken)) : undefined) ??
    candidates.find((c) => clear(c, taken) && clear(c, soft));
  if (found) return strip(found);
  const x0 = Math.min(bounds.x1 - w, Math.max(bounds.x0, x + 8));
  const y0 = Math.min(bounds.y1 - h, Math.max(bounds.y0, y - 8 - h));
  return candidates[0] ? strip(candidates[0]) : { x0, y0, x1: x0 + w, y1: y0 + h };
}

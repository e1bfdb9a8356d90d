/**
 * The text of a plot, measured: its type's sizes (a probe in the plot's own styles), a marker
 * label's box (on a 2-D canvas, so no layout of the page is forced while a drag redraws), and
 * the geometry that keeps labels apart.
 */
import { onPageEvent } from './pageEvents';

export const NS = 'http://www.w3.org/2000/svg';

export interface Box {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** An element's box in the plot's units, or null where it is not drawn (no layout). */
export function boxOf(el: SVGGraphicsElement | null): Box | null {
  if (!el) return null;
  try {
    const b = el.getBBox();
    return b.width > 0 ? { x: b.x, y: b.y, width: b.width, height: b.height } : null;
  } catch {
    return null; // not rendered (Firefox throws for an element not laid out; jsdom has none)
  }
}

/** The CSS font (`font` shorthand) an SVG text of class `cls` gets inside `svg`. */
export function probeFont(svg: SVGSVGElement, cls: string): string | null {
  const t = document.createElementNS(NS, 'text');
  t.setAttribute('class', cls);
  t.textContent = 'x';
  svg.append(t);
  const style = getComputedStyle(t);
  const font = style.font || `${style.fontWeight} ${style.fontSize} ${style.fontFamily}`;
  t.remove();
  return font.trim() ? font : null;
}

let measurer: CanvasRenderingContext2D | null | undefined;

/**
 * A text's box as SVG would give it (from the baseline at its start: the font's ascent above,
 * its descent below), measured on a 2-D canvas: no layout of the page is forced. Null where
 * there is no canvas (jsdom).
 */
export function measured(
  text: string,
  font: string,
): { dx: number; dy: number; width: number; height: number } | null {
  if (measurer === undefined) {
    try {
      measurer = document.createElement('canvas').getContext('2d');
    } catch {
      measurer = null; // no canvas here (jsdom throws "not implemented"): measured by the DOM
    }
  }
  if (!measurer) return null;
  measurer.font = font;
  const m = measurer.measureText(text);
  const ascent = m.fontBoundingBoxAscent;
  const descent = m.fontBoundingBoxDescent;
  if (!(m.width > 0) || !Number.isFinite(ascent) || !Number.isFinite(descent)) return null;
  return { dx: 0, dy: -ascent, width: m.width, height: ascent + descent };
}

/** A label's box, measured at baseline (x0, y0) anchored at its start, moved to (x, y, anchor). */
export function labelBox(
  box: Box,
  x0: number,
  y0: number,
  [x, y, anchor]: readonly [number, number, string],
): Box {
  return {
    x: anchor === 'end' ? x - box.width : x + (box.x - x0),
    y: y + (box.y - y0),
    width: box.width,
    height: box.height,
  };
}

export const overlapArea = (a: Box, b: Box): number =>
  Math.max(0, Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x)) *
  Math.max(0, Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y));

export const within = (a: Box, b: Box): boolean =>
  a.x >= b.x && a.y >= b.y && a.x + a.width <= b.x + b.width && a.y + a.height <= b.y + b.height;

/** The sizes of a plot's text: its widest y tick label, the tick and title lines. */
export interface PlotType {
  widest: number;
  size: number;
  tick: number;
  title: number;
  descent: number;
}

/**
 * Counts what changes the page's type without changing a plot's width: fonts arriving and a
 * panel presenting (which asks every formula to fit again). A measure made before is stale.
 */
let epoch = 0;
onPageEvent('fonts', 'loadingdone', () => epoch++);
onPageEvent('window', 'perspective-lab:refit', () => epoch++);

export const typeEpoch = (): number => epoch;

export function probeType(
  svg: SVGSVGElement,
  yTicks: readonly string[],
): { value: PlotType; labelFont: string | null; drawn: boolean } {
  let drawn = true;
  const probe = (cls: string, parent: string | null, text: string) => {
    const holder = document.createElementNS(NS, 'g');
    if (parent) holder.setAttribute('class', parent);
    const t = document.createElementNS(NS, 'text');
    if (cls) t.setAttribute('class', cls);
    t.textContent = text;
    holder.append(t);
    svg.append(holder);
    const size = parseFloat(getComputedStyle(t).fontSize) || 12;
    let width: number;
    try {
      width = t.getComputedTextLength();
    } catch {
      width = 0; // not drawn (jsdom): estimated below
    }
    holder.remove();
    if (!(width > 0)) drawn = false;
    return { size, width: width > 0 ? width : text.length * size * 0.62 };
  };
  const ticks = yTicks.map((s) => probe('', 'axis', s));
  const labelFont = probeFont(svg, 'marker-label');
  const tick = ticks[0]?.size ?? 12;
  const title = probe('axis-label', null, 'x').size;
  const value = {
    widest: Math.max(0, ...ticks.map((t) => t.width)),
    size: tick,
    tick: tick * 1.2,
    title: title * 1.2,
    descent: title * 0.25,
  };
  return { value, labelFont, drawn };
}

/**
 * Where a marker's label goes: upper or lower right of the point (cx, cy) as asked, then the
 * other, then the same on the left; then further up or down a line at a time; else wherever it
 * overlaps the labels already `taken` least, inside the plot. `box` is the label measured at
 * baseline (x0, y0). Returns the place as (x, y, text-anchor).
 */
export function placeLabel(
  box: Box,
  x0: number,
  y0: number,
  cx: number,
  cy: number,
  below: boolean,
  taken: readonly Box[],
  inside: Box,
  curves: readonly (readonly [number, number])[] = [],
): [number, number, string] {
  const up = cy - 8;
  const down = cy + 8 + (y0 - box.y);
  const first = below ? down : up;
  const second = below ? up : down;
  const places: [number, number, string][] = [
    [cx + 8, first, 'start'],
    [cx + 8, second, 'start'],
    [cx - 8, first, 'end'],
    [cx - 8, second, 'end'],
  ];
  for (let n = 1; n <= 3; n++)
    for (const [x, anchor] of [
      [cx + 8, 'start'],
      [cx - 8, 'end'],
    ] as const) {
      places.push([x, down + n * box.height, anchor]);
      places.push([x, up - n * box.height, anchor]);
    }
  const cost = (place: [number, number, string]): number => {
    const b = labelBox(box, x0, y0, place);
    // Outside the plot is worst; then over another label (any overlap at all); then over a
    // curve, by how many of its points lie under the label.
    let over = 0;
    for (const [px, py] of curves)
      if (px >= b.x && px <= b.x + b.width && py >= b.y && py <= b.y + b.height) over += 1;
    const labels = taken.reduce((sum, t) => sum + overlapArea(t, b), 0);
    return (within(b, inside) ? 0 : 1e9) + (labels > 0 ? 1e6 + labels : 0) + over;
  };
  let chosen = places[0]!;
  let best = Infinity;
  for (const place of places) {
    const c = cost(place);
    if (c < best) [chosen, best] = [place, c];
    if (c === 0) break;
  }
  return chosen;
}

/**
 * Line plots as SVG with d3's scales, axes and path generator: crisp at any size, printable,
 * and independent of WebGL.
 */
import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import type { ScaleLinear } from 'd3-scale';
import { select } from 'd3-selection';
import { line } from 'd3-shape';

export interface Series {
  readonly name: string;
  readonly color: string;
  readonly points: readonly (readonly [number, number])[];
  readonly dash?: string;
  readonly width?: number;
}

export interface Marker {
  readonly x: number;
  readonly y: number;
  readonly label?: string;
  readonly color?: string;
  /** Where the label sits: to the upper right (default) or the lower right of the point. */
  readonly below?: boolean;
}

export interface PlotOptions {
  readonly title: string;
  readonly xLabel: string;
  readonly yLabel: string;
  readonly xDomain: readonly [number, number];
  readonly yDomain: readonly [number, number];
  readonly width?: number;
  readonly height?: number;
}

const NS = 'http://www.w3.org/2000/svg';
/** The ticks' length and the gap between a tick and its label. */
const TICK = 6;
const PAD = 5;

interface Box {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** An element's box in the plot's units, or null where it is not drawn (no layout). */
function boxOf(el: SVGGraphicsElement | null): Box | null {
  if (!el) return null;
  try {
    const b = el.getBBox();
    return b.width > 0 ? { x: b.x, y: b.y, width: b.width, height: b.height } : null;
  } catch {
    return null;
  }
}

/** A label's box, measured at baseline (x0, y0) anchored at its start, moved to (x, y, anchor). */
function labelBox(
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

const overlapArea = (a: Box, b: Box): number =>
  Math.max(0, Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x)) *
  Math.max(0, Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y));

const within = (a: Box, b: Box): boolean =>
  a.x >= b.x && a.y >= b.y && a.x + a.width <= b.x + b.width && a.y + a.height <= b.y + b.height;

export class LinePlot {
  readonly element: HTMLElement;
  readonly svg: SVGSVGElement;
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  readonly #o: PlotOptions;
  readonly #margin = { top: 14, right: 14, bottom: 40, left: 52 };
  /** The drawing's size in SVG units: the size it is shown at, so that text is 12 px on screen. */
  #w: number;
  #h: number;
  readonly #ratio: number;
  #domains: readonly [readonly [number, number], readonly [number, number]];
  #last: { series: readonly Series[]; markers: readonly Marker[] } | null = null;
  #resize: ResizeObserver | null = null;
  readonly #legend: HTMLUListElement;
  #legendKey = '';

  constructor(options: PlotOptions) {
    this.#o = options;
    this.#w = options.width ?? 520;
    this.#h = options.height ?? 300;
    this.element = document.createElement('figure');
    this.element.className = 'plot';
    const caption = document.createElement('figcaption');
    caption.textContent = options.title;
    this.svg = document.createElementNS(NS, 'svg');
    this.svg.setAttribute('viewBox', `0 0 ${this.#w} ${this.#h}`);
    this.svg.setAttribute('role', 'img');
    this.svg.setAttribute('aria-label', options.title);
    // The legend is the page's text beside the drawing: it never covers a curve or a label,
    // wraps in a narrow column and is read by a screen reader as a list.
    this.#legend = document.createElement('ul');
    this.#legend.className = 'plot-legend';
    this.element.append(this.svg, this.#legend, caption);
    this.x = scaleLinear();
    this.y = scaleLinear();
    this.#ratio = this.#h / this.#w;
    this.#domains = [options.xDomain, options.yDomain];
    this.setDomains(options.xDomain, options.yDomain);
    // Lay the plot out again at the width it is shown: labels and ticks keep their size and
    // spacing on screen however narrow the column (a scaled drawing shrinks its text to 7 px).
    if (typeof ResizeObserver !== 'undefined') {
      this.#resize = new ResizeObserver(() => {
        const w = Math.round(this.svg.getBoundingClientRect().width);
        if (w < 120 || Math.abs(w - this.#w) < 2) return;
        this.#w = w;
        this.#h = Math.round(Math.max(220, w * this.#ratio));
        this.svg.setAttribute('viewBox', `0 0 ${this.#w} ${this.#h}`);
        this.setDomains(...this.#domains);
        if (this.#last) this.draw(this.#last.series, this.#last.markers);
      });
      this.#resize.observe(this.svg);
    }
  }

  /** Stops following the plot's size. */
  dispose(): void {
    this.#resize?.disconnect();
  }

  setDomains(x: readonly [number, number], y: readonly [number, number]): void {
    this.#domains = [x, y];
    const m = this.#margin;
    this.x = scaleLinear()
      .domain([x[0], x[1]])
      .range([m.left, this.#w - m.right]);
    this.y = scaleLinear()
      .domain([y[0], y[1]])
      .range([this.#h - m.bottom, m.top])
      .nice();
  }

  /**
   * Redraws the axes, the series (clipped to the plot), the legend, and markers. The margins are
   * laid out from the labels as measured in the page's type (bigger when presenting): the y
   * axis's title clear of its widest tick label, the x axis's title clear of its tick labels,
   * the two axes' labels apart at the origin, and each marker's label put where it meets
   * no other label.
   */
  draw(series: readonly Series[], markers: readonly Marker[] = []): void {
    this.#last = { series, markers };
    const root = select(this.svg);
    root.selectAll('*').remove();
    const yCount = Math.max(3, Math.min(6, Math.round(this.#h / 50)));
    const type = this.#measure(this.y.ticks(yCount).map(this.y.tickFormat(yCount)));
    const m = this.#margin;
    // The y title's line (rotated) from x = 4, then a gap, the tick labels, tick and padding.
    m.left = Math.round(4 + type.title + 6 + type.widest + TICK + PAD);
    // Below the x axis, labels start low enough to clear the y axis's lowest label at the
    // origin, whatever the type's size (that label reaches about 0.6 of a line below the axis).
    const padX = Math.max(PAD, 0.8 * type.size - TICK + 1);
    m.bottom = Math.round(TICK + padX + type.tick + 4 + type.title + 2);
    this.setDomains(...this.#domains);
    const clipId = `clip-${Math.random().toString(36).slice(2)}`;
    root
      .append('clipPath')
      .attr('id', clipId)
      .append('rect')
      .attr('x', m.left)
      .attr('y', m.top)
      .attr('width', this.#w - m.left - m.right)
      .attr('height', this.#h - m.top - m.bottom);
    root
      .append('g')
      .attr('class', 'axis')
      .attr('transform', `translate(0,${this.#h - m.bottom})`)
      .call(
        axisBottom(this.x)
          .tickSizeOuter(TICK)
          .tickPadding(padX)
          .ticks(Math.max(3, Math.min(7, Math.round(this.#w / 75)))),
      );
    root
      .append('g')
      .attr('class', 'axis')
      .attr('transform', `translate(${m.left},0)`)
      .call(axisLeft(this.y).tickPadding(PAD).ticks(yCount));
    root
      .append('text')
      .attr('class', 'axis-label')
      .attr('x', (m.left + this.#w - m.right) / 2)
      .attr('y', this.#h - 2 - type.descent)
      .attr('text-anchor', 'middle')
      .text(this.#o.xLabel);
    root
      .append('text')
      .attr('class', 'axis-label')
      .attr(
        'transform',
        `translate(${4 + type.title - type.descent},${(m.top + this.#h - m.bottom) / 2}) rotate(-90)`,
      )
      .attr('text-anchor', 'middle')
      .text(this.#o.yLabel);
    const path = line<readonly [number, number]>()
      .defined((p) => Number.isFinite(p[1]))
      .x((p) => this.x(p[0]))
      .y((p) => this.y(p[1]));
    const g = root.append('g').attr('clip-path', `url(#${clipId})`);
    for (const s of series) {
      g.append('path')
        .attr('d', path(s.points as [number, number][]) ?? '')
        .attr('fill', 'none')
        .attr('stroke', s.color)
        .attr('stroke-width', s.width ?? 2)
        .attr('stroke-dasharray', s.dash ?? null)
        .attr('data-series', s.name);
    }
    this.#drawLegend(series);
    const taken: Box[] = [];
    const inside: Box = {
      x: m.left,
      y: m.top,
      width: this.#w - m.left - m.right,
      height: this.#h - m.top - m.bottom,
    };
    const marks = root.append('g').attr('clip-path', `url(#${clipId})`);
    for (const mk of markers) {
      const cx = this.x(mk.x);
      const cy = this.y(mk.y);
      marks
        .append('circle')
        .attr('cx', cx)
        .attr('cy', cy)
        .attr('r', 4.5)
        .attr('fill', mk.color ?? '#111');
      if (!mk.label) continue;
      const x0 = cx + 8;
      const y0 = cy + (mk.below ? 16 : -8);
      const text = marks
        .append('text')
        .attr('class', 'marker-label')
        .attr('x', x0)
        .attr('y', y0)
        .text(mk.label);
      const box = boxOf(text.node());
      if (!box) continue;
      // Upper or lower right as asked, then the other, then the same on the left; then further
      // up or down a line at a time; else wherever it overlaps least.
      const up = cy - 8;
      const down = cy + 8 + (y0 - box.y);
      const first = mk.below ? down : up;
      const second = mk.below ? up : down;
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
        return (within(b, inside) ? 0 : 1e6) + taken.reduce((sum, t) => sum + overlapArea(t, b), 0);
      };
      let chosen = places[0]!;
      let best = Infinity;
      for (const place of places) {
        const c = cost(place);
        if (c < best) [chosen, best] = [place, c];
        if (c === 0) break;
      }
      text.attr('x', chosen[0]).attr('y', chosen[1]).attr('text-anchor', chosen[2]);
      taken.push(labelBox(box, x0, y0, chosen));
    }
  }

  /** One item per series: a short line drawn in its colour and dash, and its name. */
  #drawLegend(series: readonly Series[]): void {
    const key = series.map((s) => `${s.name}|${s.color}|${s.dash ?? ''}`).join('/');
    if (key === this.#legendKey) return;
    this.#legendKey = key;
    this.#legend.replaceChildren(
      ...series.map((s) => {
        const item = document.createElement('li');
        const swatch = document.createElementNS(NS, 'svg');
        swatch.setAttribute('viewBox', '0 0 24 10');
        swatch.setAttribute('class', 'swatch');
        swatch.setAttribute('aria-hidden', 'true');
        const stroke = document.createElementNS(NS, 'line');
        for (const [k, v] of [
          ['x1', '1'],
          ['x2', '23'],
          ['y1', '5'],
          ['y2', '5'],
          ['stroke', s.color],
          ['stroke-width', '2.5'],
          ...(s.dash ? [['stroke-dasharray', s.dash]] : []),
        ] as const)
          stroke.setAttribute(k, v);
        swatch.append(stroke);
        item.append(swatch, document.createTextNode(s.name));
        item.setAttribute('data-legend', s.name);
        return item;
      }),
    );
  }

  /** The page's type as the plot's text will use it, from a probe (estimates if not drawn). */
  #measure(yTicks: readonly string[]): {
    widest: number;
    size: number;
    tick: number;
    title: number;
    descent: number;
  } {
    const probe = (cls: string, parent: string | null, text: string) => {
      const holder = document.createElementNS(NS, 'g');
      if (parent) holder.setAttribute('class', parent);
      const t = document.createElementNS(NS, 'text');
      if (cls) t.setAttribute('class', cls);
      t.textContent = text;
      holder.append(t);
      this.svg.append(holder);
      const size = parseFloat(getComputedStyle(t).fontSize) || 12;
      let width: number;
      try {
        width = t.getComputedTextLength();
      } catch {
        width = 0; // not drawn (jsdom): estimated below
      }
      holder.remove();
      return { size, width: width > 0 ? width : text.length * size * 0.62 };
    };
    const ticks = yTicks.map((s) => probe('', 'axis', s));
    const tick = ticks[0]?.size ?? 12;
    const title = probe('axis-label', null, 'x').size;
    return {
      widest: Math.max(0, ...ticks.map((t) => t.width)),
      size: tick,
      tick: tick * 1.2,
      title: title * 1.2,
      descent: title * 0.25,
    };
  }

  /** The data coordinates under a pointer event. */
  dataAt(e: PointerEvent): [number, number] {
    const r = this.svg.getBoundingClientRect();
    const sx = ((e.clientX - r.left) / r.width) * this.#w;
    const sy = ((e.clientY - r.top) / r.height) * this.#h;
    return [this.x.invert(sx), this.y.invert(sy)];
  }
}

/** Samples f on [a, b] at n + 1 points. */
export function sample(
  f: (x: number) => number,
  a: number,
  b: number,
  n = 240,
): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i <= n; i++) {
    const x = a + ((b - a) * i) / n;
    let y: number;
    try {
      y = f(x);
    } catch {
      y = Number.NaN;
    }
    out.push([x, y]);
  }
  return out;
}

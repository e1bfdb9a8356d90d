/**
 * Line plots as SVG with d3's scales, axes and path generator: crisp at any size, printable,
 * and independent of WebGL.
 */
import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import type { ScaleLinear } from 'd3-scale';
import { select } from 'd3-selection';
import { line } from 'd3-shape';
import type { Box, PlotType } from './plotText';
import { NS, boxOf, labelBox, measured, placeLabel, probeType, typeEpoch } from './plotText';
import { rangeMessage } from '../state';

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

/** The ticks' length and the gap between a tick and its label. */
const TICK = 6;
const PAD = 5;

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
  /** The last measure of the page's type, and what it was measured for (see `#measure`). */
  #type: { key: string; value: PlotType } | null = null;
  /** Marker labels' sizes, measured once for each type's measure (see `#labelBox`). */
  readonly #labels = new Map<string, { dx: number; dy: number; width: number; height: number }>();
  #labelsKey: string | undefined;
  /** What the frame now drawn shows (null: draw it again), its clip's id, and the data's group. */
  #frameKey: string | null = null;
  #clipId = '';
  #data: SVGGElement | null = null;
  /** The CSS font of a marker label, read with the type's measure, for measuring its text. */
  #labelFont: string | null = null;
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
    // The frame (clip, axes, titles) is drawn again only when what it shows changed; a drag
    // redraws the data alone.
    const frameKey = this.#type
      ? `${this.#type.key}|${this.#h}|${JSON.stringify(this.#domains)}`
      : null;
    if (frameKey !== null && frameKey === this.#frameKey && this.#data?.isConnected) {
      this.#data.remove();
      this.#drawData(series, markers);
      return;
    }
    this.#frameKey = frameKey;
    root.selectAll('*').remove();
    this.#clipId = `clip-${Math.random().toString(36).slice(2)}`;
    const clipId = this.#clipId;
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
    this.#drawData(series, markers);
  }

  /** The series (clipped to the plot), the legend and the markers, in a group of their own. */
  #drawData(series: readonly Series[], markers: readonly Marker[]): void {
    const m = this.#margin;
    const clipId = this.#clipId;
    const root = select(this.svg).append('g').attr('class', 'plot-data');
    this.#data = root.node();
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
    // The curves' points on the screen, which a marker's label keeps clear of where it can.
    // (Only where a marker has a label to place: most redraws of a drag have none.)
    const curves: [number, number][] = [];
    if (markers.some((mk) => mk.label))
      for (const s of series)
        for (const [x, y] of s.points) if (Number.isFinite(y)) curves.push([this.x(x), this.y(y)]);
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
      const box = this.#labelBox(text.node(), mk.label, x0, y0);
      if (!box) continue;
      const chosen = placeLabel(box, x0, y0, cx, cy, mk.below ?? false, taken, inside, curves);
      text.attr('x', chosen[0]).attr('y', chosen[1]).attr('text-anchor', chosen[2]);
      taken.push(labelBox(box, x0, y0, chosen));
    }
  }

  /**
   * A marker label's box at (x0, y0). Measuring it lays the page out, so its size and offset are
   * kept per text for as long as the type's measure is (a drag moves the markers every frame).
   */
  #labelBox(node: SVGTextElement | null, label: string, x0: number, y0: number): Box | null {
    const key = this.#type?.key;
    if (key !== this.#labelsKey) {
      this.#labels.clear();
      this.#labelsKey = key;
    }
    let size =
      this.#labels.get(label) ?? (this.#labelFont ? measured(label, this.#labelFont) : null);
    if (!size) {
      const box = boxOf(node);
      if (!box) return null;
      size = { dx: box.x - x0, dy: box.y - y0, width: box.width, height: box.height };
      if (key !== undefined) this.#labels.set(label, size);
    }
    return { x: x0 + size.dx, y: y0 + size.dy, width: size.width, height: size.height };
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

  /**
   * The page's type as the plot's text will use it, from a probe (estimates if not drawn). The
   * probe forces the browser to lay the page out, so a measure is kept for as long as the plot's
   * width, its tick labels and the page's fonts stay the same (a drag redraws at every move).
   */
  #measure(yTicks: readonly string[]): PlotType {
    const key = `${this.#w}|${typeEpoch()}|${yTicks.join('|')}`;
    if (this.#type?.key === key) return this.#type.value;
    const { value, labelFont, drawn } = probeType(this.svg, yTicks);
    this.#labelFont = labelFont;
    this.#type = drawn ? { key, value } : null;
    return value;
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
    } catch (e) {
      // Outside the function's domain (a RangeError): no point there.
      rangeMessage(e);
      y = Number.NaN;
    }
    out.push([x, y]);
  }
  return out;
}

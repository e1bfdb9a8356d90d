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
    this.element.append(this.svg, caption);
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

  /** Redraws the axes, the series (clipped to the plot), a legend, and markers. */
  draw(series: readonly Series[], markers: readonly Marker[] = []): void {
    this.#last = { series, markers };
    const m = this.#margin;
    const root = select(this.svg);
    root.selectAll('*').remove();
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
      .call(axisBottom(this.x).ticks(Math.max(3, Math.min(7, Math.round(this.#w / 75)))));
    root
      .append('g')
      .attr('class', 'axis')
      .attr('transform', `translate(${m.left},0)`)
      .call(axisLeft(this.y).ticks(Math.max(3, Math.min(6, Math.round(this.#h / 50)))));
    root
      .append('text')
      .attr('class', 'axis-label')
      .attr('x', (m.left + this.#w - m.right) / 2)
      .attr('y', this.#h - 6)
      .attr('text-anchor', 'middle')
      .text(this.#o.xLabel);
    root
      .append('text')
      .attr('class', 'axis-label')
      .attr('transform', `translate(14,${(m.top + this.#h - m.bottom) / 2}) rotate(-90)`)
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
    for (const mk of markers) {
      g.append('circle')
        .attr('cx', this.x(mk.x))
        .attr('cy', this.y(mk.y))
        .attr('r', 4.5)
        .attr('fill', mk.color ?? '#111');
      if (mk.label) {
        g.append('text')
          .attr('x', this.x(mk.x) + 8)
          .attr('y', this.y(mk.y) + (mk.below ? 16 : -8))
          .attr('class', 'marker-label')
          .text(mk.label);
      }
    }
    const legend = root.append('g').attr('transform', `translate(${m.left + 10},${m.top + 6})`);
    series.forEach((s, i) => {
      const row = legend.append('g').attr('transform', `translate(0,${i * 17})`);
      row
        .append('line')
        .attr('x1', 0)
        .attr('x2', 22)
        .attr('y1', 6)
        .attr('y2', 6)
        .attr('stroke', s.color)
        .attr('stroke-width', 2.5)
        .attr('stroke-dasharray', s.dash ?? null);
      row.append('text').attr('x', 28).attr('y', 10).attr('class', 'legend').text(s.name);
    });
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

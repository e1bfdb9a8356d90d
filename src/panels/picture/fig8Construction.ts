/**
 * Fig 8 (§2.2, W5) as the article builds it: panel A, the circle seen from the side with the
 * rays to its nearest and farthest points; panel B, the circle seen from above with its square,
 * the rays to the square's corners and the tangent OT; and the picture (panels C and D), where
 * those distances are carried across to draw the trapezium, the major axis through E, the ends
 * ±a and the ellipse. r, y₀, z₀ and d are editable; every step is captioned and numbered.
 */
import type { CircleImage } from '../../core';
import { circleImage } from '../../core';
import { renderMath } from '../../render/katex';
import { texNumber, textNumber } from '../../render/tex';
import { numberField, numberInput } from '../controls';
import { h, svgEl } from '../panel';
import { FIG8_CAPTIONS } from './fig8';
import { rangeMessage } from '../../state';

/** The construction's own circle: radius r, centred y₀ above the eye (below if negative) and z₀ ahead; the picture plane at d. */
export interface Fig8Values {
  r: number;
  y0: number;
  z0: number;
  d: number;
}

const VW = 300;
const VH = 230;
const PAD = 26;

/** A map from a box of the diagram's own coordinates (x right, y up) onto the SVG, same scale. */
function fit(x0: number, x1: number, y0: number, y1: number) {
  const k = Math.min((VW - 2 * PAD) / (x1 - x0), (VH - 2 * PAD) / (y1 - y0));
  const ox = VW / 2 - (k * (x0 + x1)) / 2;
  const oy = VH / 2 + (k * (y0 + y1)) / 2;
  return { X: (x: number) => ox + k * x, Y: (y: number) => oy - k * y, k };
}

type Draw = ReturnType<typeof drawer>;

function drawer(svg: SVGSVGElement, map: ReturnType<typeof fit>) {
  const { X, Y } = map;
  return {
    line(x0: number, y0: number, x1: number, y1: number, cls: string) {
      svg.append(svgEl('line', { x1: X(x0), y1: Y(y0), x2: X(x1), y2: Y(y1), class: cls }));
    },
    dot(x: number, y: number, cls: string) {
      svg.append(svgEl('circle', { cx: X(x), cy: Y(y), r: 3.5, class: cls }));
    },
    label(x: number, y: number, text: string, dx = 5, dy = -5, anchor = 'start') {
      const t = svgEl('text', {
        x: X(x) + dx,
        y: Y(y) + dy,
        'text-anchor': anchor,
        class: 'fig8-label',
      });
      t.textContent = text;
      svg.append(t);
    },
    map,
  };
}

function diagram(id: string, title: string): { figure: HTMLElement; svg: SVGSVGElement } {
  const svg = svgEl('svg', {
    viewBox: `0 0 ${VW} ${VH}`,
    class: 'fig8-svg',
    role: 'img',
    'data-fig8-panel': id,
  }) as SVGSVGElement;
  const figure = h('figure', { class: 'fig8-figure' }, svg, h('figcaption', {}, title));
  return { figure, svg };
}

/** Panel A: looking along x, z to the right and y up; the circle is the segment at height y₀. */
function drawSide(svg: SVGSVGElement, v: Fig8Values, step: number): string {
  const { r, y0, z0, d } = v;
  const far = z0 + r;
  const span = Math.abs(y0);
  const draw: Draw = drawer(
    svg,
    fit(-0.08 * far, far * 1.04, Math.min(0, y0) - 0.15 * span, Math.max(0, y0) + 0.15 * span),
  );
  const vNear = (y0 * d) / (z0 - r);
  const vFar = (y0 * d) / (z0 + r);
  const top = Math.max(0, y0, vNear);
  const bottom = Math.min(0, y0, vNear);
  const over = 0.12 * (top - bottom);
  draw.line(0, 0, far, 0, 'fig8-level');
  draw.line(d, bottom - over, d, top + over, 'fig8-plane');
  draw.label(d, y0 < 0 ? top + over : bottom - over, 'picture plane', 6, y0 < 0 ? 4 : 8);
  draw.line(z0 - r, y0, z0 + r, y0, 'fig8-circle');
  draw.dot(z0, y0, 'fig8-centre');
  draw.dot(0, 0, 'fig8-eye');
  draw.label(0, 0, 'O', -6, -6, 'end');
  if (step >= 1) {
    draw.line(0, 0, Math.max(z0 - r, d), (y0 * Math.max(z0 - r, d)) / (z0 - r), 'fig8-ray');
    draw.line(0, 0, Math.max(z0 + r, d), (y0 * Math.max(z0 + r, d)) / (z0 + r), 'fig8-ray');
    draw.dot(d, vNear, 'fig8-mark');
    draw.dot(d, vFar, 'fig8-mark');
    const below = y0 < 0;
    draw.label(d, vNear, `v = ${textNumber(vNear, 3)}`, 6, below ? 14 : -6);
    draw.label(d, vFar, `v = ${textNumber(vFar, 3)}`, 6, below ? -6 : 14);
  }
  return `Panel A, the circle from the side: the eye O, the picture plane at d = ${textNumber(d, 3)}, the circle edge-on ${textNumber(Math.abs(y0), 3)} ${y0 < 0 ? 'below' : 'above'} the eye from z = ${textNumber(z0 - r, 3)} to ${textNumber(z0 + r, 3)}${step >= 1 ? `; the rays to its nearest and farthest points cross the picture at v = ${textNumber(vNear, 3)} and ${textNumber(vFar, 3)}` : ''}.`;
}

/** Panel B: from above, x to the right and z up the page; the circle, its square, the tangent. */
function drawTop(svg: SVGSVGElement, v: Fig8Values, step: number, e: CircleImage): string {
  const { r, z0, d } = v;
  const draw: Draw = drawer(svg, fit(-r * 1.15, r * 1.15, -0.04 * (z0 + r), (z0 + r) * 1.03));
  const { X, Y, k } = draw.map;
  // The picture plane runs across the whole diagram, its labels at the two ends.
  const wide = (VW / 2 - 6) / k;
  draw.line(-wide, d, wide, d, 'fig8-plane');
  draw.label(-wide, d, 'picture', 0, -6);
  svg.append(svgEl('circle', { cx: X(0), cy: Y(z0), r: k * r, class: 'fig8-circle' }));
  svg.append(
    svgEl('rect', {
      x: X(-r),
      y: Y(z0 + r),
      width: 2 * r * k,
      height: 2 * r * k,
      class: 'fig8-square',
    }),
  );
  draw.dot(0, z0, 'fig8-centre');
  draw.label(0, z0, 'C', 5, -5);
  draw.dot(0, 0, 'fig8-eye');
  draw.label(0, 0, 'O', 6, 4);
  if (step >= 2)
    for (const [x, z] of [
      [-r, z0 - r],
      [r, z0 - r],
      [-r, z0 + r],
      [r, z0 + r],
    ] as const) {
      draw.line(0, 0, x, z, 'fig8-ray');
      draw.dot((x * d) / z, d, 'fig8-mark');
    }
  if (step >= 3) {
    // The tangent from O touches the circle at T, at the angle COT = asin(r/z₀) from the axis.
    const phi = Math.asin(r / z0);
    const len = Math.sqrt(z0 * z0 - r * r);
    const t = [len * Math.sin(phi), len * Math.cos(phi)] as const;
    draw.line(0, 0, t[0], t[1], 'fig8-tangent');
    draw.line(0, z0, t[0], t[1], 'fig8-radius');
    draw.dot(t[0], t[1], 'fig8-mark');
    draw.label(t[0], t[1], 'T', 6, 4);
    draw.line(0, d, e.a, d, 'fig8-a');
    draw.label(wide, d, `a = ${textNumber(e.a, 3)}`, 0, -6, 'end');
  }
  return `Panel B, the circle from above: radius ${textNumber(r, 3)}, centre C ${textNumber(z0, 3)} ahead, in its square${step >= 2 ? '; the rays to the square’s corners cross the picture at u = ±' + textNumber((r * d) / (z0 - r), 3) + ' and ±' + textNumber((r * d) / (z0 + r), 3) : ''}${step >= 3 ? `; the tangent OT, ${textNumber(Math.sqrt(z0 * z0 - r * r), 3)} long, crosses it at a = ${textNumber(e.a, 3)}` : ''}.`;
}

/** Panels C and D: the picture, u to the right and v up, with the horizon at v = 0. */
function drawPicture(svg: SVGSVGElement, v: Fig8Values, step: number, e: CircleImage): string {
  const { r, y0, z0, d } = v;
  const vNear = (y0 * d) / (z0 - r);
  const vFar = (y0 * d) / (z0 + r);
  const uNear = (r * d) / (z0 - r);
  const uFar = (r * d) / (z0 + r);
  const draw: Draw = drawer(
    svg,
    fit(-uNear * 1.1, uNear * 1.1, Math.min(0, vNear * 1.05), Math.max(0, vNear * 1.05)),
  );
  const { X, Y, k } = draw.map;
  draw.line(-uNear * 1.1, 0, uNear * 1.1, 0, 'fig8-level');
  draw.label(-uNear * 1.1, 0, 'horizon', 0, y0 < 0 ? -5 : 13);
  /** The circle's image, the ellipse of semi-axes a and b about E. */
  const ellipse = (attrs: Record<string, string>): SVGElement =>
    svgEl('ellipse', { cx: X(0), cy: Y(e.c), rx: k * e.a, ry: k * e.b, ...attrs });
  // What the steps build, faintly, so that the picture is never empty.
  if (step < 4) svg.append(ellipse({ class: 'fig8-goal', 'data-fig8-goal': '' }));
  if (step >= 1) {
    draw.line(-uNear, vNear, uNear, vNear, 'fig8-ray');
    draw.line(-uNear, vFar, uNear, vFar, 'fig8-ray');
    draw.line(-uNear, e.c, uNear, e.c, 'fig8-major');
    draw.dot(0, e.c, 'fig8-e');
    draw.label(0, e.c, 'E', 5, y0 < 0 ? 14 : -5);
  }
  if (step >= 2) {
    const corners = [
      [-uNear, vNear],
      [uNear, vNear],
      [uFar, vFar],
      [-uFar, vFar],
    ] as const;
    svg.append(
      svgEl('polygon', {
        points: corners.map(([u, w]) => `${X(u)},${Y(w)}`).join(' '),
        class: 'fig8-square',
      }),
    );
  }
  if (step >= 3) {
    draw.dot(-e.a, e.c, 'fig8-mark');
    draw.dot(e.a, e.c, 'fig8-mark');
    draw.label(e.a, e.c, '+a', 5, -5);
    draw.label(-e.a, e.c, '−a', -5, -5, 'end');
  }
  if (step >= 4) {
    draw.line(-e.a, vNear, -e.a, vFar, 'fig8-guide');
    draw.line(e.a, vNear, e.a, vFar, 'fig8-guide');
    svg.append(ellipse({ class: 'fig8-ellipse' }));
  }
  if (step >= 5) {
    draw.line(-uNear, vNear, uFar, vFar, 'fig8-ray');
    draw.line(uNear, vNear, -uFar, vFar, 'fig8-ray');
    const cImage = (y0 * d) / z0;
    draw.dot(0, cImage, 'fig8-c');
    draw.label(0, cImage, 'C′', -6, y0 < 0 ? -5 : 14, 'end');
  }
  return `The picture (panels C and D)${step >= 1 ? `: the lines v = ${textNumber(vNear, 3)} and ${textNumber(vFar, 3)}, the major axis midway at v = ${textNumber(e.c, 3)} through E` : ', with the horizon and, dashed, the ellipse the steps build'}${step >= 2 ? '; the trapezium, the image of the square' : ''}${step >= 3 ? `; the ends of the major axis at u = ±${textNumber(e.a, 3)}` : ''}${step >= 4 ? `; the ellipse with semi-axes ${textNumber(e.a, 3)} and ${textNumber(e.b, 3)}` : ''}${step >= 5 ? `; the diagonals cross at C′, v = ${textNumber((y0 * d) / z0, 3)}, δ = ${textNumber(e.delta, 3)} from E` : ''}.`;
}

export interface Fig8Construction {
  readonly element: HTMLElement;
  /** The step shown, 0–5 (0: the set-up only). */
  readonly step: number;
}

/** The section, with its own r, y₀, z₀, d; `onStep` is told when the step changes. */
export function createFig8Construction(onStep: (step: number) => void): Fig8Construction {
  const v: Fig8Values = { r: 1, y0: -1.5, z0: 3, d: 1 };
  let step = 0;
  const a = diagram('A', 'A · from the side');
  const b = diagram('B', 'B · from above');
  const c = diagram('C', 'C, D · the picture');
  const caption = h('p', { class: 'readout-text fig8-caption', 'data-readout': 'fig8-caption' });
  const math = h('div', { class: 'math', 'data-readout': 'fig8-numbers' });
  const message = h('p', { class: 'readout-text', 'data-readout-text': 'fig8' });
  const counter = h('span', { class: 'fig8-counter', 'aria-hidden': 'true' });
  const back = h(
    'button',
    { type: 'button', 'data-action': 'fig8-back', 'aria-label': 'Fig 8: previous step' },
    '◀',
  );
  const next = h('button', { type: 'button', 'data-action': 'fig8-step' }, 'Fig 8: next step');

  const draw = (): void => {
    next.textContent = step === 5 ? 'Fig 8: start again' : `Fig 8: step ${step + 1} of 5 ▶`;
    back.disabled = step === 0;
    counter.textContent = `step ${step} of 5`;
    caption.textContent = FIG8_CAPTIONS[step] ?? '';
    let e: CircleImage;
    try {
      e = circleImage(v.r, v.y0, v.z0, v.d);
    } catch (err) {
      message.textContent = rangeMessage(err);
      return;
    }
    message.textContent = '';
    for (const s of [a.svg, b.svg, c.svg]) {
      s.replaceChildren();
      s.setAttribute('data-fig8-step', String(step));
    }
    a.svg.setAttribute('aria-label', drawSide(a.svg, v, step));
    b.svg.setAttribute('aria-label', drawTop(b.svg, v, step, e));
    c.svg.setAttribute('aria-label', drawPicture(c.svg, v, step, e));
    const n = (x: number) => texNumber(x, 4);
    const { r, y0, z0, d } = v;
    const rows = [
      String.raw`v_{\text{near}} = \frac{y_0 d}{z_0 - r} = ${n((y0 * d) / (z0 - r))},\quad v_{\text{far}} = \frac{y_0 d}{z_0 + r} = ${n((y0 * d) / (z0 + r))}`,
      String.raw`c = \frac{y_0 z_0 d}{z_0^2 - r^2} = ${n(e.c)},\quad a = \frac{r d}{\sqrt{z_0^2 - r^2}} = ${n(e.a)}`,
      String.raw`b = \frac{r |y_0| d}{z_0^2 - r^2} = ${n(e.b)},\quad \delta = \frac{-r^2 y_0 d}{z_0 (z_0^2 - r^2)} = ${n(e.delta)}`,
    ];
    renderMath(
      math,
      [
        String.raw`\begin{gathered} ${rows.join(' \\\\[4pt] ')} \end{gathered}`,
        String.raw`\begin{gathered} ${rows.map((row) => row.replace(',\\quad', ' \\\\ ')).join(' \\\\[4pt] ')} \end{gathered}`,
      ],
      { display: true },
    );
  };
  const go = (to: number): void => {
    step = (to + 6) % 6;
    draw();
    onStep(step);
  };
  next.addEventListener('click', () => go(step + 1));
  back.addEventListener('click', () => go(step - 1));

  const fields = (
    [
      ['r', 'r (radius)'],
      ['y0', 'y₀ (height)'],
      ['z0', 'z₀ (ahead)'],
      ['d', 'd (picture)'],
    ] as const
  ).map(([key, label]) =>
    numberField({
      label,
      name: `fig8-${key}`,
      get: () => v[key],
      set: (x) => {
        const value = numberInput(x, label);
        if ((key === 'r' || key === 'd') && !(value > 0))
          throw new RangeError(`${label}: expected a number greater than 0`);
        if (key === 'y0' && value === 0)
          throw new RangeError(`${label}: at eye level the circle is seen edge-on, as a line`);
        if (key === 'z0' && !(value > v.r))
          throw new RangeError(`${label}: the circle must be wholly in front of the eye (z₀ > r)`);
        if (key === 'r' && !(v.z0 > value))
          throw new RangeError(`${label}: the circle must be wholly in front of the eye (r < z₀)`);
        v[key] = value;
        draw();
      },
    }),
  );
  const element = h(
    'section',
    { class: 'readout fig8-construction', 'data-section': 'fig8' },
    h('h3', {}, 'Fig 8 built step by step (§2.2, W5)'),
    h('div', { class: 'row4' }, ...fields.map((f) => f.element)),
    h('div', { class: 'buttons fig8-steps' }, back, next, counter),
    caption,
    h('div', { class: 'fig8-panels' }, a.figure, b.figure, c.figure),
    math,
    message,
    h(
      'p',
      { class: 'readout-text' },
      'The same steps are drawn on the scene’s first floor inlay in the picture above when the arches are seen straight ahead in linear perspective (the “Fig 8 view”).',
    ),
  );
  fields.forEach((f) => f.update());
  draw();
  return {
    element,
    get step() {
      return step;
    },
  };
}

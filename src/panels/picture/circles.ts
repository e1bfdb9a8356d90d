/**
 * Circles in perspective (§2.2, Figs 8, 10–13; Appendix 1): the ellipse that a circle of the
 * scene projects to in linear perspective, drawn with its axes, its centre E and the image C′ of
 * the circle's centre (which is not E); for the first inlay straight ahead, the semi-axes of
 * §2.2 (W5), the cone of Appendix 1 (W15) and Fig 8's construction; for the wheel, Wootton's
 * rule (§2.3).
 */
import { axleAngle, circleImage, coneHalfAngle, conicImage } from '../../core';
import { texNumber } from '../../render/tex';
import type { FormulaRow } from '../formulaList';
import { formulaList } from '../formulaList';
import { h } from '../panel';
import { drawFig8 } from './fig8';
import type { PictureFrame } from './svg';
import { svgEl } from './svg';
import { rangeMessage } from '../../state';
import { DEG } from '../../core/units';

export interface Circles {
  readonly element: HTMLElement;
  update(frame: PictureFrame, layer: SVGGElement, fig8Step: number): void;
}

/** Equations side by side, or one under another where the column is narrow. */
const lines = (parts: readonly string[]): string[] => [
  parts.join(',\\quad '),
  `\\begin{gathered} ${parts.join(' \\\\ ')} \\end{gathered}`,
];

export function createCircles(children: readonly HTMLElement[]): Circles {
  const list = formulaList({ 'data-readout': 'circle' }, true);
  const note = h('p', { class: 'readout-text' });
  const wootton = h('p', { class: 'lock-text', 'data-readout': 'wootton' });
  const element = h(
    'section',
    { class: 'readout' },
    h('h3', {}, 'Circles in perspective (§2.2, Fig 8, 10, 11)'),
    list.element,
    note,
    wootton,
    ...children,
  );
  return {
    element,
    update({ state: s, world, k, X, Y, project, toView, dirToView }, layer, fig8Step) {
      const rows: FormulaRow[] = [];
      wootton.textContent = '';
      if (s.projection === 'linear') {
        for (const c of world.circles) {
          if (!(c.id === 'wheel' || c.id === 'inlay-1' || c.id === 'arch-R1')) continue;
          const centre = toView(c.centre);
          const normal = dirToView(c.normal);
          let img;
          try {
            img = conicImage(centre, normal, c.radius, s.d);
          } catch (e) {
            // A circle seen edge-on or through the eye has no ellipse to draw.
            rangeMessage(e);
            continue;
          }
          if (!img.ellipse) continue;
          const { centre: e, semiAxes, angle } = img.ellipse;
          const g = svgEl('g', { class: 'ellipse', 'data-ellipse': c.id });
          const rot = `rotate(${(-angle / DEG).toFixed(3)} ${X(e[0])} ${Y(e[1])})`;
          g.append(
            svgEl('ellipse', {
              cx: X(e[0]),
              cy: Y(e[1]),
              rx: k * semiAxes[0],
              ry: k * semiAxes[1],
              transform: rot,
            }),
          );
          g.append(
            svgEl('path', {
              d: `M${X(e[0]) - k * semiAxes[0]},${Y(e[1])}h${2 * k * semiAxes[0]}M${X(e[0])},${Y(e[1]) - k * semiAxes[1]}v${2 * k * semiAxes[1]}`,
              transform: rot,
              class: 'axes',
            }),
          );
          g.append(svgEl('circle', { cx: X(e[0]), cy: Y(e[1]), r: 3.5, class: 'centre-e' }));
          const cImg = project(centre);
          if (cImg)
            g.append(
              svgEl('circle', { cx: X(cImg[0]), cy: Y(cImg[1]), r: 3.5, class: 'centre-c' }),
            );
          layer.append(g);
          rows.push({
            id: c.id,
            label: `${c.id}: the ellipse's centre E, semi-axes, major axis, and the image C′ of the circle's centre`,
            tex: lines([
              `E = (${texNumber(e[0], 4)},\\ ${texNumber(e[1], 4)})`,
              `\\text{semi-axes } ${texNumber(semiAxes[0], 4)},\\ ${texNumber(semiAxes[1], 4)}`,
              `\\text{major axis at } ${texNumber(angle / DEG, 2)}^\\circ`,
              ...(cImg ? [`C' = (${texNumber(cImg[0], 4)},\\ ${texNumber(cImg[1], 4)})`] : []),
            ]),
          });
          if (c.id === 'wheel') {
            try {
              const a = axleAngle(centre, normal, c.radius, s.d) / DEG;
              wootton.textContent = `Wootton's rule (§2.3): the angle between the ellipse's major axis and the axle's image is ${a.toFixed(2)}°. It is exactly 90° for a wheel at the centre of the picture and drifts as the wheel moves to the side (Fig 13).`;
            } catch (e) {
              rangeMessage(e);
              wootton.textContent = '';
            }
          }
        }
        // Fig 8 for the first inlay, when it is straight ahead: the semi-axes of §2.2 (W5).
        const inlay = world.circles.find((c) => c.id === 'inlay-1');
        if (inlay && s.yaw === 0 && s.pitch === 0 && s.eye[0] === 0) {
          const y0 = inlay.centre[1] - s.eye[1];
          const z0 = inlay.centre[2] - s.eye[2];
          if (z0 > inlay.radius) {
            const e = circleImage(inlay.radius, y0, z0, s.d);
            rows.push({
              id: 'fig8',
              label: '§2.2 (Fig 8): the semi-axes a, b, the centre height c and the offset δ',
              tex: lines([
                `a = \\tfrac{r d}{\\sqrt{z_0^2 - r^2}} = ${texNumber(e.a, 4)}`,
                `b = \\tfrac{r |y_0| d}{z_0^2 - r^2} = ${texNumber(e.b, 4)}`,
                `c = ${texNumber(e.c, 4)}`,
                `\\delta = ${texNumber(e.delta, 4)}`,
              ]),
            });
            // Appendix 1 (W15): the half-angle of the cone of rays across the circle.
            const alpha = coneHalfAngle(inlay.radius, inlay.radius, z0);
            rows.push({
              id: 'appendix1',
              label: 'Appendix 1: the half-angle α of the cone of rays, which equals a/d of §2.2',
              tex: lines([
                `\\tan\\alpha = \\tfrac{a}{\\sqrt{z_0^2 - b^2}} = ${texNumber(Math.tan(alpha), 4)}`,
                `\\alpha = ${texNumber(alpha / DEG, 2)}^\\circ`,
              ]),
            });
            drawFig8(layer, e, inlay.radius, y0, z0, s.d, X, Y, fig8Step);
          }
        }
      }
      list.show(rows);
      note.textContent = rows.length
        ? ''
        : 'Choose the arches or the wheel, in linear perspective, to see circles turn into ellipses.';
    },
  };
}

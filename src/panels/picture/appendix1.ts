/**
 * Appendix 1 (W15): the elliptical cone of rays from the eye to a flat ellipse above or below
 * it, with its semi-axes a, b, height y₀ and distance z₀ editable: tan α across, the rays to its
 * farthest and nearest points, and A1.2 and A1.3 for the cone's axis and semi-angle, each with
 * its numbers; the cone's axis is compared with the image's centre E, which it is not.
 */
import { ellipticalCone } from '../../core';
import { renderMath } from '../../render/katex';
import { texNumber, textNumber } from '../../render/tex';
import { numberField, numberInput } from '../controls';
import { h } from '../panel';
import { rangeMessage } from '../../state';

export function createAppendix1(): HTMLElement {
  // Appendix 1's own example shape: an ellipse 1.2 × 0.8 m, 2 m above the eye, 4 m ahead.
  const v = { a: 1.2, b: 0.8, y0: 2, z0: 4 };
  const math = h('div', { class: 'math', 'data-readout': 'appendix1' });
  const words = h('p', { class: 'readout-text', 'data-readout-text': 'appendix1' });
  const draw = (): void => {
    let c;
    try {
      c = ellipticalCone(v.a, v.b, v.y0, v.z0);
    } catch (e) {
      math.replaceChildren();
      words.textContent = rangeMessage(e);
      return;
    }
    const n = (x: number) => texNumber(x, 4);
    const deg = (x: number) => texNumber((x * 180) / Math.PI, 2);
    const rows = [
      String.raw`\tan\alpha = \frac{a}{\sqrt{z_0^2 - b^2}} = \frac{${n(v.a)}}{\sqrt{${n(v.z0)}^2 - ${n(v.b)}^2}} = ${n(c.tanAlpha)}`,
      String.raw`\tan\beta_1 = \frac{y_0}{z_0 + b} = ${n(Math.tan(c.beta1))},\quad \tan\beta_2 = \frac{y_0}{z_0 - b} = ${n(Math.tan(c.beta2))}`,
      String.raw`\tan\beta_0 = \frac{\tan\frac{\beta_2}{2} + \tan\frac{\beta_1}{2}}{1 - \tan\frac{\beta_1}{2}\tan\frac{\beta_2}{2}} = ${n(c.tanAxis)}\quad(\text{A1.2}),\ \beta_0 = ${deg(Math.atan(c.tanAxis))}^\circ`,
      String.raw`\tan\beta_{\text{semi}} = \frac{\tan\frac{\beta_2}{2} - \tan\frac{\beta_1}{2}}{1 + \tan\frac{\beta_1}{2}\tan\frac{\beta_2}{2}} = ${n(c.tanSemi)}\quad(\text{A1.3})`,
    ];
    renderMath(
      math,
      [
        String.raw`\begin{gathered} ${rows.join(' \\\\[6pt] ')} \end{gathered}`,
        String.raw`\begin{gathered} ${rows.map((r) => r.replace(',\\quad', ' \\\\ ').replace('\\quad(\\text{A1.2}),\\ ', ' \\\\ (\\text{A1.2})\\ ')).join(' \\\\[6pt] ')} \end{gathered}`,
      ],
      { display: true },
    );
    const centre = (Math.tan(c.beta1) + Math.tan(c.beta2)) / 2;
    words.textContent = `The cone’s axis points ${textNumber((Math.atan(c.tanAxis) * 180) / Math.PI, 2)}° from the line of sight; the ellipse’s image is centred at v = ${textNumber(centre, 4)}, the tangent of ${textNumber((Math.atan(centre) * 180) / Math.PI, 2)}°: the picture’s ellipse is not centred on the cone’s axis, just as E is not the image of the circle’s centre (§2.2). For a = b = r, tan α is §2.2’s semi-axis a = r/√(z₀² − r²).`;
  };
  const fields = (
    [
      ['a', 'a (across, m)'],
      ['b', 'b (ahead, m)'],
      ['y0', 'y₀ (height, m)'],
      ['z0', 'z₀ (ahead, m)'],
    ] as const
  ).map(([key, label]) =>
    numberField({
      label,
      name: `appendix1-${key}`,
      get: () => v[key],
      set: (x) => {
        const value = numberInput(x, label);
        if ((key === 'a' || key === 'b') && !(value > 0))
          throw new RangeError(`${label}: expected a number greater than 0`);
        if (key === 'z0' && !(value > v.b))
          throw new RangeError(`${label}: the ellipse must be wholly in front of the eye (z₀ > b)`);
        if (key === 'b' && !(v.z0 > value))
          throw new RangeError(`${label}: the ellipse must be wholly in front of the eye (b < z₀)`);
        v[key] = value;
        draw();
      },
    }),
  );
  const element = h(
    'section',
    { class: 'readout', 'data-section': 'appendix1' },
    h('h3', {}, 'Appendix 1: the elliptical cone of rays (Fig 11, W15)'),
    h('div', { class: 'row4' }, ...fields.map((f) => f.element)),
    math,
    words,
  );
  fields.forEach((f) => f.update());
  draw();
  return element;
}

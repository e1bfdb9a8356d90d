/**
 * The `airy` panel (§4): why Airy's projection looks as it does and how good it is. Plots of
 * r(θ) (Fig 22 left) against linear perspective's tan θ and the equidistant θ; Q(θ)·sin θ
 * (Fig 22 right); the area and shape errors ε_A, ε_D (Eq 22). Table 2 live, with a perturbation
 * the learner shapes; Airy's balance radius and the free edge (notes 7, 8); Tissot indicatrices.
 */
import { airyInverse, airyRadius } from '../../core';
import type { LabState, PerturbShape } from '../../state';
import { misrepresentationOf, perturbation } from '../../state';
import { LinePlot, sample } from '../../render/plot';
import { renderMath } from '../../render/katex';
import { textNumber } from '../../render/tex';
import { attempt, numberField, selectField } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary } from '../panel';
import { degrees, spoken } from '../words';
import { AIRY_COLOURS, createMapPlots } from './mapPlots';
import { createTable2 } from './table2';
import { createMapComparison } from './mapComparison';
import { shapeByDrag } from './hPlotDrag';
import { drawTissot } from './tissot';
import { DEG } from '../../core/units';

const C = AIRY_COLOURS;

export function createAiryPanel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  const set = (input: Parameters<typeof store.setState>[0]) => store.setState(input);

  const mapPlots = createMapPlots();
  const hPlot = new LinePlot({
    title: 'The perturbation h(θ) added to r(θ): drag on the plot to shape it',
    xLabel: 'θ (radians)',
    yLabel: 'h',
    xDomain: [0, 1],
    yDomain: [-0.05, 0.05],
    height: 220,
  });
  const iPlot = new LinePlot({
    title: 'The integral against the amplitude a of h: its minimum is at a = 0',
    xLabel: 'a',
    yLabel: '∫ Q sin θ dθ',
    xDomain: [-0.05, 0.05],
    yDomain: [0, 1],
    height: 220,
  });

  const thetaMaxField = numberField({
    label: 'θmax',
    name: 'thetaMax',
    get: () => st().thetaMax,
    set: (x) => set({ thetaMax: x }),
    slider: { min: 1, max: 179, step: 0.5 },
    unit: '°',
  });
  const balanceField = numberField({
    label: 'balance radius β',
    name: 'balance',
    get: () => st().balance,
    set: (x) => set({ balance: x }),
    slider: { min: 0, max: 179, step: 0.5 },
    unit: '°',
  });
  const ampField = numberField({
    label: 'amplitude a',
    name: 'perturb-a',
    get: () => st().perturb[0],
    set: (x) => set({ perturb: `${x},${st().perturb[1]}` }),
    slider: { min: -0.05, max: 0.05, step: 0.0005 },
  });
  const nField = numberField({
    label: 'n (sin nπθ/θmax)',
    name: 'perturb-n',
    get: () => st().perturb[1],
    set: (x) => set({ perturb: `${st().perturb[0]},${x}` }),
    slider: { min: 1, max: 8, step: 1 },
  });
  const shapeField = selectField<PerturbShape>({
    label: 'h(θ)',
    name: 'perturbShape',
    options: [
      ['sine', 'a·sin(nπθ/θmax)'],
      ['bump', 'a bump: a·16x²(1−x)², x = θ/θmax'],
    ],
    get: () => st().perturbShape,
    set: (perturbShape) => set({ perturbShape }),
    report,
  });

  const integral = h('div', { class: 'math', 'data-readout': 'misrepresentation' });
  const table2 = createTable2(set, report);
  const comparison = createMapComparison((preset) => attempt(() => set({ preset }), report));

  const free = h('div', { class: 'free-edge', 'data-readout': 'free-edge' });
  const freeButton = h(
    'button',
    { type: 'button', 'data-action': 'balance-thetamax' },
    'Balance over the whole map: β = θmax',
  );
  freeButton.addEventListener('click', () =>
    attempt(
      () => set({ balance: Math.min(179, st().thetaMax), perturb: [0, st().perturb[1]] }),
      report,
    ),
  );
  const eq26Button = h('button', { type: 'button', 'data-action': 'balance-zero' }, 'Eq 26: β = 0');
  eq26Button.addEventListener('click', () => attempt(() => set({ balance: 0 }), report));
  const scale = h('div', { class: 'math', 'data-readout': 'scale' });

  const tissotLinear = h('div', { class: 'tissot', 'data-readout': 'tissot-linear' });
  const tissotAiry = h('div', { class: 'tissot', 'data-readout': 'tissot-airy' });

  const integralHeading = h('span', { class: 'math-inline' });
  renderMath(integralHeading, String.raw`\int_0^{\theta_{\max}} Q\sin\theta\,d\theta`);
  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel airy-panel' },
    summary.element,
    h('header', { class: 'panel-head' }, h('h2', {}, 'Airy’s balance of errors (§4)')),
    h(
      'p',
      { class: 'lead' },
      'A wide view is a map of the sphere of directions around the eye. Linear perspective maps the angle θ from the line of sight to r = tan θ, which runs off to infinity at 90°. Airy chose r(θ) to make the summed squares of the area and shape errors as small as possible (Eq 22–26).',
    ),
    mapPlots.element,
    h('div', { class: 'math', 'data-readout': 'eq26' }),
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'The scale at the centre (note 8)'),
      scale,
      h(
        'p',
        { class: 'erratum', 'data-readout': 'note8' },
        'The article cannot account for r(1) = 1.024 when it set the scale so that θ = 1 maps to r = 1. There is nothing to account for: that scale fixes only the centre, where the map is exactly true (r = θ to first order, r′(0) = 1). Away from the centre every azimuthal map stretches the rings around its centre — a ring of circumference 2π sin θ on the sphere becomes one of 2π r — and Airy’s balance answers by stretching radially too (r′ > 1), so that shapes stay closer to true. So r runs ahead of θ, by θ³/48 near the centre (note 8).',
      ),
    ),
    h(
      'section',
      { class: 'table-section' },
      h(
        'h3',
        {},
        'Table 2, live: the misrepresentation ',
        integralHeading,
        ' (Eq 24 without its 2π)',
      ),
      h(
        'div',
        { class: 'controls two' },
        h(
          'div',
          {},
          thetaMaxField.element,
          balanceField.element,
          h('div', { class: 'buttons' }, eq26Button, freeButton),
        ),
        h('div', {}, shapeField.element, ampField.element, nField.element),
      ),
      integral,
      h('div', { class: 'plots' }, hPlot.element, iPlot.element),
      table2,
    ),
    h('section', { class: 'readout' }, h('h3', {}, 'A map whose edge is free (note 7)'), free),
    comparison.element,
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'Distortion on the picture: Tissot indicatrices, linear (left) and Airy (right)'),
      h(
        'p',
        { class: 'hint' },
        'Small circles of equal angular size on the sphere of directions, drawn through each projection, out to half the field of view. Linear perspective stretches them radially towards its edge; Airy keeps them rounder and more even.',
      ),
      h('div', { class: 'tissots' }, tissotLinear, tissotAiry),
    ),
  );
  container.append(root);
  // Eq 26, and Airy's general form of 1861 (named in the readout's heading).
  const eq26Tex = String.raw`r(\theta) = \tan\tfrac{\theta}{2} - \frac{2\ln\cos\frac{\theta}{2}}{\tan\frac{\theta}{2}}`;
  const airy1861 = String.raw`r_\beta(\theta) = -2\left[\frac{\ln\cos\frac{\theta}{2}}{\tan\frac{\theta}{2}} + \tan\tfrac{\theta}{2}\,\frac{\ln\cos\frac{\beta}{2}}{\tan^2\frac{\beta}{2}}\right]`;
  renderMath(
    root.querySelector('[data-readout="eq26"]') as HTMLElement,
    [
      `${eq26Tex},\\qquad ${airy1861}`,
      `\\begin{gathered} ${eq26Tex} \\\\[6pt] ${airy1861} \\end{gathered}`,
      String.raw`\begin{aligned} r(\theta) &= \tan\tfrac{\theta}{2} - \frac{2\ln\cos\frac{\theta}{2}}{\tan\frac{\theta}{2}} \\[6pt] r_\beta(\theta) &= -2\left[\frac{\ln\cos\frac{\theta}{2}}{\tan\frac{\theta}{2}}\right. \\ &\qquad \left. + \tan\tfrac{\theta}{2}\,\frac{\ln\cos\frac{\beta}{2}}{\tan^2\frac{\beta}{2}}\right] \end{aligned}`,
    ],
    { display: true },
  );

  shapeByDrag(hPlot, st, set, report);

  let curveKey = '';
  let curve: [number, number][] = [];

  const fields = [thetaMaxField, balanceField, ampField, nField, shapeField];
  // Redraw only for the keys this panel shows (not for a drag of the t, say).
  const mine = changeGate(store, ['measure']);
  return {
    update() {
      if (!mine()) return;
      const s = st();
      fields.forEach((f) => f.update());
      nField.element.hidden = s.perturbShape === 'bump';
      const tm = s.thetaMax * DEG;

      mapPlots.draw(s);
      comparison.update(() => store.derived.comparison, s.thetaMax);

      // Table 2 for the current state.
      const value = store.derived.misrepresentation;
      const base = misrepresentationOf({ ...s, perturb: [0, s.perturb[1]] });
      const eq26 = misrepresentationOf({ ...s, balance: 0, perturb: [0, 1] });
      const integralTex = String.raw`\int_0^{${textNumber(s.thetaMax, 2)}^\circ} Q(\theta)\sin\theta\,d\theta = ${value.toPrecision(6)}`;
      const baseTex = String.raw`h = 0\!: ${base.toPrecision(6)}`;
      const diffTex = String.raw`\Delta = ${value === base ? '0' : (value - base >= 0 ? '+' : '') + (value - base).toExponential(3)}`;
      renderMath(
        integral,
        [
          `${integralTex},\\quad ${baseTex},\\quad ${diffTex}`,
          `\\begin{gathered} ${integralTex} \\\\ ${baseTex},\\quad ${diffTex} \\end{gathered}`,
          `\\begin{gathered} ${integralTex} \\\\ ${baseTex} \\\\ ${diffTex} \\end{gathered}`,
        ],
        { display: true },
      );
      const hf = perturbation(s);
      hPlot.setDomains([0, tm], [-0.05, 0.05]);
      hPlot.draw([
        {
          name: 'h(θ)',
          color: C.h,
          points: sample((t) => (hf ? hf(t) : 0), 0, tm, 120),
          width: 2.5,
        },
      ]);
      const key = `${s.thetaMax}/${s.balance}/${s.perturb[1]}/${s.perturbShape}`;
      if (key !== curveKey) {
        curveKey = key;
        curve = [];
        for (let k = -20; k <= 20; k++) {
          const a = (k / 20) * 0.05;
          curve.push([a, misrepresentationOf({ ...s, perturb: [a, s.perturb[1]] })]);
        }
      }
      const ys = curve.map((p) => p[1]);
      const lo = Math.min(...ys);
      const hi = Math.max(...ys);
      iPlot.setDomains([-0.05, 0.05], [lo - (hi - lo) * 0.05, hi + (hi - lo) * 0.1]);
      iPlot.draw(
        [{ name: '∫ Q sin θ dθ', color: C.h, points: curve }],
        [{ x: s.perturb[0], y: value, label: `a = ${s.perturb[0]}`, color: '#111' }],
      );

      // Note 7: the free edge.
      const balanced = misrepresentationOf({
        ...s,
        balance: Math.min(179.9, s.thetaMax),
        perturb: [0, 1],
      });
      free.textContent = `For θmax = ${textNumber(s.thetaMax, 2)}°: Eq 26 gives ${eq26.toPrecision(4)}; Airy's general formula balanced over the whole map (β = θmax) gives ${balanced.toPrecision(4)} — ${(eq26 / balanced).toFixed(1)} times less misrepresentation. The article conjectures that Eq 26 is best for every θmax; that holds only if the map's edge is held fixed. Table 2's perturbations all vanish at θmax, so they test exactly that fixed-edge stationarity, which Eq 26 passes. A map's edge is free: let h(θmax) ≠ 0 and Eq 26 can be beaten, by Airy's own 1861 formula with β = θmax (note 7; at 1, π/2, 3π/4 the factors are 2.8, 3.4, 6.9).`;

      const series = String.raw`r(\theta) = \theta + \tfrac{\theta^3}{48} + \tfrac{\theta^5}{320} + \cdots \Rightarrow r'(0) = 1`;
      const values = [`r(1) = ${airyRadius(1).toFixed(4)}`, `r(${airyInverse(1).toFixed(4)}) = 1`];
      renderMath(
        scale,
        [
          `${series};\\quad ${values.join(',\\quad ')}`,
          `\\begin{gathered} ${series} \\\\ ${values.join(',\\quad ')} \\end{gathered}`,
          `\\begin{gathered} ${series.replace('\\Rightarrow', '\\\\ \\Rightarrow')} \\\\ ${values.join(' \\\\ ')} \\end{gathered}`,
        ],
        { display: true },
      );

      drawTissot(tissotLinear, 'linear', s);
      drawTissot(tissotAiry, 'airy', s);
      summary.say(
        `Balance radius ${degrees(s.balance)}, edge of the map ${degrees(s.thetaMax)}${s.perturb[0] ? `, perturbation ${spoken(s.perturb[0], 3)} with n ${s.perturb[1]}` : ''}: misrepresentation ${value.toPrecision(4)}.`,
      );
    },
    destroy() {
      summary.destroy();
      mapPlots.dispose();
      comparison.dispose();
      for (const p of [hPlot, iPlot]) p.dispose();
      root.remove();
    },
  };
}

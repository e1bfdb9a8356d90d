/**
 * Airy's map against the others (§4, Fig 22, Eq 22–26): r(θ) beside linear perspective and the
 * equidistant map, the misrepresentation density Q sin θ, and the two local errors ε_A and ε_D,
 * each for Eq 26 and, when a balance radius is set, for Airy's general form.
 */
import type { AzimuthalProjection } from '../../core';
import {
  airyErrors,
  airyInverse,
  airyRadius,
  azimuthalScaleErrors,
  projectionLimit,
} from '../../core';
import type { LabState } from '../../state';
import { selectField } from '../controls';
import { MAP_WORDS } from '../mapNames';
import { LinePlot, sample } from '../../render/plot';
import { textNumber } from '../../render/tex';
import { h } from '../panel';
import { DEG } from '../../core/units';

export const AIRY_COLOURS = {
  airy: '#2f6fd6',
  general: '#1e8449',
  tan: '#d1432f',
  equi: '#8a8a8a',
  h: '#9c1a8a',
  other: '#b8860b',
};

/** The maps the plots can show beside Airy's (note 12). */
type Beside = 'none' | Exclude<AzimuthalProjection, 'airy'>;
const BESIDE: readonly Beside[] = [
  'none',
  'equidistant',
  'equal-area',
  'stereographic',
  'orthographic',
  'linear',
];
const C = AIRY_COLOURS;

export interface MapPlots {
  readonly element: HTMLElement;
  draw(s: LabState): void;
  dispose(): void;
}

export function createMapPlots(): MapPlots {
  let beside: Beside = 'none';
  let lastState: LabState | null = null;
  const besideControl = selectField<Beside>({
    label: 'Beside Airy on the Q sin θ and error plots',
    name: 'plots-beside',
    options: BESIDE.map((b) => [b, b === 'none' ? 'no other map' : MAP_WORDS[b].name] as const),
    get: () => beside,
    set: (b) => {
      beside = b;
      if (lastState) draw(lastState);
    },
  });
  const radiusPlot = new LinePlot({
    title:
      'r(θ): Airy (Eq 26) against linear perspective (tan θ) and the equidistant map (θ) — Fig 22, left',
    xLabel: 'θ (radians)',
    yLabel: 'r',
    xDomain: [0, 2.7],
    yDomain: [0, 4],
  });
  const qPlot = new LinePlot({
    title: 'Q(θ)·sin θ, the misrepresentation density (Eq 23, 24) — Fig 22, right',
    xLabel: 'θ (radians)',
    yLabel: 'Q sin θ',
    xDomain: [0, 2.4],
    yDomain: [0, 3],
  });
  const errorPlot = new LinePlot({
    title: 'The two local errors (Eq 22): area ε_A and shape ε_D',
    xLabel: 'θ (radians)',
    yLabel: 'error',
    xDomain: [0, 2.4],
    yDomain: [-0.6, 1.2],
  });
  /** The other map's ε_A, ε_D or Q sin θ, inside its edge (NaN beyond: no curve). */
  const otherCurve = (key: 'area' | 'shape' | 'q', tm: number): [number, number][] => {
    if (beside === 'none') return [];
    const edge = projectionLimit(beside).angle;
    return sample(
      (t) => {
        if (t <= 0) return 0;
        if (t >= edge - 1e-3) return NaN;
        const [ra, az] = azimuthalScaleErrors(beside as AzimuthalProjection, t);
        const v =
          key === 'area' ? ra + az : key === 'shape' ? ra - az : (ra * ra + az * az) * Math.sin(t);
        return Number.isFinite(v) ? v : NaN;
      },
      0,
      Math.min(2.4, tm),
    );
  };
  const draw = (s: LabState): void => {
    lastState = s;
    besideControl.update();
    const beta = s.balance * DEG;
    const tm = s.thetaMax * DEG;
    radiusPlot.draw(
      [
        { name: 'Airy, Eq 26', color: C.airy, points: sample((t) => airyRadius(t), 0, 2.7) },
        ...(s.balance > 0
          ? [
              {
                name: `Airy, β = ${textNumber(s.balance, 1)}°`,
                color: C.general,
                points: sample((t) => airyRadius(t, beta), 0, 2.7),
              },
            ]
          : []),
        {
          name: 'linear: tan θ',
          color: C.tan,
          dash: '6 4',
          points: sample((t) => (t < Math.PI / 2 - 0.02 ? Math.tan(t) : NaN), 0, 2.7),
        },
        { name: 'equidistant: θ', color: C.equi, dash: '2 4', points: sample((t) => t, 0, 2.7) },
      ],
      [
        { x: 1, y: airyRadius(1), label: `r(1) = ${airyRadius(1).toFixed(4)}`, color: C.airy },
        {
          x: airyInverse(1),
          y: 1,
          label: `r = 1 at θ = ${airyInverse(1).toFixed(4)}`,
          color: C.airy,
          below: true,
        },
      ],
    );
    const qs = (b: number) =>
      sample((t) => (t <= 0 ? 0 : airyErrors(t, b).q * Math.sin(t)), 0, Math.min(2.4, tm));
    qPlot.setDomains(
      [0, Math.max(0.2, Math.min(2.4, tm))],
      [0, Math.max(0.01, Math.max(...qs(0).map((p) => p[1])) * 1.1)],
    );
    qPlot.draw([
      { name: 'Eq 26', color: C.airy, points: qs(0) },
      ...(beside !== 'none'
        ? [
            {
              name: MAP_WORDS[beside].name,
              color: C.other,
              dash: '3 3',
              points: otherCurve('q', tm),
            },
          ]
        : []),
      ...(s.balance > 0
        ? [{ name: `β = ${textNumber(s.balance, 1)}°`, color: C.general, points: qs(beta) }]
        : []),
    ]);
    const errs = (b: number, key: 'area' | 'shape') =>
      sample((t) => (t <= 0 ? 0 : airyErrors(t, b)[key]), 0, Math.min(2.4, tm));
    errorPlot.setDomains([0, Math.max(0.2, Math.min(2.4, tm))], [-0.6, 1.2]);
    errorPlot.draw([
      { name: 'ε_A (area), Eq 26', color: C.airy, points: errs(0, 'area') },
      { name: 'ε_D (shape), Eq 26', color: C.airy, dash: '6 4', points: errs(0, 'shape') },
      ...(beside !== 'none'
        ? [
            {
              name: `ε_A, ${MAP_WORDS[beside].name}`,
              color: C.other,
              points: otherCurve('area', tm),
            },
            {
              name: `ε_D, ${MAP_WORDS[beside].name}`,
              color: C.other,
              dash: '6 4',
              points: otherCurve('shape', tm),
            },
          ]
        : []),
      ...(s.balance > 0
        ? [
            {
              name: `ε_A, β = ${textNumber(s.balance, 1)}°`,
              color: C.general,
              points: errs(beta, 'area'),
            },
            {
              name: `ε_D, β = ${textNumber(s.balance, 1)}°`,
              color: C.general,
              dash: '6 4',
              points: errs(beta, 'shape'),
            },
          ]
        : []),
    ]);
  };
  return {
    element: h(
      'div',
      { class: 'map-plots' },
      besideControl.element,
      h('div', { class: 'plots' }, radiusPlot.element, qPlot.element, errorPlot.element),
    ),
    draw,
    dispose() {
      for (const p of [radiusPlot, qPlot, errorPlot]) p.dispose();
    },
  };
}

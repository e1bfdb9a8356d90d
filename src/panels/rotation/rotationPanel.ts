/**
 * The `rotation` panel (§3): the letter t turned by Euler angles, by axis and angle, or by
 * quaternion, with every representation and matrix in agreement.
 */
import type { EulerFrame, EulerOrder } from '../../core';
import type { LabState, Mode } from '../../state';
import { PRESETS } from '../../state';
import type { Control } from '../controls';
import { numberField, segmented, orderAndFrame, attempt } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { h, liveSummary, setText } from '../panel';
import { rotationWords, sentence } from '../words';
import { createReadouts } from './readouts';
import { createRotationView } from './rotationView';
import { createFigures } from './figures';

const AXIS_NAME: Record<string, string> = { X: 'x', Y: 'y', Z: 'z' };
const BODY_NAME: Record<string, string> = { X: 'u', Y: 'v', Z: 'w' };
const ORDINAL = ['1st', '2nd', '3rd'];

/** "1st: about z", or for intrinsic rotations "2nd: about v (moved)". */
export function eulerLabel(order: EulerOrder, frame: EulerFrame, i: number): string {
  const axis = order[i]!;
  if (frame === 'extrinsic') return `${ORDINAL[i]}: about ${AXIS_NAME[axis]}`;
  return `${ORDINAL[i]}: about ${BODY_NAME[axis]}${i === 0 ? ` (= ${AXIS_NAME[axis]})` : ' (moved)'}`;
}

const ROTATION_PRESETS = ['eq9', 'fig16', 'fig20', 'eq11', 'eq12', 'app2'] as const;

export function createRotationPanel({ store, container, report }: PanelContext): Panel {
  let digits = 3;
  const set = (input: Parameters<typeof store.setState>[0]) => store.setState(input);
  const st = (): LabState => store.state;

  const modeControl = segmented<Mode>({
    label: 'Representation being edited',
    name: 'mode',
    options: [
      ['euler', 'Euler angles'],
      ['axis', 'Axis & angle'],
      ['quat', 'Quaternion'],
    ],
    get: () => st().mode,
    set: (mode) => set({ mode }),
    report,
  });
  const [orderControl, frameControl] = orderAndFrame(store, report);

  /** The tuple `v` with component i replaced, as text: the state schema parses and names errors. */
  const replaceAt = (v: readonly number[], i: number, x: number | string): string =>
    v.map((c, k) => (k === i ? String(x) : String(c))).join(',');

  const angleFields = [0, 1, 2].map((i) =>
    numberField({
      label: eulerLabel(st().order, st().frame, i),
      name: `angles-${i}`,
      get: () => st().angles[i]!,
      set: (x) => set({ angles: replaceAt(st().angles, i, x) }),
      slider: { min: -180, max: 180, step: 0.5 },
      unit: '°',
    }),
  );
  const axisFields = ['x', 'y', 'z'].map((c, i) =>
    numberField({
      label: `axis ${c}`,
      name: `axis-${i}`,
      get: () => st().axis[i]!,
      set: (x) => set({ axis: replaceAt(st().axis, i, x), angle: st().angle }),
    }),
  );
  const angleField = numberField({
    label: 'angle ψ',
    name: 'angle',
    get: () => st().angle,
    set: (x) => set({ angle: x, axis: st().axis }),
    slider: { min: -180, max: 360, step: 0.5 },
    unit: '°',
  });
  const quatFields = ['w', 'x', 'y', 'z'].map((c, i) =>
    numberField({
      label: c,
      name: `quat-${i}`,
      get: () => st().quat[i]!,
      set: (x) => set({ quat: replaceAt(st().quat, i, x) }),
    }),
  );
  const quatNorm = h('output', { class: 'norm', 'data-readout': 'quat-norm' });

  const precision = h('select', { 'aria-label': 'Decimals shown', 'data-field': 'digits' });
  for (const d of [2, 3, 4, 5, 6])
    precision.append(h('option', { value: String(d) }, `${d} decimals`));
  precision.value = String(digits);
  precision.addEventListener('change', () => {
    digits = Number(precision.value);
    panel.update();
  });

  const presetSelect = h('select', {
    'aria-label': 'The article’s examples',
    'data-field': 'preset',
  });
  presetSelect.append(h('option', { value: '' }, 'The article’s examples…'));
  for (const name of ROTATION_PRESETS)
    presetSelect.append(h('option', { value: name }, PRESETS[name]!.title));
  presetSelect.addEventListener('change', () => {
    const name = presetSelect.value;
    if (name && attempt(() => set({ preset: name }), report) && FIGURE_OF[name])
      figures.show(FIGURE_OF[name]);
    presetSelect.value = '';
  });

  const eulerBox = h(
    'fieldset',
    { class: 'rep', 'data-rep': 'euler' },
    h('legend', {}, 'Euler angles (§3.2)'),
    orderControl.element,
    frameControl.element,
    ...angleFields.map((f) => f.element),
  );
  const axisBox = h(
    'fieldset',
    { class: 'rep', 'data-rep': 'axis' },
    h('legend', {}, 'Axis and angle (§3.3)'),
    h('div', { class: 'row3' }, ...axisFields.map((f) => f.element)),
    angleField.element,
    h(
      'p',
      { class: 'erratum' },
      'Any angle may be typed; the matrix keeps the turn in [0°, 180°] about ±u. §3.3 prints the range of a turn as “π < θ < π”; it means −π < θ ≤ π (note 9).',
    ),
  );
  const quatBox = h(
    'fieldset',
    { class: 'rep', 'data-rep': 'quat' },
    h('legend', {}, 'Quaternion (w, x, y, z) (§3.4)'),
    h('div', { class: 'row4' }, ...quatFields.map((f) => f.element)),
    h('p', { class: 'hint' }, '|q| = ', quatNorm, ' — normalised when applied.'),
  );

  const readouts = createReadouts();
  const view3d = createRotationView(store, report);
  const figures = createFigures(store, report);
  const FIGURE_OF: Record<string, 'fig16' | 'fig20' | 'sudoku'> = {
    fig16: 'fig16',
    fig20: 'fig20',
    eq11: 'sudoku',
    eq12: 'sudoku',
  };
  const controls: Control[] = [
    modeControl,
    orderControl,
    frameControl,
    ...angleFields,
    ...axisFields,
    angleField,
    ...quatFields,
  ];

  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel rotation-panel' },
    summary.element,
    h(
      'header',
      { class: 'panel-head' },
      h('h2', {}, 'Rotating the t (§3)'),
      presetSelect,
      precision,
    ),
    h(
      'div',
      { class: 'rotation-main' },
      view3d.element,
      h('div', { class: 'controls' }, modeControl.element, eulerBox, axisBox, quatBox),
    ),
    readouts.element,
    figures.element,
  );
  container.append(root);

  const panel: Panel = {
    update() {
      const s = st();
      for (const c of controls) c.update();
      angleFields.forEach((f, i) => {
        const label = f.element.querySelector('label');
        if (label) setText(label, eulerLabel(s.order, s.frame, i));
      });
      for (const box of [eulerBox, axisBox, quatBox])
        box.classList.toggle('editing', box.dataset.rep === s.mode);
      setText(quatNorm, Math.hypot(...s.quat).toFixed(digits));
      readouts.update(s, store.derived, digits);
      // Worded only when they are read, once the state is still.
      let said: string | undefined;
      const words = (): string => (said ??= rotationWords(store.derived));
      view3d.view.describe(words);
      summary.say(() => sentence(words()));
      view3d.update();
      figures.update();
    },
    destroy() {
      summary.destroy();
      figures.destroy();
      view3d.destroy();
      root.remove();
    },
  };
  return panel;
}

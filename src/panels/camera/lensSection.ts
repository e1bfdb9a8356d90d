/**
 * The camera panel's lens (§1's barrel and pincushion distortion, embed-api.md `lens`): none,
 * fitted from lines of three or more points by the plumb-line method, or a k₁ typed or slid;
 * the k₁ in use with its standard deviation, how straight the edges come out, and a switch
 * for drawing the lines as the lens corrects them.
 */
import type { CameraDerived, LabStore, LensSetting } from '../../state';
import { textNumber, textSpread } from '../../render/tex';
import { checkField, numberField, segmented } from '../controls';
import { h } from '../panel';

type LensMode = 'none' | 'fit' | 'given';

export interface LensSection {
  readonly element: HTMLElement;
  update(c: CameraDerived): void;
}

export function createLensSection(
  store: LabStore,
  report: (m: string | null) => void,
  showCorrected: (on: boolean) => void,
): LensSection {
  const setting = (): LensSetting => store.state.lens;
  const mode = (): LensMode => {
    const s = setting();
    return typeof s === 'number' ? 'given' : s;
  };
  const modeControl = segmented<LensMode>({
    label: 'The lens',
    name: 'lens',
    options: [
      ['none', 'none (a pinhole)'],
      ['fit', 'fitted from the lines'],
      ['given', 'k₁ as given'],
    ],
    get: mode,
    set: (m) => {
      // "As given" starts from the k₁ in use (a fitted one, say), so nothing jumps.
      store.setState({
        lens: m === 'given' ? Number(store.derived.camera.lens.k1.toPrecision(6)) : m,
      });
    },
    report,
  });
  const k1Field = numberField({
    label: 'k₁',
    name: 'lens-k1',
    get: () => store.derived.camera.lens.k1,
    set: (x) => void store.setState({ lens: typeof x === 'number' ? x : x.trim() }),
    format: (x) => textNumber(x, 4),
    slider: { min: -0.5, max: 0.5, step: 0.001 },
  });
  const { element: correctedField, input: correctedBox } = checkField({
    label: 'Also draw the lines as the lens corrects them (dashed)',
    name: 'lens-corrected',
    checked: true,
  });
  correctedBox.addEventListener('change', () => showCorrected(correctedBox.checked));
  const readout = h('p', { class: 'readout-text', 'data-readout': 'camera-lens' });
  const problem = h('p', {
    class: 'readout-text camera-problem',
    'data-readout': 'camera-lens-problem',
  });

  const element = h(
    'section',
    { class: 'readout' },
    h('h3', {}, 'The lens: barrel and pincushion (§1)'),
    h(
      'p',
      { class: 'readout-text' },
      'A real lens bends straight edges: a point a pinhole would put at distance ρ from the principal point shows at ρ(1 + k₁ρ²), pulled in by a barrel lens (k₁ < 0), pushed out by a pincushion (k₁ > 0). Put three or more points along a straight edge (click along it) and the fit finds the k₁ that makes every traced edge straight again; the vanishing points are found from the corrected lines.',
    ),
    modeControl.element,
    k1Field.element,
    correctedField,
    readout,
    problem,
  );

  return {
    element,
    update(c) {
      modeControl.update();
      k1Field.update();
      const l = c.lens;
      const kind = l.k1 < 0 ? 'barrel' : l.k1 > 0 ? 'pincushion' : 'no distortion';
      const sigma =
        l.sigma === null
          ? ''
          : Number.isFinite(l.sigma)
            ? ` ± ${textSpread(l.sigma)}`
            : ' (not determined)';
      readout.textContent = `${l.fitted ? 'Fitted' : 'In use'}: k₁ = ${textNumber(l.k1, 4)}${sigma} (${kind})${
        l.rms === null
          ? '. No line has three points yet, so nothing shows how straight the edges are.'
          : `; the ${l.fitted || l.k1 !== 0 ? 'corrected ' : ''}points lie ${textSpread(l.rms)} from their lines (root mean square, picture units).`
      }`;
      problem.textContent = l.problem ?? '';
      problem.hidden = !l.problem;
      correctedField.hidden = l.k1 === 0;
    },
  };
}

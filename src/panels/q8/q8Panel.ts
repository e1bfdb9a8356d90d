/**
 * The `q8` panel (Appendix 3, and the bridge to §3.4): the quaternion group ±1, ±i, ±j, ±k built
 * from A = i and B = j — its Cayley table, the defining relations checked live, each element's
 * 2×2 complex matrix and its permutation of 8 points, its order and inverse — and each unit
 * quaternion as the turn of the t that it performs, q and −q alike (the double cover). A general
 * quaternion a + bi + cj + dk (the group's `quat`) is shown as the weighted sum of the four
 * matrices, with its norm, conjugate and inverse.
 */
import type { Q8Element } from '../../core';
import { Q8_ELEMENTS, q8Matrix, q8Permutation, q8Quat } from '../../core';
import type { LabState } from '../../state';
import { renderMath } from '../../render/katex';
import { textNumber } from '../../render/tex';
import { numberField } from '../controls';
import type { Control } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary } from '../panel';
import { rotationWords } from '../words';
import { createRotationView } from '../rotation/rotationView';
import { article, createCayleyTable, unit } from './cayleyTable';
import { generalTex, productTex, relationsTex, texComplexMatrix } from './groupTex';
import { createPermutationDiagram } from './permutationDiagram';
import { rangeMessage } from '../../state';

/** q and −q: the same turn (§3.4). */
const COVER: readonly (readonly [Q8Element, Q8Element, string])[] = [
  ['1', '-1', 'no turn (0° or 360°)'],
  ['i', '-i', '180° about x'],
  ['j', '-j', '180° about y'],
  ['k', '-k', '180° about z'],
];

export function createQ8Panel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  const digits = 3;

  /** Selecting an element turns the t by it (and any rotation panel of the group). */
  const select = (x: Q8Element, y: Q8Element = st().times): void => {
    try {
      store.setState({ element: x, times: y, quat: [...q8Quat(x)] });
      report(null);
    } catch (e) {
      report(rangeMessage(e));
    }
  };

  const picker = h('div', { class: 'segmented', role: 'group', 'aria-label': 'Element' });
  const pickButtons = Q8_ELEMENTS.map((x) => {
    const b = h(
      'button',
      { type: 'button', 'data-element': x, 'aria-pressed': 'false' },
      unit(x),
      h('small', {}, ` = ${article(x)}`),
    );
    b.addEventListener('click', () => select(x));
    picker.append(b);
    return b;
  });
  const table = createCayleyTable((x, y) => select(x, y));
  const view = createRotationView(store, report);
  const diagram = createPermutationDiagram();

  const product = h('div', { class: 'math', 'data-readout': 'q8-product' });
  const relations = h('div', { class: 'math', 'data-readout': 'q8-relations' });
  const matrix = h('div', { class: 'math', 'data-readout': 'q8-matrix' });
  const facts = h('p', { class: 'readout-text', 'data-readout': 'q8-facts' });
  const turn = h('p', { class: 'readout-text', 'data-readout': 'q8-turn' });
  const cover = h('table', { class: 'cover', 'data-readout': 'q8-cover' });
  cover.append(
    h('caption', {}, 'The double cover: eight elements, four turns'),
    h(
      'tr',
      {},
      h('th', { scope: 'col' }, 'q'),
      h('th', { scope: 'col' }, '−q'),
      h('th', { scope: 'col' }, 'the turn of the t'),
    ),
  );
  const coverRows = COVER.map(([p, m, what]) => {
    const row = h('tr', {}, h('td', {}, unit(p)), h('td', {}, unit(m)), h('td', {}, what));
    cover.append(row);
    return { row, members: [p, m] };
  });

  const quatFields: Control[] = ['a', 'b', 'c', 'd'].map((c, i) =>
    numberField({
      label: c,
      name: `q8-quat-${i}`,
      get: () => st().quat[i]!,
      set: (x) =>
        store.setState({
          quat: st()
            .quat.map((v, k) => (k === i ? String(x) : String(v)))
            .join(','),
        }),
    }),
  );
  const sum = h('div', { class: 'math', 'data-readout': 'q8-sum' });
  const algebra = h('div', { class: 'math', 'data-readout': 'q8-algebra' });

  const section = (title: string, ...children: (Node | string)[]) =>
    h('section', { class: 'readout' }, h('h3', {}, title), ...children);

  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel q8-panel' },
    summary.element,
    h('header', { class: 'panel-head' }, h('h2', {}, 'The quaternion group (Appendix 3)')),
    h(
      'p',
      { class: 'lead' },
      'Two generators A = i and B = j make eight elements ±1, ±i, ±j, ±k (k = AB). Choose one: its matrix, its permutation of 8 points and the turn it gives the t appear below. Choose a cell of the table to see a product in both orders.',
    ),
    picker,
    h(
      'div',
      { class: 'rotation-main' },
      h('figure', { class: 'q8-view' }, view.element, h('figcaption', { class: 'hint' }, turn)),
      h('div', {}, table.element),
    ),
    section('The product, in both orders (Hamilton’s rules, note 3)', product),
    section('The relations ⟨A⁴ = B⁴ = I, A² = B², BA = A³B⟩, checked now', relations),
    section(
      'The selected element',
      h('div', { class: 'q8-element' }, h('div', {}, matrix, facts), diagram.element),
      h(
        'p',
        { class: 'erratum' },
        'Its one element of order 2 is A² = −1 (the article writes “a²”). The square of a pure unit quaternion (0, u) is (−1, 0), that is −1, like i² = j² = k² = −1; Appendix 3 prints “≡ 1”, and what it calls a unit quaternion there is a pure one: in §3.4 a unit quaternion is any with |q| = 1 (note 11).',
      ),
    ),
    section('q and −q: the same turn (§3.4)', cover),
    section(
      'A general quaternion: a weighted sum of the four matrices',
      h('div', { class: 'row4' }, ...quatFields.map((f) => f.element)),
      sum,
      algebra,
      h(
        'p',
        { class: 'erratum' },
        'The inverse is q*/|q|², since q q* = |q|²; Appendix 3 prints q*/|q|, which agrees only when |q| = 1 (note 10).',
      ),
    ),
  );
  container.append(root);
  renderMath(relations, relationsTex(), { display: true });

  const mine = changeGate(store, ['group', 'turn']);
  return {
    update() {
      view.update();
      if (!mine()) return;
      const s = st();
      const d = store.derived.q8;
      for (const b of pickButtons)
        b.setAttribute('aria-pressed', String(b.dataset.element === s.element));
      table.show(s.element, s.times);
      renderMath(product, productTex(s.element, s.times), { display: true });
      renderMath(
        matrix,
        `${article(s.element).replace('²', '^2').replace('³', '^3')} = ${texComplexMatrix(q8Matrix(s.element))}`,
        { display: true },
      );
      facts.textContent = `${unit(s.element)} = ${article(s.element)}: order ${d.order}, inverse ${unit(d.inverse)} = ${article(d.inverse)}, permutation ${d.permutation}.`;
      diagram.show(q8Permutation(s.element), `${unit(s.element)} (${article(s.element)})`);
      const r = d.rotation;
      const words = `${unit(s.element)} times ${unit(s.times)} is ${unit(d.product)}; ${unit(s.element)} has order ${d.order}`;
      view.view.describe(() => rotationWords(store.derived));
      summary.say(`${words.replace(/−/g, 'minus ')}.`);
      turn.textContent =
        s.element === '1' || s.element === '-1'
          ? `${unit(s.element)} turns the t by ${textNumber(r.angle, 0)}°: not at all.`
          : `${unit(s.element)} turns the t by ${textNumber(r.angle, 0)}° about (${r.axis.map((x) => textNumber(x, 0)).join(', ')}); ${unit(q8Neg(s.element))} gives the same turn.`;
      for (const { row, members } of coverRows)
        row.classList.toggle('hot', members.includes(s.element));
      quatFields.forEach((f) => f.update());
      const g = generalTex(s.quat, digits);
      renderMath(sum, g.sum, { display: true });
      renderMath(algebra, g.algebra, { display: true });
    },
    destroy() {
      summary.destroy();
      view.destroy();
      root.remove();
    },
  };
}

function q8Neg(x: Q8Element): Q8Element {
  return (x.startsWith('-') ? x.slice(1) : `-${x}`) as Q8Element;
}

/**
 * The `compose` panel (§3.3, Fig 18–19, Appendix 2): a turn about P, then a turn about Q, make one
 * turn about R. The composite comes from Eq 14 and Eq 17 and is checked against the quaternion
 * product; the spherical triangle PQR shows the half angles.
 */
import type { Vec3 } from '../../core';
import { cross, dot } from '../../core';
import { createComposeScene } from '../../render/composeScene';
import { composition } from './composition';
import { renderMath } from '../../render/katex';
import { texDegrees, texNumber, texTuple } from '../../render/tex';
import { View3D } from '../../render/view3d';
import { attempt, numberField } from '../controls';
import { dragPoles } from './poleDrag';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary } from '../panel';
import { degrees, sentence, triple } from '../words';
import { DEG } from '../../core/units';
import { VIEW_CAMERAS } from '../viewCameras';

export function createComposePanel({ store, container, report }: PanelContext): Panel {
  const view = new View3D({
    label: 'The unit sphere with the poles P, Q, R, S and the triangle PQR',
    keys: 'Drag P or Q to move it over the sphere. Arrow keys move the pole P over the sphere: up and down change its polar angle, left and right its azimuth, by 5 degrees. Alt + arrow keys move Q the same way. Shift + arrow keys orbit the view.',
    cameraPosition: VIEW_CAMERAS.compose.position,
    fov: VIEW_CAMERAS.compose.fov,
  });
  /** The pole moved last, from the keyboard: said first in the summary. */
  let lastPole: 'p' | 'q' | null = null;
  view.canvas.addEventListener('keydown', (e) => {
    const d = (
      { ArrowLeft: [0, -5], ArrowRight: [0, 5], ArrowUp: [-5, 0], ArrowDown: [5, 0] } as Record<
        string,
        [number, number]
      >
    )[e.key];
    if (!d) return;
    e.preventDefault();
    if (e.shiftKey) {
      view.orbit((-d[1] * Math.PI) / 180, (d[0] * Math.PI) / 180);
      return;
    }
    const key = e.altKey ? 'q' : 'p';
    lastPole = key;
    const [theta, phi, angle] = store.state[key];
    const t = Math.max(0, Math.min(180, theta + d[0]));
    attempt(() => store.setState({ [key]: [t, phi + d[1], angle] }), report);
  });
  const scene = createComposeScene(view);
  const stopPoles = dragPoles(view, store, report, (pole) => (lastPole = pole));
  const digits = 4;

  const turnFields = (key: 'p' | 'q', names: [string, string, string]) =>
    [0, 1, 2].map((i) =>
      numberField({
        label: names[i]!,
        name: `${key}-${i}`,
        get: () => store.state[key][i]!,
        set: (x) =>
          store.setState({
            [key]: store.state[key].map((c, k) => (k === i ? String(x) : String(c))).join(','),
          }),
        slider: i === 0 ? { min: 0, max: 180, step: 0.5 } : { min: -180, max: 360, step: 0.5 },
        unit: '°',
      }),
    );
  const pFields = turnFields('p', ['P: polar θ', 'P: azimuth φ', 'turn α']);
  const qFields = turnFields('q', ['Q: polar θ', 'Q: azimuth φ', 'turn β']);

  const vectors = h('div', { class: 'math', 'data-readout': 'compose-vectors' });
  const cosine = h('div', { class: 'math', 'data-readout': 'compose-eq14' });
  const rodrigues = h('div', { class: 'math', 'data-readout': 'compose-eq17' });
  const check = h('div', { class: 'math', 'data-readout': 'compose-check' });
  const triangle = h('div', { class: 'math', 'data-readout': 'compose-triangle' });
  const apply = h(
    'button',
    { type: 'button', 'data-action': 'apply-composite' },
    'Turn the t by R (one turn)',
  );
  apply.addEventListener('click', () => {
    const c = composition(store.state.p, store.state.q);
    attempt(() => store.setState({ axis: c.r, angle: c.gamma / DEG }), report);
  });
  const preset = h('button', { type: 'button', 'data-action': 'app2' }, 'Appendix 2’s example');
  preset.addEventListener('click', () => attempt(() => store.setState({ preset: 'app2' }), report));

  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel compose-panel' },
    summary.element,
    h(
      'header',
      { class: 'panel-head' },
      h('h2', {}, 'Two turns make one: Rodrigues’ construction (§3.3, Fig 18)'),
      preset,
    ),
    h(
      'div',
      { class: 'rotation-main' },
      h(
        'div',
        {},
        view.element,
        h(
          'p',
          { class: 'hint' },
          'First a turn α about P, then β about Q: together one turn γ about R. The turn about P carries R to S, the turn about Q carries S back.',
        ),
      ),
      h(
        'div',
        { class: 'controls' },
        h(
          'fieldset',
          { class: 'rep editing' },
          h('legend', {}, 'First: about P'),
          ...pFields.map((f) => f.element),
        ),
        h(
          'fieldset',
          { class: 'rep editing' },
          h('legend', {}, 'Then: about Q'),
          ...qFields.map((f) => f.element),
        ),
        h('div', { class: 'buttons' }, apply),
      ),
    ),
    h(
      'div',
      { class: 'readouts' },
      h('section', { class: 'readout' }, h('h3', {}, 'The poles (Appendix 2, Fig 24)'), vectors),
      h('section', { class: 'readout' }, h('h3', {}, 'The angle of the composite (Eq 14)'), cosine),
      h(
        'section',
        { class: 'readout' },
        h('h3', {}, 'Its axis (Eq 17, Rodrigues)'),
        rodrigues,
        h(
          'p',
          { class: 'erratum' },
          'For "first about p, then about q" the cross term is q × p (Eq 17, Eq 20a); Eq 16b prints p × q. Appendix 2’s final r = (0.5806, 0.4882, 0.6516) and R = 83.3° are those of +140° about p, then +70° about q; its "P = −70°" and "R = (π − γ)/2" (it should be π − γ/2) are slips (note 5).',
        ),
      ),
      h(
        'section',
        { class: 'readout' },
        h('h3', {}, 'Checked against the quaternion product (Eq 20b)'),
        check,
      ),
      h(
        'section',
        { class: 'readout' },
        h('h3', {}, 'The spherical triangle PQR (Fig 18, 19)'),
        triangle,
      ),
    ),
  );
  container.append(root);
  const fields = [...pFields, ...qFields];

  const mine = changeGate(store, ['compose']);
  return {
    update() {
      if (!mine()) return;
      fields.forEach((f) => f.update());
      const c = composition(store.state.p, store.state.q);
      scene.update({ p: c.p, q: c.q, r: c.r, s: c.s });
      const pole = (k: 'p' | 'q') => {
        const [theta, phi, angle] = store.state[k];
        return `${k.toUpperCase()} at polar ${degrees(theta)}, azimuth ${degrees(phi)}, turn ${degrees(angle)}`;
      };
      const together = `together one turn of ${degrees((c.gamma * 180) / Math.PI)} about R, ${triple(c.r)}`;
      view.describe(`${pole('p')}; ${pole('q')}; ${together}`);
      const first = lastPole ? pole(lastPole) : `${pole('p')}; ${pole('q')}`;
      summary.say(`${first}. ${sentence(together)}.`);
      view.requestDraw();
      const n = (x: number) => texNumber(x, digits);
      const v = (x: Vec3) => texTuple(x, digits);
      const lines = (parts: readonly string[], sep = ',\\quad '): string[] => [
        parts.join(sep),
        `\\begin{gathered} ${parts.join(' \\\\ ')} \\end{gathered}`,
      ];
      renderMath(
        vectors,
        lines([
          `\\mathbf{p} = ${v(c.p)}`,
          `\\mathbf{q} = ${v(c.q)}`,
          `\\mathbf{p}\\times\\mathbf{q} = ${v(cross(c.p, c.q))}`,
          `\\mathbf{p}\\cdot\\mathbf{q} = ${n(dot(c.p, c.q))}`,
        ]),
        { display: true },
      );
      const cosLhs = `\\cos\\tfrac{\\gamma}{2}`;
      const cosRhs = `\\cos\\tfrac{\\alpha}{2}\\cos\\tfrac{\\beta}{2} - \\sin\\tfrac{\\alpha}{2}\\sin\\tfrac{\\beta}{2}\\,\\mathbf{p}\\cdot\\mathbf{q}`;
      const gammaTex = `\\gamma = ${texDegrees(c.gamma / DEG, 2)}`;
      renderMath(
        cosine,
        [
          `${cosLhs} = ${cosRhs} = ${n(Math.cos(c.gamma / 2))} \\Rightarrow ${gammaTex}`,
          `\\begin{aligned} ${cosLhs} &= ${cosRhs} \\\\ &= ${n(Math.cos(c.gamma / 2))} \\\\ \\Rightarrow ${gammaTex.replace('=', '&=')} \\end{aligned}`,
          `\\begin{aligned} ${cosLhs} &= \\cos\\tfrac{\\alpha}{2}\\cos\\tfrac{\\beta}{2} \\\\ &\\quad - \\sin\\tfrac{\\alpha}{2}\\sin\\tfrac{\\beta}{2}\\,\\mathbf{p}\\cdot\\mathbf{q} \\\\ &= ${n(Math.cos(c.gamma / 2))} \\\\ \\Rightarrow ${gammaTex.replace('=', '&=')} \\end{aligned}`,
        ],
        { display: true },
      );
      const terms = [
        `\\cos\\tfrac{\\beta}{2}\\sin\\tfrac{\\alpha}{2}\\,\\mathbf{p}`,
        `\\cos\\tfrac{\\alpha}{2}\\sin\\tfrac{\\beta}{2}\\,\\mathbf{q}`,
        `\\sin\\tfrac{\\beta}{2}\\sin\\tfrac{\\alpha}{2}\\,(\\mathbf{q}\\times\\mathbf{p})`,
      ];
      const sinLhs = `\\sin\\tfrac{\\gamma}{2}\\,\\mathbf{r}`;
      renderMath(
        rodrigues,
        [
          `${sinLhs} = ${terms.join(' + ')} \\Rightarrow \\mathbf{r} = ${v(c.r)}`,
          `\\begin{aligned} ${sinLhs} &= ${terms.join(' + ')} \\\\ \\Rightarrow \\mathbf{r} &= ${v(c.r)} \\end{aligned}`,
          `\\begin{aligned} ${sinLhs} &= ${terms.join(' \\\\ &\\quad + ')} \\\\ \\Rightarrow \\mathbf{r} &= ${v(c.r)} \\end{aligned}`,
        ],
        { display: true },
      );
      const agree = Math.abs(Math.cos(c.viaQuat.angle / 2) - Math.cos(c.gamma / 2)) < 1e-12;
      const mark = agree ? '\\checkmark' : '\\times';
      renderMath(
        check,
        [
          `q_Q\\,q_P \\Rightarrow \\mathbf{u} = ${v(c.viaQuat.axis)},\\ \\psi = ${texDegrees(c.viaQuat.angle / DEG, 2)}\\quad ${mark}`,
          `\\begin{gathered} q_Q\\,q_P \\Rightarrow \\mathbf{u} = ${v(c.viaQuat.axis)} \\\\ \\psi = ${texDegrees(c.viaQuat.angle / DEG, 2)}\\quad ${mark} \\end{gathered}`,
        ],
        { display: true },
      );
      renderMath(
        triangle,
        lines([
          `P\\!: \\tfrac{\\alpha}{2} = ${texDegrees(c.alpha / 2 / DEG, 2)}`,
          `Q\\!: \\tfrac{\\beta}{2} = ${texDegrees(c.beta / 2 / DEG, 2)}`,
          `R\\!: \\pi - \\tfrac{\\gamma}{2} = ${texDegrees(180 - c.gamma / 2 / DEG, 1)}`,
        ]),
        { display: true },
      );
    },
    destroy() {
      stopPoles();
      summary.destroy();
      scene.dispose();
      view.destroy();
      root.remove();
    },
  };
}

/**
 * The camera panel's readouts: each direction's lines (how many, where they meet, their
 * residual on a meter) with the lines flagged as far from the others; the recovered viewer;
 * Eq 4 (or its general form (v_x − p)·(v_z − p) = −d²) with the numbers; what stands in the
 * way; and the circle's independent d beside the vanishing points' d.
 */
import type { CameraDerived, CameraLine, SceneAxis } from '../../state';
import { OFF_CENTRE, SCENE_AXES } from '../../state';
import { renderMath } from '../../render/katex';
import { texNumber, textNumber, textSpread } from '../../render/tex';
import { h } from '../panel';

const DIR_NAMES: Readonly<Record<SceneAxis, string>> = {
  x: 'x (across)',
  y: 'y (up)',
  z: 'z (ahead)',
};

export interface CameraReadouts {
  readonly dirTable: HTMLTableElement;
  readonly lineList: HTMLOListElement;
  readonly viewerList: HTMLElement;
  readonly eq4: HTMLElement;
  readonly problem: HTMLElement;
  readonly warnings: HTMLUListElement;
  readonly circleNote: HTMLElement;
  /** `claimed`: the photo file's own horizontal field of view and focal length (EXIF), if any. */
  show(
    c: CameraDerived,
    lines: readonly CameraLine[],
    photo: boolean,
    claimed?: { readonly fov: number; readonly focal35: number } | null,
  ): void;
}

export function createCameraReadouts(): CameraReadouts {
  const dirTable = h('table', { class: 'camera-directions', 'data-readout': 'camera-directions' });
  const viewerList = h('dl', { class: 'camera-viewer', 'data-readout': 'camera-viewer' });
  const eq4 = h('div', { class: 'math', 'data-readout': 'camera-eq4' });
  const problem = h('p', {
    class: 'readout-text camera-problem',
    'data-readout': 'camera-problem',
  });
  const circleNote = h('p', { class: 'readout-text', 'data-readout': 'camera-circle' });
  const warnings = h('ul', { class: 'camera-warnings', 'data-readout': 'camera-warnings' });
  const lineList = h('ol', { class: 'camera-lines', 'data-readout': 'camera-lines' });

  const fmt = (x: number | null, digits = 4): string => (x === null ? '—' : textNumber(x, digits));

  const showDirections = (c: CameraDerived, lines: readonly CameraLine[]): void => {
    const rows = SCENE_AXES.map((a) => {
      const n = lines.filter((l) => l.dir === a).length;
      const vp = c.vanishingPoints[a];
      const where =
        c.status[a] === 'finite'
          ? `(${fmt(vp![0])}, ${fmt(vp![1])})`
          : c.status[a] === 'parallel'
            ? `at infinity, along (${fmt(c.infinity[a]![0], 3)}, ${fmt(c.infinity[a]![1], 3)})`
            : c.status[a] === 'single'
              ? 'needs a second line'
              : 'no lines';
      const rms = c.rms[a];
      const rel = rms === null ? null : rms / c.halfWidth;
      const meter = h('meter', {
        min: '0',
        max: '0.03',
        low: '0.004',
        high: '0.015',
        optimum: '0',
        value: String(Math.min(0.03, rel ?? 0)),
        'aria-label': `${a} lines’ residual`,
      });
      return h(
        'tr',
        { 'data-direction': a },
        h('th', { scope: 'row' }, h('span', { class: `swatch axis-${a}` }), DIR_NAMES[a]),
        h('td', {}, String(n)),
        h('td', {}, where),
        h(
          'td',
          {},
          rms === null ? '—' : meter,
          rms === null
            ? ''
            : ` ${textNumber(rms, 2)} (${textNumber(100 * rel!, 2)} % of the half-width)`,
        ),
      );
    });
    dirTable.replaceChildren(
      h(
        'caption',
        {},
        'Each direction’s lines: where they meet, and how far they miss (root mean square)',
      ),
      h(
        'tr',
        {},
        h('th', { scope: 'col' }, 'direction'),
        h('th', { scope: 'col' }, 'lines'),
        h('th', { scope: 'col' }, 'vanishing point (u, v)'),
        h('th', { scope: 'col' }, 'residual'),
      ),
      ...rows,
    );
    const flagged = lines.map((l, i) => ({ l, i })).filter(({ i }) => c.flagged[i]);
    lineList.replaceChildren(
      ...flagged.map(({ l, i }) =>
        h(
          'li',
          { class: 'flag', 'data-flagged': String(i) },
          `${l.dir} line ${i + 1} is ${textNumber(c.residuals[i]!, 3)} from the ${l.dir} vanishing point, far more than the others: is it on an edge of that direction?`,
        ),
      ),
    );
  };

  const showViewer = (
    c: CameraDerived,
    lines: readonly CameraLine[],
    photo: boolean,
    claimed: { readonly fov: number; readonly focal35: number } | null,
  ): void => {
    const item = (dt: string, dd: string, key: string) => [
      h('dt', {}, dt),
      h('dd', { 'data-camera-value': key }, dd),
    ];
    const spread = c.d === null ? null : c.uncertainty;
    // Lines that meet exactly (traced by the app) leave nothing to be unsure of: no ± 0.
    const exact = spread !== null && spread.d !== null && spread.d <= 1e-9 * c.d!;
    const u = exact ? null : spread;
    // One standard deviation, from the points' scatter about their lines (and a fitted k₁).
    const pm = (s: number | null | undefined, unit = ''): string =>
      s === null || s === undefined ? '' : ` ± ${textSpread(s)}${unit}`;
    const deg = (x: number | null, s?: number | null) =>
      x === null ? '—' : `${textNumber(x, 3)}°${pm(s, '°')}`;
    viewerList.replaceChildren(
      ...item('d', fmt(c.d, 5) + pm(u?.d) + (photo && c.d !== null ? ' half-widths' : ''), 'd'),
      ...item('yaw', deg(c.yaw, u?.yaw), 'yaw'),
      ...item('pitch', deg(c.pitch, u?.pitch), 'pitch'),
      ...item('roll', deg(c.roll, u?.roll), 'roll'),
      ...item('principal point', `(${fmt(c.principal[0])}, ${fmt(c.principal[1])})`, 'principal'),
      ...item('horizontal field of view', deg(c.fov, u?.fov), 'fov'),
    );
    const notes: string[] = [];
    const loose: string[] = [];
    if (c.d !== null && u && u.d !== null && u.d / c.d > 0.1)
      loose.push(
        `d is known only to ± ${textSpread((100 * u.d) / c.d)} % from these lines: longer lines, more of them, or points placed more carefully (the loupe helps) narrow it.`,
      );
    if (exact)
      notes.push('The lines meet their vanishing points exactly (as the app traced them): no ±.');
    else if (c.d !== null && u && u.d === null)
      notes.push(
        'No ± yet: these lines fix the camera exactly, with nothing left over to show how far they scatter. A third line in a direction, or a third point on a line, gives one.',
      );
    else if (c.d !== null)
      notes.push(
        '± is one standard deviation, from how far the points scatter about lines through their vanishing points' +
          (c.lens.fitted ? ' and from the fitted k₁.' : '.'),
      );
    if (claimed)
      notes.push(
        `The file says its camera’s lens is ${textNumber(claimed.focal35, 0)} mm in 35 mm terms (EXIF): a horizontal field of view of ${textNumber(claimed.fov, 1)}° for this photo${
          c.fov === null
            ? '.'
            : `; the lines give ${textNumber(c.fov, 1)}°, ${textNumber(Math.abs(c.fov - claimed.fov), 1)}° ${c.fov >= claimed.fov ? 'wider' : 'narrower'}${u?.fov ? ` (± ${textSpread(u.fov)}°)` : ''}.`
        }`,
      );
    if (c.offCentre !== null && c.d !== null)
      notes.push(
        `The principal point is assumed, not measured: were it ${textNumber(100 * OFF_CENTRE, 2)} % of the width off centre (as a phone's can be), d would move by up to ${textSpread(c.offCentre)} (${textSpread((100 * c.offCentre) / c.d)} %). Lines in all three directions measure it.`,
      );
    warnings.replaceChildren(
      ...[...c.warnings, ...loose].map((w) => h('li', { class: 'flag' }, w)),
      ...notes.map((n) => h('li', { class: 'note' }, n)),
    );
    const x = c.vanishingPoints.x;
    const z = c.vanishingPoints.z;
    if (c.d !== null && x && z) {
      const p = c.principal;
      const dotp = (x[0] - p[0]) * (z[0] - p[0]) + (x[1] - p[1]) * (z[1] - p[1]);
      const level =
        Math.abs(x[1] - p[1]) < 1e-9 && Math.abs(z[1] - p[1]) < 1e-9 && Math.abs(p[0]) < 1e-12;
      renderMath(
        eq4,
        level
          ? [
              `u_x\\,u_z = (${texNumber(x[0], 4)})(${texNumber(z[0], 4)}) = ${texNumber(x[0] * z[0], 4)} = -d^2 \\;\\Rightarrow\\; d = ${texNumber(Math.sqrt(-x[0] * z[0]), 4)}\\quad(\\text{Eq 4: } u_g = -d^2/u_b)`,
              `\\begin{aligned}u_x\\,u_z &= ${texNumber(x[0] * z[0], 4)} = -d^2\\\\ d &= ${texNumber(Math.sqrt(-x[0] * z[0]), 4)}\\end{aligned}`,
            ]
          : [
              `(\\mathbf v_x - \\mathbf p)\\cdot(\\mathbf v_z - \\mathbf p) = ${texNumber(dotp, 4)} = -d^2 \\;\\Rightarrow\\; d = ${texNumber(Math.sqrt(Math.max(0, -dotp)), 4)}`,
              `\\begin{aligned}(\\mathbf v_x - \\mathbf p)\\cdot(\\mathbf v_z - \\mathbf p) &= ${texNumber(dotp, 4)}\\\\ &= -d^2\\\\ d &= ${texNumber(Math.sqrt(Math.max(0, -dotp)), 4)}\\end{aligned}`,
            ],
        { display: true },
      );
    } else {
      eq4.replaceChildren(
        h('p', { class: 'readout-text' }, 'Eq 4 appears here once the x and z lines both meet.'),
      );
    }
    problem.textContent = c.problem ?? '';
    problem.hidden = !c.problem;
    problem.classList.toggle('camera-problem', lines.length > 0);
    const cd = c.circle;
    circleNote.textContent =
      cd.d !== null
        ? `From the circle: d = ${fmt(cd.d, 5)}${c.d !== null ? `, beside the vanishing points’ d = ${fmt(c.d, 5)} (they differ by ${textNumber(Math.abs(cd.d - c.d), 3)})` : ''}. How far the five points are from a circle seen in perspective: ${textNumber(cd.residual!, 2)}.`
        : (cd.problem ?? 'No circle points yet.');
  };

  return {
    dirTable,
    lineList,
    viewerList,
    eq4,
    problem,
    warnings,
    circleNote,
    show(c, lines, photo, claimed = null) {
      showDirections(c, lines);
      showViewer(c, lines, photo, claimed);
    },
  };
}

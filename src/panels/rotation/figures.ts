/**
 * The article's rotation figures, side by side, each computed by the core: Fig 16 (Rx90 then
 * Rz90, and the reverse), Fig 20 (the eight 120° turns about (±1, ±1, ±1)/√3, ppp … mmm), and
 * Eq 10–12 with Fig 17 (every rotation that fits three direction cosines — the "sudoku" — with
 * its Euler angles). Click a view to turn the big t to it.
 */
import type { Mat3, Quat, Vec3 } from '../../core';
import {
  axisAngleToMatrix,
  eulerToMatrix,
  matrixToEuler,
  quatFromMatrix,
  quatRotate,
  rotationsFromDirectionCosines,
} from '../../core';
import type { LabStore } from '../../state';
import { inputForRotation } from '../../state';
import { renderMath } from '../../render/katex';
import { createRotationScene } from '../../render/rotationScene';
import { texMatrix, textNumber } from '../../render/tex';
import { View3D } from '../../render/view3d';
import { attempt, numberField } from '../controls';
import { h } from '../panel';
import { DEG } from '../../core/units';

interface Tile {
  readonly title: string;
  readonly caption: string;
  readonly m: Mat3;
}

function faceName(v: Vec3): string {
  const names = ['x', 'y', 'z'];
  const i = v.map(Math.abs).indexOf(Math.max(...v.map(Math.abs)));
  return `${v[i]! < 0 ? '−' : '+'}${names[i]}`;
}

export function fig16Tiles(): Tile[] {
  const rx = eulerToMatrix([90 * DEG, 0, 0], 'XYZ', 'extrinsic');
  const rz = eulerToMatrix([0, 0, 90 * DEG], 'XYZ', 'extrinsic');
  const xThenZ = eulerToMatrix([90 * DEG, 0, 90 * DEG], 'XYZ', 'extrinsic');
  const zThenX = eulerToMatrix([90 * DEG, 0, 90 * DEG], 'ZYX', 'extrinsic');
  const face = (m: Mat3) => faceName(quatRotate(quatFromMatrix(m), [0, 0, 1]));
  return [
    { title: 'Rx90', caption: `face ${face(rx)}`, m: rx },
    { title: 'Rx90, then Rz90', caption: `face ${face(xThenZ)}`, m: xThenZ },
    { title: 'Rz90', caption: `face ${face(rz)}`, m: rz },
    { title: 'Rz90, then Rx90', caption: `face ${face(zThenX)}`, m: zThenX },
  ];
}

export function fig20Tiles(): Tile[] {
  const tiles: Tile[] = [];
  for (const sx of [1, -1])
    for (const sy of [1, -1])
      for (const sz of [1, -1]) {
        const name = [sx, sy, sz].map((s) => (s > 0 ? 'p' : 'm')).join('');
        tiles.push({
          title: name,
          caption:
            '120° about (' + [sx, sy, sz].map((s) => (s > 0 ? '1' : '−1')).join(', ') + ')/√3',
          m: axisAngleToMatrix([sx, sy, sz], 120 * DEG),
        });
      }
  return tiles;
}

export interface Figures {
  readonly element: HTMLElement;
  show(which: 'fig16' | 'fig20' | 'sudoku'): void;
  update(): void;
  destroy(): void;
}

export function createFigures(store: LabStore, report: (m: string | null) => void): Figures {
  let views: { view: View3D; dispose: () => void }[] = [];
  const grid = h('div', { class: 'tiles' });
  const sudokuBox = h('div', { class: 'sudoku' });
  const cosines = { ux: 70, wx: 30, wz: 80 };
  const sudokuFields = (
    [
      ['ux', 'u from x'],
      ['wx', 'w from x'],
      ['wz', 'w from z'],
    ] as const
  ).map(([key, text]) =>
    numberField({
      label: `angle of ${text}`,
      name: `sudoku-${key}`,
      get: () => cosines[key],
      set: (x) => {
        const v = typeof x === 'number' ? x : Number(x.trim() === '' ? NaN : x);
        if (!Number.isFinite(v) || v < 0 || v > 180)
          throw new RangeError(
            `angle of ${text}: expected a number from 0 to 180, got "${String(x).slice(0, 20)}"`,
          );
        cosines[key] = v;
        if (current === 'sudoku') build('sudoku');
      },
      unit: '°',
    }),
  );
  sudokuBox.append(
    h(
      'p',
      { class: 'hint' },
      'Three direction cosines (§3.2.1, Eq 10): the cosines of the angles between u and x, w and x, w and z. Every proper rotation that fits is listed.',
    ),
    h('div', { class: 'row3' }, ...sudokuFields.map((f) => f.element)),
  );
  const tabs = (['fig16', 'fig20', 'sudoku'] as const).map((k) => {
    const b = h(
      'button',
      { type: 'button', 'data-figure': k },
      k === 'fig16' ? 'Fig 16' : k === 'fig20' ? 'Fig 20' : 'Eq 11–12 (sudoku)',
    );
    b.addEventListener('click', () => show(k));
    return b;
  });
  const details = h(
    'details',
    { class: 'figures' },
    h('summary', {}, 'The article’s figures side by side (Fig 16, Fig 20, Eq 11–12 and Fig 17)'),
    h('div', { class: 'segmented' }, ...tabs),
    sudokuBox,
    grid,
  );
  let current: 'fig16' | 'fig20' | 'sudoku' | null = null;

  const clear = (): void => {
    views.forEach((v) => v.dispose());
    views = [];
    grid.textContent = '';
  };

  const tilesFor = (which: 'fig16' | 'fig20' | 'sudoku'): Tile[] => {
    if (which === 'fig16') return fig16Tiles();
    if (which === 'fig20') return fig20Tiles();
    const found = rotationsFromDirectionCosines(
      Math.cos(cosines.ux * DEG),
      Math.cos(cosines.wx * DEG),
      Math.cos(cosines.wz * DEG),
    );
    return found.map((m, k) => {
      const sols = matrixToEuler(m, 'ZYX', 'extrinsic').solutions;
      const [g, b, a] = sols[0]!;
      // The article prints two of them (with its own 70°, 30°, 80°).
      const printed =
        m[2][1] > 0 && m[0][2] > 0 && m[1][0] > 0
          ? ' (Eq 11)'
          : m[2][1] < 0 && m[0][2] < 0 && m[1][0] > 0
            ? ' (Eq 12)'
            : '';
      const isArticle = cosines.ux === 70 && cosines.wx === 30 && cosines.wz === 80;
      return {
        title: `solution ${k + 1}${isArticle ? printed : ''}`,
        caption: `α = ${textNumber(a / DEG, 1)}°, β = ${textNumber(b / DEG, 1)}°, γ = ${textNumber(g / DEG, 1)}° (z, then y, then x)`,
        m,
      };
    });
  };

  const build = (which: 'fig16' | 'fig20' | 'sudoku'): void => {
    clear();
    current = which;
    sudokuBox.hidden = which !== 'sudoku';
    tabs.forEach((t) => t.setAttribute('aria-pressed', String(t.dataset.figure === which)));
    const tiles = tilesFor(which);
    if (!tiles.length)
      grid.append(
        h('p', { class: 'hint' }, 'No proper rotation has these three direction cosines.'),
      );
    for (const tile of tiles) {
      const view = new View3D({
        label: `${tile.title}: ${tile.caption}`,
        cameraPosition: [2.9, 2.2, 4.4],
      });
      const scene = createRotationScene(view);
      const q: Quat = quatFromMatrix(tile.m);
      scene.setRotation(q);
      const matrix = h('div', { class: 'math small' });
      const figure = h(
        'figure',
        { class: 'tile', 'data-tile': tile.title },
        view.element,
        h('figcaption', {}, h('strong', {}, tile.title), ' — ', tile.caption),
        matrix,
      );
      if (which === 'sudoku') renderMath(matrix, texMatrix(tile.m, 4));
      view.canvas.addEventListener('dblclick', () =>
        attempt(() => store.setState(inputForRotation(store.state, q)), report),
      );
      const use = h('button', { type: 'button', 'data-action': 'use-tile' }, 'Turn the t to this');
      use.addEventListener('click', () =>
        attempt(() => store.setState(inputForRotation(store.state, q)), report),
      );
      figure.append(use);
      grid.append(figure);
      views.push({
        view,
        dispose: () => {
          scene.dispose();
          view.destroy();
        },
      });
      view.requestDraw();
    }
  };

  function show(which: 'fig16' | 'fig20' | 'sudoku'): void {
    details.open = true;
    build(which);
  }
  details.addEventListener('toggle', () => {
    if (details.open && !current) build('fig16');
  });

  return {
    element: details,
    show,
    update() {
      sudokuFields.forEach((f) => f.update());
    },
    destroy: clear,
  };
}

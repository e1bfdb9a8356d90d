/**
 * The projective panel's controls: what the board shows, three buttons that set a scene of the
 * lesson (Fig 4's hexagon; standing over the board so that the eye's plane cuts its circle;
 * looking straight ahead), and the viewer's fields and sliders (yaw, pitch, eye height, d) with
 * the board's tilt — beside the pictures, so that cause and effect are on one screen.
 */
import type { LabState, LabStore } from '../../state';
import type { ProjectiveFigure } from '../../state/projectiveKeys';
import { FIG4_HEXAGON } from '../../state/projectiveKeys';
import { attempt, numberField, segmented } from '../controls';
import { h } from '../panel';

const FIGURES: readonly (readonly [ProjectiveFigure, string])[] = [
  ['pascal', 'Pascal'],
  ['brianchon', 'Brianchon'],
  ['desargues', 'Desargues'],
  ['riemann', 'The Riemann sphere'],
];

export interface ProjectiveControls {
  /** The figure's choice and the lesson's buttons, above the pictures. */
  readonly top: HTMLElement;
  /** The viewer's fields, beside the pictures. */
  readonly viewer: HTMLElement;
  update(): void;
}

export function createProjectiveControls(
  store: LabStore,
  report: (message: string | null) => void,
): ProjectiveControls {
  const st = (): LabState => store.state;
  const set = (input: Parameters<LabStore['setState']>[0]): void => {
    attempt(() => store.setState(input), report);
  };
  const figure = segmented<ProjectiveFigure>({
    label: 'What the board shows',
    name: 'figure',
    options: FIGURES,
    get: () => st().figure,
    set: (v) => store.setState({ figure: v }),
    report,
  });
  const angle = (label: string, name: string, key: 'yaw' | 'pitch') =>
    numberField({
      label,
      name,
      get: () => st()[key],
      set: (x) => store.setState({ [key]: x }),
      slider: { min: -90, max: 90, step: 1 },
      unit: '°',
    });
  const fields = [
    angle('yaw', 'projective-yaw', 'yaw'),
    angle('pitch', 'projective-pitch', 'pitch'),
    numberField({
      label: 'eye height y',
      name: 'projective-eye-y',
      get: () => st().eye[1],
      set: (x) => store.setState({ eye: [st().eye[0], Number(x), st().eye[2]] }),
      slider: { min: -3, max: 3, step: 0.05 },
    }),
    numberField({
      label: 'd',
      name: 'projective-d',
      get: () => st().d,
      set: (x) => store.setState({ d: x }),
      slider: { min: 0.2, max: 3, step: 0.05 },
    }),
    numberField({
      label: 'board tilt',
      name: 'board-tilt',
      get: () => st().board[4],
      set: (x) =>
        store.setState({
          board: [...st().board.slice(0, 4), Number(x)] as unknown as LabState['board'],
        }),
      slider: { min: -90, max: 90, step: 1 },
      unit: '°',
    }),
  ];
  const button = (text: string, action: string, run: () => void): HTMLButtonElement => {
    const b = h('button', { type: 'button', 'data-action': action }, text);
    b.addEventListener('click', run);
    return b;
  };
  const buttons = h(
    'div',
    { class: 'buttons' },
    button('Fig 4’s hexagon', 'fig4', () => set({ figure: 'pascal', hexagon: FIG4_HEXAGON })),
    button('Stand over the board: the eye’s plane cuts the circle', 'hyperbola', () =>
      set({ eye: [0, 0, 2.5], pitch: -35, yaw: 0, d: 1 }),
    ),
    button('Look straight ahead', 'ahead', () => set({ pitch: 0, yaw: 0, eye: [0, 0, 0], d: 1 })),
  );
  return {
    top: h('div', { class: 'controls' }, figure.element, buttons),
    viewer: h(
      'div',
      { class: 'controls viewer-controls' },
      h('h3', {}, 'The viewer'),
      ...fields.map((f) => f.element),
    ),
    update() {
      figure.update();
      fields.forEach((f) => f.update());
    },
  };
}

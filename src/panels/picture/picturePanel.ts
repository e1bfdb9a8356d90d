/**
 * The `picture` panel (§2, §4): what the artist draws, computed by the core from the viewer's
 * state and drawn as SVG — crisp, printable, and independent of WebGL. Linear perspective (Eq 1)
 * or Airy's projection (Eq 26, or Airy's general form with a balance radius), with the horizon,
 * vanishing points (Eq 3, 4), Table 1, the circle → ellipse of §2.2 and Fig 8's construction,
 * Wootton's wheels (§2.3), and solid views. Each of those is a file of its own beside this one.
 */
import { PICTURE_PROJECTIONS, isCylindrical, projectionLimit } from '../../core';
import type { LabState, ProjectionName, SceneName, StereoMode, World } from '../../state';
import { worldOf } from '../../state';
import { timingEnd, timingStart } from '../../render/timing';
import { attempt, checkField, numberField, segmented, selectField } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary } from '../panel';
import { followUnit } from '../svgUnit';
import { downloadButtons } from '../downloads';
import { download, standaloneSvg, svgToPng } from '../worksheet';
import { degrees, viewerWords } from '../words';
import { MAP_WORDS } from '../mapNames';
import { textNumber } from '../../render/tex';
import { createAppendix1 } from './appendix1';
import { createCircles } from './circles';
import { createFig8Construction } from './fig8Construction';
import { createHoverReadout } from './hoverReadout';
import { createSolidViews } from './solidViews';
import { createStereoPair } from './stereoPair';
import { EXPORT_FRAME, H, W, pictureFrame, scenePaths, svgEl } from './svg';
import { createTable1 } from './table1';
import { drawTissot } from './tissot';
import { createLensMaps } from './lensMaps';
import { createVanishingPoints } from './vanishingPoints';

export function createPicturePanel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  const set = (input: Parameters<typeof store.setState>[0]) => store.setState(input);

  const svg = svgEl('svg', {
    viewBox: `0 0 ${W} ${H}`,
    role: 'img',
    'aria-label': 'The picture the artist draws',
    class: 'picture-svg',
  });
  const layers = {
    frame: svgEl('g'),
    horizon: svgEl('g'),
    lines: svgEl('g', { class: 'scene-lines' }),
    extra: svgEl('g'),
    tissot: svgEl('g', { class: 'tissot-layer' }),
    points: svgEl('g'),
  };
  svg.append(
    layers.frame,
    layers.horizon,
    layers.lines,
    layers.extra,
    layers.tissot,
    layers.points,
  );
  // Its labels stay legible however narrow the column (styles.css sizes them by --unit).
  const stopUnit = followUnit(svg, () => vanishing.relabel());

  const projectionControl = segmented<ProjectionName>({
    label: 'Projection',
    name: 'projection',
    options: [
      ['linear', 'Linear (Eq 1)'],
      ['airy', 'Airy (Eq 26)'],
    ],
    get: () => st().projection,
    set: (projection) => set({ projection }),
    report,
  });
  const mapControl = selectField<ProjectionName>({
    label: 'Map of the sphere (§1, §4)',
    name: 'projection-map',
    options: PICTURE_PROJECTIONS.map((k) => [k, MAP_WORDS[k].name] as const),
    get: () => st().projection,
    set: (projection) => set({ projection }),
    report,
  });
  const mapNote = h('p', { class: 'readout-text', 'data-readout': 'picture-map' });
  const tissot = checkField({
    label: 'Tissot’s indicatrices: small circles of the sphere, 5° across',
    name: 'tissot',
  });
  const tissotBox = tissot.input;
  tissotBox.addEventListener('change', () => {
    if (tissotBox.checked && lastFrame) drawTissot(layers.tissot, lastFrame);
    else layers.tissot.replaceChildren();
  });
  let lastFrame: ReturnType<typeof pictureFrame> | null = null;
  const sceneControl = selectField<SceneName>({
    label: 'Scene',
    name: 'scene',
    options: [
      ['boxes', 'the boxes of Fig 6'],
      ['arches', 'the arches of Figs 9, 23'],
      ['wheels', 'a wheel and axle (§2.3)'],
      ['t', 'the t of §3'],
    ],
    get: () => st().scene,
    set: (scene) => set({ scene }),
    report,
  });
  const stereoControl = segmented<StereoMode>({
    label: 'Eyes (§1)',
    name: 'stereo',
    options: [
      ['off', 'One eye'],
      ['parallel', 'Parallel pair'],
      ['cross', 'Crossed pair'],
      ['anaglyph', 'Red–cyan'],
    ],
    get: () => st().stereo,
    set: (stereo) => set({ stereo }),
    report,
  });
  const separationField = numberField({
    label: 'eyes apart (m)',
    name: 'separation',
    get: () => st().separation,
    set: (x) => set({ separation: x }),
    slider: { min: 0.01, max: 1, step: 0.005 },
  });
  const fovField = numberField({
    label: 'field of view',
    name: 'fov',
    get: () => st().fov,
    set: (x) => set({ fov: x }),
    slider: { min: 10, max: 350, step: 1 },
    unit: '°',
  });
  const balanceField = numberField({
    label: 'Airy’s balance β',
    name: 'picture-balance',
    get: () => st().balance,
    set: (x) => set({ balance: x }),
    slider: { min: 0, max: 179, step: 0.5 },
    unit: '°',
  });
  const dField = numberField({
    label: 'picture plane d',
    name: 'd',
    get: () => st().d,
    set: (x) => set({ d: x }),
    slider: { min: 0.2, max: 4, step: 0.05 },
  });
  const presetButtons = (
    [
      ['1-point', { preset: 'table1', yaw: 0 }],
      ['2-point (Table 1)', { preset: 'table1' }],
      ['3-point (Fig 7)', { preset: 'fig7' }],
      ['Airy arches (Fig 23)', { preset: 'fig23' }],
      ['Fig 8 view', { preset: 'fig8' }],
      ['Wheel (Fig 12)', { preset: 'fig12' }],
      ['Wheel to the side (Fig 13)', { preset: 'fig13' }],
    ] as const
  ).map(([label, input]) => {
    const b = h('button', { type: 'button', 'data-picture-preset': label }, label);
    b.addEventListener('click', () => attempt(() => set(input as never), report));
    return b;
  });
  const wheelFields = (['x', 'y', 'z', 'axle yaw', 'axle tilt'] as const).map((label, i) =>
    numberField({
      label: `wheel ${label}`,
      name: `wheel-${i}`,
      get: () => st().wheel[i]!,
      set: (x) =>
        set({
          wheel: st()
            .wheel.map((c, k) => (k === i ? String(x) : String(c)))
            .join(','),
        }),
      slider:
        i < 3
          ? { min: i === 2 ? 1 : -6, max: i === 2 ? 12 : 6, step: 0.05 }
          : { min: i === 3 ? -180 : -90, max: i === 3 ? 180 : 90, step: 1 },
      ...(i >= 3 ? { unit: '°' } : {}),
    }),
  );
  const wheelBox = h(
    'fieldset',
    { class: 'rep editing', 'data-rep': 'wheel' },
    h('legend', {}, 'The wheel: place and turn it (§2.3)'),
    ...wheelFields.map((f) => f.element),
  );
  const fig8 = createFig8Construction(() => panel.update());
  const table1 = createTable1(store, report);
  const vanishing = createVanishingPoints();
  const circles = createCircles([wheelBox]);
  const solid = createSolidViews(store);
  const hover = createHoverReadout(svg, store);
  const stereo = createStereoPair(store);
  let lastWorld: World | null = null;
  const errata = h(
    'p',
    { class: 'erratum' },
    'Looking up by θ from an eye lowered by h turns the scene by y → (y + h)cos θ − z sin θ, z → (y + h)sin θ + z cos θ. The signs of the z terms in the printed Eq 5 are the other way round; its own worked example and the vanishing point (0, √3) need these (note 1). Table 1’s first corner is at z = 4, not −4 (note 2).',
  );

  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel picture-panel' },
    summary.element,
    h(
      'header',
      { class: 'panel-head' },
      h('h2', {}, 'The picture plane (§2, §4)'),
      projectionControl.element,
      mapControl.element,
      sceneControl.element,
    ),
    h('div', { class: 'buttons presets' }, ...presetButtons),
    h('div', { class: 'picture-wrap' }, svg),
    mapNote,
    tissot.element,
    createLensMaps(),
    downloadButtons(
      'The picture for a worksheet',
      [
        [
          'Picture as SVG',
          'picture-svg',
          () => download('picture.svg', standaloneSvg(svg, EXPORT_FRAME), 'image/svg+xml'),
        ],
        [
          'as PNG',
          'picture-png',
          async () =>
            download(
              'picture.png',
              await svgToPng(standaloneSvg(svg, EXPORT_FRAME), EXPORT_FRAME.width, H),
            ),
        ],
      ],
      report,
    ),
    h(
      'div',
      { class: 'controls two' },
      h('div', {}, fovField.element, dField.element),
      h('div', {}, balanceField.element),
    ),
    h('div', { class: 'stereo-controls' }, stereoControl.element, separationField.element),
    stereo.element,
    hover.element,
    vanishing.element,
    createAppendix1(),
    table1.element,
    circles.element,
    fig8.element,
    solid.element,
    errata,
  );
  container.append(root);
  const stopHover = store.onHover(() => {
    highlight();
    if (lastWorld) stereo.showDepth(st(), lastWorld);
  });

  function highlight(): void {
    const id = store.hover;
    for (const el of root.querySelectorAll('[data-corner]'))
      el.classList.toggle('hot', el.getAttribute('data-corner') === id);
  }

  // --- drawing ------------------------------------------------------------------------------
  // What the picture is drawn from: the viewer, the projection, the scene (and the t's turn).
  const mine = changeGate(store, ['world', 'viewer', 'map', 'stereo'], () => [fig8.step]);
  const panel: Panel = {
    update() {
      if (!mine()) return;
      const s = st();
      [
        projectionControl,
        mapControl,
        sceneControl,
        stereoControl,
        separationField,
        fovField,
        balanceField,
        dField,
        ...wheelFields,
      ].forEach((c) => c.update());
      wheelBox.hidden = s.scene !== 'wheels';
      balanceField.element.hidden = s.projection !== 'airy';
      separationField.element.hidden = s.stereo === 'off';
      const started = timingStart();
      const world = worldOf(s, store.derived.quat);
      lastWorld = world;
      const frame = pictureFrame(s, world);
      lastFrame = frame;
      const { k, extent } = frame;
      for (const g of Object.values(layers)) g.replaceChildren();
      // The pane, and for Airy the edge of the map.
      layers.frame.append(
        svgEl('rect', { x: 1, y: 1, width: W - 2, height: H - 2, class: 'pane' }),
      );
      // A curved azimuthal map's edge: the circle of the field of view (the whole map's rim
      // at 360° for those that end: equidistant, equal-area, orthographic).
      if (s.projection !== 'linear' && !isCylindrical(s.projection))
        layers.frame.append(svgEl('circle', { cx: W / 2, cy: H / 2, r: k * extent, class: 'rim' }));
      // The equirectangular panorama's poles: straight up and straight down.
      if (s.projection === 'equirectangular')
        for (const v of [1, -1])
          layers.frame.append(
            svgEl('line', {
              x1: 0,
              x2: W,
              y1: H / 2 - v * k * s.d * (Math.PI / 2),
              y2: H / 2 - v * k * s.d * (Math.PI / 2),
              class: 'rim',
              'data-pole': v > 0 ? 'up' : 'down',
            }),
          );
      const words = MAP_WORDS[s.projection];
      const limit = projectionLimit(s.projection);
      const widest = (2 * limit.angle * 180) / Math.PI - (limit.open ? 10 : 0);
      mapNote.textContent = `${words.inSentence[0]!.toUpperCase()}${words.inSentence.slice(1)}: it keeps ${words.keeps}. In a camera: ${words.lens}.${
        s.fov > widest
          ? ` It shows at most ${textNumber(Math.min(widest, 360), 0)}° across${limit.open ? ' (its edge is infinitely far out)' : ''}: the picture stops there.`
          : ''
      }`;
      layers.frame.append(
        svgEl('path', { d: `M${W / 2 - 8},${H / 2}h16M${W / 2},${H / 2 - 8}v16`, class: 'sight' }),
      );

      const paths = scenePaths(frame);
      layers.horizon.append(
        svgEl('path', { d: paths.horizon, class: 'horizon', 'data-layer': 'horizon' }),
      );
      for (const line of paths.lines)
        layers.lines.append(
          svgEl('path', {
            d: line.d,
            stroke: line.color,
            'stroke-width': line.width,
            fill: 'none',
            ...(line.id ? { 'data-line': line.id } : {}),
          }),
        );
      vanishing.update(frame, layers.points);
      table1.update(frame, layers.points);
      circles.update(frame, layers.extra, fig8.step);
      if (tissotBox.checked) drawTissot(layers.tissot, frame);
      stereo.update(s, world);
      timingEnd('picture-redraw', started);
      highlight();
      hover.draw();
      solid.draw();
      summary.say(
        `${MAP_WORDS[s.projection].inSentence} of the ${s.scene === 't' ? 't' : s.scene}, field of view ${degrees(s.fov)}; ${viewerWords(s)}.`.replace(
          /^./,
          (c) => c.toUpperCase(),
        ),
      );
    },
    destroy() {
      summary.destroy();
      stopUnit();
      stopHover();
      hover.destroy();
      solid.destroy();
      root.remove();
    },
  };
  return panel;
}

/**
 * The `picture` panel (§2, §4): what the artist draws, computed by the core from the viewer's
 * state and drawn as SVG — crisp, printable, and independent of WebGL. Linear perspective (Eq 1)
 * or Airy's projection (Eq 26, or Airy's general form with a balance radius), with the horizon,
 * vanishing points (Eq 3, 4), Table 1, the circle → ellipse of §2.2 and Fig 8's construction,
 * and Wootton's wheels (§2.3).
 */
import type { Vec2, Vec3 } from '../../core';
import {
  airyInverse,
  airyRadius,
  directionFromViewer,
  axleAngle,
  balanceCoefficient,
  circleImage,
  coneHalfAngle,
  conicImage,
  clipPolylines,
  projectPolyline,
  projector,
  vanishingPoint,
} from '../../core';
import type { LabState, ProjectionName, SceneName } from '../../state';
import { viewerOf, worldOf } from '../../state';
import { renderMath } from '../../render/katex';
import { AmbientLight, Color, DirectionalLight, HemisphereLight, Scene } from 'three';
import { Disposer } from '../../render/axes';
import { getSharedRenderer, webglFailure } from '../../render/sharedRenderer';
import { SolidRenderer } from '../../render/solidView';
import { timed, timingEnd, timingStart } from '../../render/timing';
import { createWorldMeshes } from '../../render/worldMeshes';
import { texNumber, textNumber } from '../../render/tex';
import { attempt, numberField, segmented, selectField } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h } from '../panel';

const DEG = Math.PI / 180;
const W = 800;
const H = 600;
const NS = 'http://www.w3.org/2000/svg';

/** Half the picture's width in picture units, for a projection and field of view. */
export function pictureExtent(state: LabState): number {
  const half = Math.min(state.fov / 2, state.projection === 'linear' ? 85 : 175) * DEG;
  return state.projection === 'linear'
    ? state.d * Math.tan(half)
    : state.d * airyRadius(half, state.balance * DEG);
}

function svgEl<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number> = {},
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

export function createPicturePanel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  const set = (input: Parameters<typeof store.setState>[0]) => store.setState(input);
  let fig8Step = 0;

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
    points: svgEl('g'),
  };
  svg.append(layers.frame, layers.horizon, layers.lines, layers.extra, layers.points);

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
      [
        'Fig 8 view',
        { scene: 'arches', eye: [0, 0, 0], yaw: 0, pitch: 0, projection: 'linear', fov: 90, d: 1 },
      ],
      [
        'Wheel (Fig 12)',
        {
          scene: 'wheels',
          eye: [0, 0, 0],
          yaw: 0,
          pitch: 0,
          projection: 'linear',
          wheel: [0, 0, 4, 35, 20],
          fov: 60,
        },
      ],
      [
        'Wheel to the side (Fig 13)',
        {
          scene: 'wheels',
          eye: [0, 0, 0],
          yaw: 0,
          pitch: 0,
          projection: 'linear',
          wheel: [2.5, -0.5, 5, 35, 0],
          fov: 90,
        },
      ],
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
  const stepButton = h(
    'button',
    { type: 'button', 'data-action': 'fig8-step' },
    'Fig 8: next step',
  );
  stepButton.addEventListener('click', () => {
    fig8Step = (fig8Step + 1) % 6;
    panel.update();
  });

  const table = h('table', { class: 'table1', 'data-readout': 'table1' });
  const vpOut = h('div', { class: 'math', 'data-readout': 'vanishing' });
  const hoverOut = h('div', { class: 'math', 'data-readout': 'hover', 'aria-live': 'polite' });
  const circleOut = h('div', { class: 'math', 'data-readout': 'circle' });
  const wheelOut = h('p', { class: 'lock-text', 'data-readout': 'wootton' });
  const errata = h(
    'p',
    { class: 'erratum' },
    'Looking up by θ from an eye lowered by h turns the scene by y → (y + h)cos θ − z sin θ, z → (y + h)sin θ + z cos θ. The signs of the z terms in the printed Eq 5 are the other way round; its own worked example and the vanishing point (0, √3) need these (note 1). Table 1’s first corner is at z = 4, not −4 (note 2).',
  );

  // Solid, shaded pictures (WebGL), linear and Airy at the same field of view.
  const solidCanvases = [0, 1].map((i) => {
    const c = h('canvas', {
      class: 'solid',
      role: 'img',
      'aria-label':
        i === 0 ? 'Solid picture, linear perspective' : 'Solid picture, Airy’s projection',
      'data-solid': i === 0 ? 'linear' : 'airy',
    });
    return c;
  });
  const solidCaptions = [h('figcaption', {}), h('figcaption', {})];
  const solidNote = h('p', { class: 'hint', 'data-readout': 'solid-note' });
  const solidSection = h(
    'section',
    { class: 'readout' },
    h('h3', {}, 'Solid pictures at the same field of view: linear (left) and Airy (right)'),
    h(
      'div',
      { class: 'solid-views' },
      ...solidCanvases.map((c, i) => h('figure', {}, c, solidCaptions[i]!)),
    ),
    solidNote,
  );
  const solid = getSharedRenderer() ? new SolidRenderer() : null;
  const worldScene = new Scene();
  worldScene.background = new Color('#dfe9f5');
  worldScene.add(new AmbientLight('#ffffff', 1.6));
  worldScene.add(new HemisphereLight('#ffffff', '#b9ad95', 1.4));
  const sun = new DirectionalLight('#ffffff', 2.4);
  sun.position.set(6, 12, 4);
  worldScene.add(sun);
  let worldDisposer = new Disposer();
  let worldKey = '';
  let captured = '';
  let solidFrame = 0;
  // A lost WebGL context takes the cube map with it: capture again once it is back.
  const stopRestore = getSharedRenderer()?.onRestore(() => {
    captured = '';
    drawSolid();
  });
  if (!solid)
    solidNote.textContent = `The solid pictures need WebGL, which could not start here (${webglFailure() || 'no WebGL'}). The vector picture above and every number still work.`;

  const drawSolid = (): void => {
    if (!solid) return;
    cancelAnimationFrame(solidFrame);
    solidFrame = requestAnimationFrame(() => {
      const s = st();
      const key = `${s.scene}/${s.wheel.join(',')}/${s.scene === 't' ? store.derived.quat.join(',') : ''}`;
      if (key !== worldKey) {
        worldKey = key;
        worldScene.children.filter((c) => c.userData.world).forEach((c) => worldScene.remove(c));
        worldDisposer.dispose();
        worldDisposer = new Disposer();
        const g = createWorldMeshes(worldOf(s, store.derived.quat), s.scene, worldDisposer);
        g.userData.world = true;
        worldScene.add(g);
        captured = '';
      }
      const eyeKey = `${key}|${s.eye.join(',')}`;
      if (eyeKey !== captured && solid.capture(worldScene, s.eye as [number, number, number]))
        captured = eyeKey;
      const cols = [
        directionFromViewer([1, 0, 0], s.yaw * DEG, s.pitch * DEG),
        directionFromViewer([0, 1, 0], s.yaw * DEG, s.pitch * DEG),
        directionFromViewer([0, 0, 1], s.yaw * DEG, s.pitch * DEG),
      ];
      const viewToWorld = cols.flat();
      const beta = s.balance * DEG;
      const cBal = balanceCoefficient(beta);
      const linearFov = Math.min(s.fov, 170);
      const airyHalf = Math.min(s.fov / 2, 175) * DEG;
      timed('solid-linear', () =>
        solid.draw(solidCanvases[0]!, {
          airy: false,
          halfWidth: Math.tan((linearFov / 2) * DEG),
          balanceCoefficient: cBal,
          rMax: 1e9,
          viewToWorld,
          eye: s.eye as [number, number, number],
        }),
      );
      timed('solid-airy', () =>
        solid.draw(solidCanvases[1]!, {
          airy: true,
          halfWidth: airyRadius(airyHalf, beta),
          balanceCoefficient: cBal,
          rMax: airyRadius(airyHalf, beta),
          viewToWorld,
          eye: s.eye as [number, number, number],
        }),
      );
      solidCaptions[0]!.textContent =
        s.fov > 170
          ? `linear, ${linearFov}° — it cannot show ${textNumber(s.fov, 0)}°: at 180° the picture plane would be infinite`
          : `linear, ${textNumber(s.fov, 0)}°`;
      solidCaptions[1]!.textContent = `Airy${s.balance ? `, β = ${textNumber(s.balance, 1)}°` : ' (Eq 26)'}, ${textNumber(Math.min(s.fov, 350), 0)}°`;
      solidNote.textContent =
        s.fov < 120
          ? 'Widen the field of view: linear perspective stretches things towards its edge, Airy’s projection bends straight lines instead.'
          : '';
    });
  };

  const root = h(
    'div',
    { class: 'panel picture-panel' },
    h(
      'header',
      { class: 'panel-head' },
      h('h2', {}, 'The picture plane (§2, §4)'),
      projectionControl.element,
      sceneControl.element,
    ),
    h('div', { class: 'buttons presets' }, ...presetButtons),
    h('div', { class: 'picture-wrap' }, svg),
    h(
      'div',
      { class: 'controls two' },
      h('div', {}, fovField.element, dField.element),
      h('div', {}, balanceField.element, h('div', { class: 'buttons' }, stepButton)),
    ),
    h('section', { class: 'readout' }, h('h3', {}, 'Under the pointer'), hoverOut),
    h('section', { class: 'readout' }, h('h3', {}, 'Vanishing points (Eq 3, 4)'), vpOut),
    h(
      'section',
      { class: 'readout table1-section' },
      h('h3', {}, 'Table 1, live: the top of the blue box'),
      table,
    ),
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'Circles in perspective (§2.2, Fig 8, 10, 11)'),
      circleOut,
      wheelOut,
      wheelBox,
    ),
    solidSection,
    errata,
  );
  container.append(root);
  const resize = new ResizeObserver(() => drawSolid());
  solidCanvases.forEach((c) => resize.observe(c));

  // --- pointer: θ and r(θ) of the point under it, and hover of corners ------------------------
  let pointer: Vec2 | null = null;
  const toPicture = (e: PointerEvent): Vec2 => {
    const r = svg.getBoundingClientRect();
    const k = (W / 2 - 20) / pictureExtent(st());
    const x = ((e.clientX - r.left) / r.width) * W;
    const y = ((e.clientY - r.top) / r.height) * H;
    return [(x - W / 2) / k, (H / 2 - y) / k];
  };
  svg.addEventListener('pointermove', (e) => {
    pointer = toPicture(e);
    const target = e.target as Element;
    store.setHover(target.getAttribute('data-corner'));
    drawHover();
  });
  svg.addEventListener('pointerleave', () => {
    pointer = null;
    store.setHover(null);
    drawHover();
  });
  const stopHover = store.onHover(() => highlight());

  function drawHover(): void {
    const s = st();
    if (!pointer) {
      renderMath(
        hoverOut,
        '\\text{Point at the picture to read the direction of the ray through that point.}',
      );
      return;
    }
    const [u, v] = pointer;
    const rho = Math.hypot(u, v) / s.d;
    const theta =
      s.projection === 'linear'
        ? Math.atan(rho)
        : rho < 1e6
          ? airyInverse(rho, s.balance * DEG)
          : Math.PI;
    const phi = Math.atan2(v, u);
    const linearR =
      theta < Math.PI / 2
        ? `\\tan\\theta = ${texNumber(Math.tan(theta), 4)}`
        : '\\tan\\theta\\ \\text{(no linear image beyond } 90^\\circ)';
    renderMath(
      hoverOut,
      `(u, v) = (${texNumber(u, 3)},\\ ${texNumber(v, 3)}):\\quad \\theta = ${texNumber(theta / DEG, 2)}^\\circ,\\ \\phi = ${texNumber(phi / DEG, 1)}^\\circ;\\quad r_{\\text{Airy}}(\\theta) = ${texNumber(theta < Math.PI ? airyRadius(Math.min(theta, Math.PI - 1e-9), s.balance * DEG) : Infinity, 4)},\\ ${linearR}`,
    );
  }

  function highlight(): void {
    const id = store.hover;
    for (const el of root.querySelectorAll('[data-corner]'))
      el.classList.toggle('hot', el.getAttribute('data-corner') === id);
  }

  // --- drawing ------------------------------------------------------------------------------
  // What the picture is drawn from: the viewer, the projection, the scene (and the t's turn).
  const mine = changeGate(() => {
    const s = st();
    return [
      s.scene,
      s.eye,
      s.yaw,
      s.pitch,
      s.d,
      s.projection,
      s.balance,
      s.fov,
      s.wheel,
      s.scene === 't' ? store.derived.quat : 0,
      fig8Step,
    ];
  });
  const panel: Panel = {
    update() {
      if (!mine()) return;
      const s = st();
      [projectionControl, sceneControl, fovField, balanceField, dField, ...wheelFields].forEach(
        (c) => c.update(),
      );
      wheelBox.hidden = s.scene !== 'wheels';
      balanceField.element.hidden = s.projection !== 'airy';
      const started = timingStart();
      const world = worldOf(s, store.derived.quat);
      const { toView, dirToView } = viewerOf(s);
      const extent = pictureExtent(s);
      const k = (W / 2 - 20) / extent;
      const X = (u: number) => W / 2 + k * u;
      const Y = (v: number) => H / 2 - k * v;
      const project = projector(s.projection, s.d, s.balance * DEG);
      const tol = 0.35 / k;
      // Only what is on the pane (and a margin) goes into the SVG: far off, near the eye or
      // behind it, images reach enormous coordinates that cost the renderer dearly.
      const box = {
        minX: -(W / 2 + 20) / k,
        maxX: (W / 2 + 20) / k,
        minY: -(H / 2 + 20) / k,
        maxY: (H / 2 + 20) / k,
      };
      const pathOf = (parts: Vec2[][]): string =>
        clipPolylines(parts, box)
          .map((poly) =>
            poly
              .map((p, i) => `${i ? 'L' : 'M'}${X(p[0]).toFixed(2)},${Y(p[1]).toFixed(2)}`)
              .join(''),
          )
          .join('');

      for (const g of Object.values(layers)) g.replaceChildren();
      // The pane, and for Airy the edge of the map.
      layers.frame.append(
        svgEl('rect', { x: 1, y: 1, width: W - 2, height: H - 2, class: 'pane' }),
      );
      if (s.projection === 'airy')
        layers.frame.append(svgEl('circle', { cx: W / 2, cy: H / 2, r: k * extent, class: 'rim' }));
      layers.frame.append(
        svgEl('path', { d: `M${W / 2 - 8},${H / 2}h16M${W / 2},${H / 2 - 8}v16`, class: 'sight' }),
      );

      // The horizon: the image of every horizontal direction.
      const dirs: Vec3[] = [];
      for (let i = 0; i <= 720; i++) {
        const a = -Math.PI + (2 * Math.PI * i) / 720;
        dirs.push(dirToView([Math.sin(a), 0, Math.cos(a)]));
      }
      layers.horizon.append(
        svgEl('path', {
          d: pathOf(projectPolyline(dirs, s.projection, project, tol)),
          class: 'horizon',
          'data-layer': 'horizon',
        }),
      );

      for (const line of world.lines) {
        const d = pathOf(projectPolyline(line.points.map(toView), s.projection, project, tol));
        if (d)
          layers.lines.append(
            svgEl('path', {
              d,
              stroke: line.color,
              'stroke-width': line.width ?? 1.2,
              fill: 'none',
              ...(line.id ? { 'data-line': line.id } : {}),
            }),
          );
      }

      // Vanishing points (linear perspective only: in Airy's projection a line has two ends in view).
      const vps: { label: string; p: Vec2 | null; color: string; id: string }[] =
        world.directions.map((d) => ({
          id: d.id,
          label: d.label,
          color: d.color,
          p: s.projection === 'linear' ? vanishingPoint(dirToView(d.dir), s.d) : null,
        }));
      for (const vp of vps) {
        if (!vp.p || Math.abs(vp.p[0]) > 6 * extent || Math.abs(vp.p[1]) > 6 * extent) continue;
        const g = svgEl('g', { class: 'vp', 'data-vp': vp.id });
        g.append(svgEl('circle', { cx: X(vp.p[0]), cy: Y(vp.p[1]), r: 5, fill: vp.color }));
        const t = svgEl('text', { x: X(vp.p[0]) + 8, y: Y(vp.p[1]) - 8 });
        t.textContent = `(${textNumber(vp.p[0], 3)}, ${textNumber(vp.p[1], 3)})`;
        g.append(t);
        layers.points.append(g);
      }
      const vpTex = vps
        .filter((v) => v.p)
        .map((v) => `\\text{${v.label}: }(${texNumber(v.p![0], 3)},\\ ${texNumber(v.p![1], 3)})`);
      const right = vps.find((v) => v.id === 'blue-0')?.p;
      const left = vps.find((v) => v.id === 'blue-1')?.p;
      if (right && left && s.pitch === 0) {
        vpTex.push(
          `\\text{Eq 4: } u_g = ${texNumber(left[0], 4)},\\ -d^2/u_b = ${texNumber((-s.d * s.d) / right[0], 4)}`,
        );
      }
      renderMath(
        vpOut,
        vpTex.length
          ? `\\begin{array}{l} ${vpTex.join(' \\\\ ')} \\end{array}`
          : s.projection === 'airy'
            ? '\\text{In Airy’s projection parallel lines meet at two points, on opposite sides of the map.}'
            : '\\text{No finite vanishing points here.}',
        { display: true },
      );

      // Table 1 and the corners.
      table.replaceChildren();
      (table.closest('section') as HTMLElement).hidden = world.corners.length === 0;
      if (world.corners.length) {
        table.append(
          h('tr', {}, ...['corner', 'x', 'y', 'z', 'u', 'v'].map((t) => h('th', {}, t))),
        );
        for (const c of world.corners) {
          const q = toView(c.p);
          const img = project(q);
          const row = h(
            'tr',
            { 'data-corner': c.id },
            h('td', {}, c.label),
            ...c.p.map((x) => h('td', {}, textNumber(x, 3))),
            h('td', {}, img ? textNumber(img[0], 3) : '—'),
            h('td', {}, img ? textNumber(img[1], 3) : '—'),
          );
          row.addEventListener('pointerenter', () => store.setHover(c.id));
          row.addEventListener('pointerleave', () => store.setHover(null));
          row.addEventListener('click', () => store.setHover(c.id));
          table.append(row);
          if (img)
            layers.points.append(
              svgEl('circle', {
                cx: X(img[0]),
                cy: Y(img[1]),
                r: 6,
                class: 'corner',
                'data-corner': c.id,
              }),
            );
        }
      }

      // Circles: ellipse analysis in linear perspective.
      const circleTex: string[] = [];
      wheelOut.textContent = '';
      if (s.projection === 'linear') {
        for (const c of world.circles) {
          if (!(c.id === 'wheel' || c.id === 'inlay-1' || c.id === 'arch-R1')) continue;
          const centre = toView(c.centre);
          const normal = dirToView(c.normal);
          let img;
          try {
            img = conicImage(centre, normal, c.radius, s.d);
          } catch {
            continue;
          }
          if (!img.ellipse) continue;
          const { centre: e, semiAxes, angle } = img.ellipse;
          const g = svgEl('g', { class: 'ellipse', 'data-ellipse': c.id });
          const rot = `rotate(${(-angle / DEG).toFixed(3)} ${X(e[0])} ${Y(e[1])})`;
          g.append(
            svgEl('ellipse', {
              cx: X(e[0]),
              cy: Y(e[1]),
              rx: k * semiAxes[0],
              ry: k * semiAxes[1],
              transform: rot,
            }),
          );
          g.append(
            svgEl('path', {
              d: `M${X(e[0]) - k * semiAxes[0]},${Y(e[1])}h${2 * k * semiAxes[0]}M${X(e[0])},${Y(e[1]) - k * semiAxes[1]}v${2 * k * semiAxes[1]}`,
              transform: rot,
              class: 'axes',
            }),
          );
          g.append(svgEl('circle', { cx: X(e[0]), cy: Y(e[1]), r: 3.5, class: 'centre-e' }));
          const cImg = project(centre);
          if (cImg)
            g.append(
              svgEl('circle', { cx: X(cImg[0]), cy: Y(cImg[1]), r: 3.5, class: 'centre-c' }),
            );
          layers.extra.append(g);
          circleTex.push(
            `\\text{${c.id}: ellipse centre } E = (${texNumber(e[0], 4)},\\ ${texNumber(e[1], 4)}),\\ \\text{semi-axes } ${texNumber(semiAxes[0], 4)},\\ ${texNumber(semiAxes[1], 4)},\\ \\text{major axis at } ${texNumber(angle / DEG, 2)}^\\circ` +
              (cImg ? `;\\ C' = (${texNumber(cImg[0], 4)},\\ ${texNumber(cImg[1], 4)})` : ''),
          );
          if (c.id === 'wheel') {
            try {
              const a = axleAngle(centre, normal, c.radius, s.d) / DEG;
              wheelOut.textContent = `Wootton's rule (§2.3): the angle between the ellipse's major axis and the axle's image is ${a.toFixed(2)}°. It is exactly 90° for a wheel at the centre of the picture and drifts as the wheel moves to the side (Fig 13).`;
            } catch {
              wheelOut.textContent = '';
            }
          }
        }
        // Fig 8 for the first inlay, when it is straight ahead: the semi-axes of §2.2 (W5).
        const inlay = world.circles.find((c) => c.id === 'inlay-1');
        if (inlay && s.yaw === 0 && s.pitch === 0 && s.eye[0] === 0) {
          const y0 = inlay.centre[1] - s.eye[1];
          const z0 = inlay.centre[2] - s.eye[2];
          if (z0 > inlay.radius) {
            const e = circleImage(inlay.radius, y0, z0, s.d);
            circleTex.push(
              `\\text{§2.2 (Fig 8): } a = \\tfrac{r d}{\\sqrt{z_0^2 - r^2}} = ${texNumber(e.a, 4)},\\ b = \\tfrac{r |y_0| d}{z_0^2 - r^2} = ${texNumber(e.b, 4)},\\ c = ${texNumber(e.c, 4)},\\ \\delta = ${texNumber(e.delta, 4)}`,
            );
            // Appendix 1 (W15): the half-angle of the cone of rays across the circle.
            const alpha = coneHalfAngle(inlay.radius, inlay.radius, z0);
            circleTex.push(
              `\\text{Appendix 1: } \\tan\\alpha = \\tfrac{a}{\\sqrt{z_0^2 - b^2}} = ${texNumber(Math.tan(alpha), 4)}\\ (\\alpha = ${texNumber(alpha / DEG, 2)}^\\circ) = a/d\\ \\text{of §2.2}`,
            );
            drawFig8(layers.extra, e, inlay.radius, y0, z0, s.d, X, Y, fig8Step);
          }
        }
      }
      timingEnd('picture-redraw', started);
      renderMath(
        circleOut,
        circleTex.length
          ? `\\begin{array}{l} ${circleTex.join(' \\\\ ')} \\end{array}`
          : '\\text{Choose the arches or the wheel, in linear perspective, to see circles turn into ellipses.}',
        { display: true },
      );
      stepButton.hidden = !(s.scene === 'arches' && s.projection === 'linear');
      stepButton.textContent = `Fig 8: step ${fig8Step} of 5 — next`;
      highlight();
      drawHover();
      drawSolid();
    },
    destroy() {
      stopHover();
      stopRestore?.();
      cancelAnimationFrame(solidFrame);
      resize.disconnect();
      worldDisposer.dispose();
      solid?.dispose();
      root.remove();
    },
  };
  return panel;
}

/** Fig 8's construction, revealed step by step, for the horizontal circle straight ahead. */
function drawFig8(
  g: SVGGElement,
  e: { a: number; b: number; c: number; delta: number },
  r: number,
  y0: number,
  z0: number,
  d: number,
  X: (u: number) => number,
  Y: (v: number) => number,
  step: number,
): void {
  if (step === 0) return;
  const layer = svgEl('g', { class: 'fig8', 'data-fig8-step': step });
  const line = (u0: number, v0: number, u1: number, v1: number, cls = 'construction') =>
    layer.append(svgEl('line', { x1: X(u0), y1: Y(v0), x2: X(u1), y2: Y(v1), class: cls }));
  const near = (y0 * d) / (z0 - r);
  const far = (y0 * d) / (z0 + r);
  const wide = Math.max(e.a * 2, 0.5);
  // 1: the images of the nearest and farthest points, and the line midway: the major axis.
  line(-wide, near, wide, near);
  line(-wide, far, wide, far);
  line(-wide, e.c, wide, e.c, 'construction major');
  if (step >= 2) {
    // 2: the trapezium, the image of the enclosing square.
    const corners = [
      [-r, z0 - r],
      [r, z0 - r],
      [r, z0 + r],
      [-r, z0 + r],
    ].map(([x, z]) => [(x! * d) / z!, (y0 * d) / z!] as const);
    for (let i = 0; i < 4; i++)
      line(
        corners[i]![0],
        corners[i]![1],
        corners[(i + 1) % 4]![0],
        corners[(i + 1) % 4]![1],
        'construction trapezium',
      );
    if (step >= 5) {
      line(corners[0]![0], corners[0]![1], corners[2]![0], corners[2]![1], 'construction');
      line(corners[1]![0], corners[1]![1], corners[3]![0], corners[3]![1], 'construction');
    }
  }
  if (step >= 3) {
    // 3: the tangents from the eye give the semi-axis a either side of E.
    for (const s of [-1, 1])
      layer.append(svgEl('circle', { cx: X(s * e.a), cy: Y(e.c), r: 4, class: 'fig8-point' }));
  }
  if (step >= 4) {
    // 4: the ellipse itself.
    layer.append(
      svgEl('ellipse', {
        cx: X(0),
        cy: Y(e.c),
        rx: Math.abs(X(e.a) - X(0)),
        ry: Math.abs(Y(e.c + e.b) - Y(e.c)),
        class: 'fig8-ellipse',
      }),
    );
  }
  g.append(layer);
}

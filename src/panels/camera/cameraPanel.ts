/**
 * The `camera` panel (§2 turned round): lines drawn along edges that are parallel in the scene
 * meet at vanishing points (Eq 3), and those give back the viewer — d, yaw, pitch, roll and the
 * principal point; Eq 4 (u_g = −d²/u_b) is the two-point case on the horizon. The picture is
 * the group's own (a first try needing nothing) or a photograph opened from disk; a circle
 * lying flat gives a second, independent d (§2.2). The recovered viewer can be applied to the
 * group and exported as JSON.
 */
import type { Vec2, Vec3 } from '../../core';
import { circlePoints, clipPolylines, projectLinear } from '../../core';
import type { CameraDerived, CameraLine, LabState, SceneAxis } from '../../state';
import { SCENE_AXES, ownHalfWidth, viewerOf, worldOf, rotationOf } from '../../state';
import { renderMath } from '../../render/katex';
import { texNumber, textNumber } from '../../render/tex';
import { attempt, numberField, segmented } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, svgEl } from '../panel';
import { pictureFrame, scenePaths } from '../picture/svg';
import { cameraJson } from './cameraJson';
import type { CameraFrame } from './frame';
import { ownFrame, photoFrame } from './frame';
import type { Tool } from './lineEditor';
import { createLineEditor } from './lineEditor';
import type { Photo } from './photo';
import { closePhoto, openPhoto } from './photo';

/** A round plate lying on the floor of the boxes scene: the reference circle of the own picture. */
export const PLATE = { centre: [-0.4, -2, 4.5] as Vec3, radius: 0.6 };

const DIR_NAMES: Readonly<Record<SceneAxis, string>> = {
  x: 'x (across)',
  y: 'y (up)',
  z: 'z (ahead)',
};

export function createCameraPanel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  let photo: Photo | null = null;
  let tool: Tool = 'x';
  let overlayOn = true;
  let destroyed = false;

  const editor = createLineEditor(store, report, () => tool);

  /** The frame for what is shown, and the group's picture in it for the own picture. */
  const frameNow = (): CameraFrame =>
    photo ? photoFrame(photo.width, photo.height) : ownFrame(ownHalfWidth(st()));
  const linearState = (): LabState => ({ ...st(), projection: 'linear', stereo: 'off' });

  /** The group's scene as its viewer sees it, drawn at the camera frame's scale. */
  const drawScene = (layer: SVGGElement, f: CameraFrame): void => {
    const s = linearState();
    const world = worldOf(s, rotationOf(s));
    const pf = pictureFrame(s, world);
    const paths = scenePaths({ ...pf, k: f.k, X: f.X, Y: f.Y }, f);
    layer.replaceChildren(svgEl('path', { d: paths.horizon, class: 'horizon' }));
    for (const l of paths.lines)
      layer.append(
        svgEl('path', { d: l.d, stroke: l.color, 'stroke-width': l.width, fill: 'none' }),
      );
    if (s.scene === 'boxes') {
      const pts = platePoints(s);
      if (pts.length)
        layer.append(
          svgEl('path', {
            d:
              pts
                .map((p, i) => `${i ? 'L' : 'M'}${f.X(p[0]).toFixed(2)},${f.Y(p[1]).toFixed(2)}`)
                .join('') + 'Z',
            class: 'plate',
          }),
        );
    }
  };

  /** The plate's image in the group's own picture (empty if any of it is behind the eye). */
  const platePoints = (s: LabState, count = 96): Vec2[] => {
    const { toView } = viewerOf(s);
    const out: Vec2[] = [];
    for (const p of circlePoints(PLATE.centre, [0, 1, 0], PLATE.radius, 0, 2 * Math.PI, count)) {
      const q = projectLinear(toView(p), s.d);
      if (!q) return [];
      out.push(q);
    }
    return out;
  };

  // --- Controls -------------------------------------------------------------------------
  const toolControl = segmented<Tool>({
    label: 'A drag on the picture draws',
    name: 'camera-tool',
    options: [
      ['x', 'an x line'],
      ['y', 'a y line'],
      ['z', 'a z line'],
      ['circle', 'circle points'],
    ],
    get: () => tool,
    set: (t) => {
      tool = t;
      toolControl.update();
    },
    report,
  });

  const fileInput = h('input', {
    type: 'file',
    accept: 'image/*',
    class: 'visually-hidden',
    id: `camera-file-${Math.random().toString(36).slice(2)}`,
    'data-camera-file': '',
  });
  const fileLabel = h('label', { for: fileInput.id, class: 'button-like' }, 'Open a photo…');
  const photoNote = h('p', { class: 'readout-text', 'data-readout': 'camera-photo' });
  const ownButton = h(
    'button',
    { type: 'button', 'data-camera': 'own-picture' },
    'Use the group’s picture',
  );
  const overlayBox = h('input', { type: 'checkbox', id: `${fileInput.id}-overlay`, checked: '' });
  const overlayField = h(
    'div',
    { class: 'field check' },
    overlayBox,
    h('label', { for: overlayBox.id }, 'Draw the group’s scene over the photo'),
  );

  const showPhoto = async (file: File): Promise<void> => {
    try {
      const next = await openPhoto(file);
      if (destroyed) return closePhoto(next);
      closePhoto(photo);
      photo = next;
      store.setCameraHalfWidth(1);
      report(null);
      draw(true);
    } catch (e) {
      report(e instanceof Error ? e.message : String(e));
    }
  };
  fileInput.addEventListener('change', () => {
    const f = fileInput.files?.[0];
    if (f) void showPhoto(f);
    fileInput.value = '';
  });
  editor.element.addEventListener('dragover', (e) => {
    if (e.dataTransfer?.types.includes('Files')) {
      e.preventDefault();
      editor.element.classList.add('drop-target');
    }
  });
  editor.element.addEventListener('dragleave', () =>
    editor.element.classList.remove('drop-target'),
  );
  editor.element.addEventListener('drop', (e) => {
    editor.element.classList.remove('drop-target');
    const f = e.dataTransfer?.files?.[0];
    if (!f) return;
    e.preventDefault();
    void showPhoto(f);
  });
  ownButton.addEventListener('click', () => {
    closePhoto(photo);
    photo = null;
    store.setCameraHalfWidth(null);
    draw(true);
  });
  overlayBox.addEventListener('change', () => {
    overlayOn = overlayBox.checked;
    draw(true);
  });

  const act = (label: string, name: string, fn: () => void): HTMLButtonElement => {
    const b = h('button', { type: 'button', 'data-camera': name }, label);
    b.addEventListener('click', () => attempt(fn, report));
    return b;
  };

  /** Lines along a box's edges in the group's own picture, each labelled by its direction. */
  const traceBox = (name: 'green' | 'blue'): void => {
    if (photo)
      throw new RangeError('Tracing draws on the group’s own picture: close the photo first');
    if (st().scene !== 'boxes') throw new RangeError('Tracing needs the boxes scene (scene=boxes)');
    const s = linearState();
    const world = worldOf(s, rotationOf(s));
    const { toView } = viewerOf(s);
    const box = world.directions.filter((d) => d.id.startsWith(name));
    // Each box's directions are its along, across and vertical edges: x, z and y.
    const axesOfBox: readonly SceneAxis[] = ['x', 'z', 'y'];
    const colour = box[0]?.color;
    const lines: CameraLine[] = [];
    // Only what is in the frame, so that every end can be reached and seen.
    const f = frameNow();
    const inset = 8 / f.k;
    const clip = {
      minX: -f.width / 2 / f.k + inset,
      maxX: f.width / 2 / f.k - inset,
      minY: -f.height / 2 / f.k + inset,
      maxY: f.height / 2 / f.k - inset,
    };
    for (const l of world.lines) {
      if (l.color !== colour || l.points.length !== 2) continue;
      const [a, b] = l.points as [Vec3, Vec3];
      const dir: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
      const len = Math.hypot(...dir);
      const k = box.findIndex(
        (d) => Math.abs(d.dir[0] * dir[0] + d.dir[1] * dir[1] + d.dir[2] * dir[2]) > 0.999 * len,
      );
      const pa = projectLinear(toView(a), s.d);
      const pb = projectLinear(toView(b), s.d);
      if (k < 0 || !pa || !pb) continue;
      const seen = clipPolylines([[pa, pb]], clip)[0];
      if (!seen || seen.length < 2) continue;
      const [from, to] = [seen[0]!, seen[seen.length - 1]!];
      // Too short to place by hand or to give a direction.
      if (Math.hypot(to[0] - from[0], to[1] - from[1]) * f.k < 12) continue;
      lines.push({ dir: axesOfBox[k]!, from: roundPoint(from), to: roundPoint(to) });
    }
    store.setState({ lines });
  };
  const roundPoint = (p: Vec2): [number, number] => [
    Number(p[0].toPrecision(12)),
    Number(p[1].toPrecision(12)),
  ];

  /** Five points of the plate's image. */
  const tracePlate = (): void => {
    if (photo)
      throw new RangeError('The plate is in the group’s own picture: close the photo first');
    if (st().scene !== 'boxes')
      throw new RangeError('The plate stands in the boxes scene (scene=boxes)');
    const pts = platePoints(linearState(), 100);
    if (!pts.length) throw new RangeError('The plate is behind the eye: turn the viewer to see it');
    const five = [3, 23, 43, 63, 83].map((i) => pts[i]!);
    store.setState({ circle: five.flatMap(roundPoint) });
  };

  /** Every line's ends moved by up to ±0.4 % of the frame's half-width: hand-drawn lines. */
  const shake = (): void => {
    const hw = frameNow().halfWidth;
    let seed = 12345 + st().lines.length;
    const rand = (): number => {
      seed = (seed * 16807) % 2147483647;
      return (seed / 2147483647 - 0.5) * 0.008 * hw;
    };
    store.setState({
      lines: st().lines.map((l) => ({
        ...l,
        from: roundPoint([l.from[0] + rand(), l.from[1] + rand()]),
        to: roundPoint([l.to[0] + rand(), l.to[1] + rand()]),
      })),
    });
  };

  const addLine = (dir: SceneAxis): void => {
    const f = frameNow();
    const n = st().lines.filter((l) => l.dir === dir).length;
    const off = ((n % 5) - 2) * 0.15 * f.halfHeight;
    const w = 0.3 * f.halfWidth;
    const ends: Record<SceneAxis, [Vec2, Vec2]> = {
      x: [
        [-w, off],
        [w, off + 0.02],
      ],
      y: [
        [off, -w],
        [off + 0.02, w],
      ],
      z: [
        [-w, off - 0.1],
        [w, off + 0.1],
      ],
    };
    const [from, to] = ends[dir];
    store.setState({ lines: [...st().lines, { dir, from: roundPoint(from), to: roundPoint(to) }] });
  };

  const applyButton = act('Apply to the viewer', 'apply', () => {
    const c = store.derived.camera;
    if (c.d === null || c.yaw === null || c.pitch === null)
      throw new RangeError(c.problem ?? 'No viewer recovered yet');
    const extra = photo ? { fov: Math.min(170, c.fov ?? st().fov) } : {};
    store.setState({ yaw: c.yaw, pitch: c.pitch, d: c.d, ...extra });
  });
  const exportButton = act('Download the camera (JSON)', 'export', () => {
    const c = store.derived.camera;
    if (c.d === null || c.yaw === null || c.pitch === null || c.roll === null)
      throw new RangeError(c.problem ?? 'No viewer recovered yet');
    const f = frameNow();
    const json = cameraJson(
      { d: c.d, yaw: c.yaw, pitch: c.pitch, roll: c.roll, principal: c.principal },
      f,
      photo ? 'half-widths of the photo' : 'picture units of Eq 1',
    );
    const blob = new Blob([JSON.stringify(json, null, 2) + '\n'], { type: 'application/json' });
    const a = h('a', { href: URL.createObjectURL(blob), download: 'camera.json' });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  });

  const principalFields = [0, 1].map((i) =>
    numberField({
      label: i ? 'principal v' : 'principal u',
      name: `principal-${i}`,
      get: () => store.derived.camera.principal[i]!,
      set: (x) => {
        const p = store.derived.camera.principal;
        store.setState({ principal: i ? `${p[0]},${x}` : `${x},${p[1]}` });
      },
      format: (x) => textNumber(x, 4),
      slider: { min: -1, max: 1, step: 0.001 },
    }),
  );
  const principalBox = h('div', { class: 'row2' }, ...principalFields.map((f) => f.element));
  const centreButton = act('At the centre', 'principal-centre', () =>
    store.setState({ principal: 'centre' }),
  );

  // --- Readouts -------------------------------------------------------------------------
  const dirTable = h('table', { class: 'camera-directions', 'data-readout': 'camera-directions' });
  const viewerList = h('dl', { class: 'camera-viewer', 'data-readout': 'camera-viewer' });
  const eq4 = h('div', { class: 'math', 'data-readout': 'camera-eq4' });
  const problem = h('p', {
    class: 'readout-text camera-problem',
    'data-readout': 'camera-problem',
  });
  const circleNote = h('p', { class: 'readout-text', 'data-readout': 'camera-circle' });
  const lineList = h('ol', { class: 'camera-lines', 'data-readout': 'camera-lines' });

  const root = h(
    'div',
    { class: 'panel camera-panel' },
    h(
      'header',
      { class: 'panel-head' },
      h('h2', {}, 'The viewer recovered from a picture (§2 turned round)'),
    ),
    h(
      'p',
      { class: 'lead' },
      'Draw lines along edges that are parallel in the scene. Each family meets at its vanishing point (Eq 3), and two or three of those give back where the viewer looked and how far the picture plane was (Eq 4). Start with the group’s own picture, or open a photo: it stays in your browser.',
    ),
    h(
      'div',
      { class: 'buttons presets' },
      act('Trace the green box', 'trace-green', () => traceBox('green')),
      act('Trace the blue box', 'trace-blue', () => traceBox('blue')),
      act('Place the plate’s five points', 'trace-plate', tracePlate),
      act('Shake the lines a little', 'shake', shake),
      act('Clear', 'clear', () => store.setState({ lines: [], circle: [] })),
    ),
    h('div', { class: 'buttons photo-buttons' }, fileLabel, fileInput, ownButton),
    photoNote,
    overlayField,
    h(
      'div',
      { class: 'tool-row' },
      h('span', { class: 'tool-label', 'aria-hidden': 'true' }, 'A drag on the picture draws'),
      toolControl.element,
    ),
    editor.element,
    h(
      'p',
      { class: 'hint' },
      'Drag a line’s ends (a loupe shows what is under them); click a line to change its direction. From the keyboard: Tab to an end, then the arrow keys (Shift: farther, Alt: finer), x / y / z for the direction, Delete to remove it.',
    ),
    h(
      'div',
      { class: 'buttons' },
      act('Add an x line', 'add-x', () => addLine('x')),
      act('Add a y line', 'add-y', () => addLine('y')),
      act('Add a z line', 'add-z', () => addLine('z')),
    ),
    problem,
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'The vanishing points (Eq 3), in least squares'),
      dirTable,
      lineList,
    ),
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'The viewer'),
      viewerList,
      eq4,
      h('div', { class: 'buttons' }, applyButton, exportButton),
      h(
        'p',
        { class: 'hint' },
        'The group’s viewer has no roll and keeps its eye: applying sets its yaw, pitch and d (and, for a photo, the field of view that frames it).',
      ),
    ),
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'The principal point'),
      h(
        'p',
        { class: 'readout-text' },
        'With three directions it is the orthocentre of their vanishing points’ triangle; with two it is assumed, at the centre unless you move it.',
      ),
      principalBox,
      h('div', { class: 'buttons' }, centreButton),
    ),
    h(
      'section',
      { class: 'readout' },
      h('h3', {}, 'A second d, from a circle lying flat (§2.2)'),
      h(
        'p',
        { class: 'readout-text' },
        'Choose “circle points” and click five points on the image of a circle lying flat (or place the plate’s). The ellipse through them meets the horizon at two complex points, where (u − p_u)² + (v − p_v)² = −d²: a d that owes nothing to right angles.',
      ),
      circleNote,
    ),
  );
  container.append(root);

  // --- Drawing -----------------------------------------------------------------------------
  const fmt = (x: number | null, digits = 4): string => (x === null ? '—' : textNumber(x, digits));

  const showDirections = (c: CameraDerived): void => {
    const rows = SCENE_AXES.map((a) => {
      const n = st().lines.filter((l) => l.dir === a).length;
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
    const flagged = st()
      .lines.map((l, i) => ({ l, i }))
      .filter(({ i }) => c.flagged[i]);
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

  const showViewer = (c: CameraDerived): void => {
    const item = (dt: string, dd: string, key: string) => [
      h('dt', {}, dt),
      h('dd', { 'data-camera-value': key }, dd),
    ];
    const deg = (x: number | null) => (x === null ? '—' : `${textNumber(x, 3)}°`);
    viewerList.replaceChildren(
      ...item('d', fmt(c.d, 5) + (photo && c.d !== null ? ' half-widths' : ''), 'd'),
      ...item('yaw', deg(c.yaw), 'yaw'),
      ...item('pitch', deg(c.pitch), 'pitch'),
      ...item('roll', deg(c.roll), 'roll'),
      ...item('principal point', `(${fmt(c.principal[0])}, ${fmt(c.principal[1])})`, 'principal'),
      ...item('horizontal field of view', deg(c.fov), 'fov'),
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
    const ok = c.d !== null;
    applyButton.disabled = !ok;
    exportButton.disabled = !ok;
    problem.textContent = c.problem ?? '';
    problem.hidden = !c.problem;
    problem.classList.toggle('camera-problem', st().lines.length > 0);
    const computed = SCENE_AXES.every((a) => c.vanishingPoints[a]);
    for (const el of principalBox.querySelectorAll('input')) el.disabled = computed;
    centreButton.disabled = computed;
    const cd = c.circle;
    circleNote.textContent =
      cd.d !== null
        ? `From the circle: d = ${fmt(cd.d, 5)}${c.d !== null ? `, beside the vanishing points’ d = ${fmt(c.d, 5)} (they differ by ${textNumber(Math.abs(cd.d - c.d), 3)})` : ''}. How far the five points are from a circle seen in perspective: ${textNumber(cd.residual!, 2)}.`
        : (cd.problem ?? 'No circle points yet.');
  };

  const draw = (pictureChanged: boolean): void => {
    const f = frameNow();
    const c = store.derived.camera;
    if (pictureChanged) {
      if (photo) {
        editor.pictureLayer.replaceChildren(
          svgEl('image', {
            href: photo.url,
            x: 0,
            y: 0,
            width: f.width,
            height: f.height,
            preserveAspectRatio: 'none',
            'data-photo': photo.name,
          }),
        );
        photoNote.textContent = `${photo.name}: ${photo.width} × ${photo.height} pixels as shown${photo.orientation !== 1 ? ` (turned upright by its EXIF orientation, ${photo.orientation})` : ''}. The centre is (0, 0), v points up and half the width is 1 unit, so d comes out in half-widths and the horizontal field of view is 2·atan(1/d). The photo stays in this browser: it is not in the link and is sent nowhere.`;
      } else {
        drawScene(editor.pictureLayer, f);
        photoNote.textContent = `The group’s own picture: coordinates of Eq 1 (the line of sight at (0, 0), v up, units of the picture plane at d = ${textNumber(st().d, 4)}).${st().scene === 'boxes' ? ' The dashed ring is a round plate lying on the floor, for the circle.' : ''}`;
      }
    }
    editor.overlayLayer.replaceChildren();
    overlayField.hidden = !photo;
    ownButton.hidden = !photo;
    if (photo && overlayOn) {
      const g = svgEl('g', {
        transform: `translate(${(f.k * c.principal[0]).toFixed(2)} ${(-f.k * c.principal[1]).toFixed(2)}) rotate(${(c.roll ?? 0).toFixed(4)} ${f.width / 2} ${f.height / 2})`,
      });
      drawScene(g, f);
      editor.overlayLayer.append(g);
    }
    editor.update(f, c);
    showDirections(c);
    showViewer(c);
    toolControl.update();
    principalFields.forEach((p) => p.update());
  };

  const pictureGate = changeGate(() => {
    const s = st();
    return [s.scene, s.eye, s.yaw, s.pitch, s.d, s.fov, s.wheel, s.scene === 't' ? s.quat : 0];
  });
  const mine = changeGate(() => {
    const s = st();
    return [s.lines, s.principal, s.circle, s.scene, s.eye, s.yaw, s.pitch, s.d, s.fov];
  });
  return {
    update() {
      const picture = pictureGate();
      if (!mine() && !picture) return;
      draw(picture);
    },
    destroy() {
      destroyed = true;
      closePhoto(photo);
      store.setCameraHalfWidth(null);
      editor.destroy();
      root.remove();
    },
  };
}

/**
 * The `camera` panel (§2 turned round): lines drawn along edges that are parallel in the scene
 * meet at vanishing points (Eq 3), and those give back the viewer — d, yaw, pitch, roll and the
 * principal point; Eq 4 (u_g = −d²/u_b) is the two-point case on the horizon. The picture is
 * the group's own (a first try needing nothing) or a photograph opened from disk; a circle
 * lying flat gives a second, independent d (§2.2). The recovered viewer can be applied to the
 * group and exported as JSON.
 */
import { fovFrom35mm } from '../../core';
import type { CameraDerived, LabState, SceneAxis } from '../../state';
import { SCENE_AXES, ownHalfWidth } from '../../state';
import { trackDue } from '../../render/settle';
import { textNumber } from '../../render/tex';
import { attempt, numberField, segmented } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary, svgEl } from '../panel';
import { degrees, spoken } from '../words';
import { download } from '../worksheet';
import { cameraJson } from './cameraJson';
import type { CameraFrame } from './frame';
import { ownFrame, photoFrame } from './frame';
import type { Tool } from './lineEditor';
import { createCameraReadouts } from './cameraReadouts';
import { createLineEditor } from './lineEditor';
import { createLensSection } from './lensSection';
import { drawOwnPicture, lineToAdd, platePicks, shaken, traceBox } from './ownPicture';
import type { Photo } from './photo';
import { PhotoError, closePhoto, openPhoto, shownName } from './photo';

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
      editor.endTrace();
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

  // The latest photo chosen wins: one chosen before it that decodes later is dropped. A photo
  // being decoded is work due (settle.ts).
  let choosing = 0;
  let decoding = 0;
  const untrackDecoding = trackDue(() => decoding > 0);
  const showPhoto = async (file: File): Promise<void> => {
    const ticket = ++choosing;
    decoding++;
    try {
      const next = await openPhoto(file);
      if (destroyed || ticket !== choosing) return closePhoto(next);
      closePhoto(photo);
      photo = next;
      store.setCameraHalfWidth(1);
      report(null);
      draw(true);
    } catch (e) {
      if (!(e instanceof PhotoError)) throw e;
      if (ticket === choosing) report(e.message);
    } finally {
      decoding--;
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

  const ownOnly = (what: string): void => {
    if (photo) throw new RangeError(`${what} the group’s own picture: close the photo first`);
  };
  const traceBoxLines = (name: 'green' | 'blue'): void => {
    ownOnly('Tracing draws on');
    store.setState({ lines: traceBox(st(), frameNow(), name) });
  };
  const tracePlate = (): void => {
    ownOnly('The plate is in');
    store.setState({ circle: platePicks(st()) });
  };
  const shake = (): void =>
    void store.setState({ lines: shaken(st().lines, frameNow().halfWidth) });
  const addLine = (dir: SceneAxis): void =>
    void store.setState({ lines: [...st().lines, lineToAdd(dir, st().lines, frameNow())] });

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
    download('camera.json', `${JSON.stringify(json, null, 2)}\n`, 'application/json');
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

  const readouts = createCameraReadouts();
  const { dirTable, lineList, viewerList, eq4, problem, warnings, circleNote } = readouts;
  const lens = createLensSection(store, report, (on) => editor.showCorrected(on));

  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel camera-panel' },
    summary.element,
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
      act('Trace the green box', 'trace-green', () => traceBoxLines('green')),
      act('Trace the blue box', 'trace-blue', () => traceBoxLines('blue')),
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
      'Drag a line’s points (a loupe shows what is under them); click a line to change its direction. Click along an edge to trace a line of many points, and click a line’s point to go on adding points to it; Enter or Escape ends it. From the keyboard: Tab to a point, then the arrow keys (Shift: farther, Alt: finer), + for a point beside it, x / y / z for the direction, Delete to remove it.',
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
      warnings,
      eq4,
      h('div', { class: 'buttons' }, applyButton, exportButton),
      h(
        'p',
        { class: 'hint' },
        'The group’s viewer has no roll and keeps its eye: applying sets its yaw, pitch and d (and, for a photo, the field of view that frames it).',
      ),
    ),
    lens.element,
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
  /** What depends on whether a viewer was recovered: the buttons and the principal point's fields. */
  const showState = (c: CameraDerived): void => {
    const ok = c.d !== null;
    applyButton.disabled = !ok;
    exportButton.disabled = !ok;
    const computed = SCENE_AXES.every((a) => c.vanishingPoints[a]);
    for (const el of principalBox.querySelectorAll('input')) el.disabled = computed;
    centreButton.disabled = computed;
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
        photoNote.textContent = `${shownName(photo.name)}: ${photo.width} × ${photo.height} pixels as shown${photo.orientation !== 1 ? ` (turned upright by its EXIF orientation, ${photo.orientation})` : ''}${photo.warnings.length ? `; ${photo.warnings.join('; ')}` : ''}. The centre is (0, 0), v points up and half the width is 1 unit, so d comes out in half-widths and the horizontal field of view is 2·atan(1/d). The photo stays in this browser: it is not in the link and is sent nowhere.`;
      } else {
        drawOwnPicture(editor.pictureLayer, st(), f);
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
      drawOwnPicture(g, st(), f);
      editor.overlayLayer.append(g);
    }
    editor.update(f, c);
    readouts.show(
      c,
      st().lines,
      photo !== null,
      photo?.focal35
        ? {
            focal35: photo.focal35,
            fov: (fovFrom35mm(photo.focal35, photo.width, photo.height) * 180) / Math.PI,
          }
        : null,
    );
    lens.update(c);
    showState(c);
    summary.say(
      c.d === null || c.yaw === null || c.pitch === null || c.roll === null
        ? (c.problem ?? '')
        : `${st().lines.length} lines give d ${spoken(c.d, 3)}, yaw ${degrees(c.yaw)}, pitch ${degrees(c.pitch)}, roll ${degrees(c.roll)}.`,
    );
    toolControl.update();
    principalFields.forEach((p) => p.update());
  };

  const pictureGate = changeGate(store, ['world', 'viewer']);
  const mine = changeGate(store, ['photo', 'world', 'viewer']);
  return {
    update() {
      const picture = pictureGate();
      if (!mine() && !picture) return;
      draw(picture);
    },
    destroy() {
      destroyed = true;
      untrackDecoding();
      summary.destroy();
      closePhoto(photo);
      store.setCameraHalfWidth(null);
      editor.destroy();
      root.remove();
    },
  };
}

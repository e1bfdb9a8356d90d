/**
 * The `scene` panel (§2, Fig 1, 5): the 3-D world seen from outside — the eye, the picture
 * plane, the viewer's horizon, the scene, and Dürer's strings from Table 1's corners. Drag to
 * orbit; drag the black eye to move the viewer (Shift: up and down), the green aim to turn and
 * tilt, the blue centre of the pane to change d. Keys: W A S D move, R F up and down, arrows turn
 * and tilt, [ ] change d.
 */
import type { Vector2 } from 'three';
import { Mesh, MeshBasicMaterial, Plane, Raycaster, SphereGeometry, Vector3 } from 'three';
import type { Vec3 } from '../../core';
import { directionFromViewer, figure6Boxes } from '../../core';
import type { LabState } from '../../state';
import { worldOf } from '../../state';
import { Disposer } from '../../render/axes';
import { createViewerRig } from '../../render/viewerRig';
import { createSphereSection } from './sphereSection';
import { View3D } from '../../render/view3d';
import { nearestHandle, pointerNdc } from '../../render/viewDrags';
import { createWorldMeshes, toThree } from '../../render/worldMeshes';
import { boardKey, createBoardMeshes } from '../../render/boardScene';
import { attempt } from '../controls';
import type { Panel, PanelContext } from '../panel';
import { changeGate, h, liveSummary } from '../panel';
import { sentence, viewerWords } from '../words';
import { renderMath } from '../../render/katex';
import { texNumber, textNumber } from '../../render/tex';
import { pictureExtent } from '../picture/svg';
import { DEG } from '../../core/units';
import { VIEW_CAMERAS } from '../viewCameras';

export function createScenePanel({ store, container, report }: PanelContext): Panel {
  const st = (): LabState => store.state;
  const view = new View3D({
    label: 'The scene from outside: the eye, the picture plane and the world',
    keys: 'Move the eye: W and S forward and back, A and D left and right, R and F up and down (Shift: 1 metre, else a quarter). Aim: arrow keys turn the view 5 degrees. The pane: [ and ] move the picture plane nearer or farther.',
    cameraPosition: VIEW_CAMERAS.scene.position,
    fov: VIEW_CAMERAS.scene.fov,
  });
  view.controls.target.set(...VIEW_CAMERAS.scene.target);
  view.controls.maxDistance = 80;
  view.controls.update();
  const rig = createViewerRig();
  view.scene.add(rig.group);
  // §1's glass sphere round the eye, on request, with the sphere unrolled beside the view.
  const sphere = createSphereSection(store, () => view.requestDraw());
  view.scene.add(sphere.group);
  // The corner the learner points at (in any panel of the group) is marked here too.
  const hotMarker = new Mesh(
    new SphereGeometry(0.13, 16, 12),
    new MeshBasicMaterial({ color: '#ffb300' }),
  );
  hotMarker.visible = false;
  view.scene.add(hotMarker);
  const stopHover = store.onHover(() => view.requestDraw());
  // The projective panel's board, while one of the group shows it (§1, Fig 4).
  const stopBoard = store.onBoard(() => view.requestDraw());
  let boardKeyNow = '';
  let boardGroup: ReturnType<typeof createBoardMeshes> | null = null;
  let boardDisposer = new Disposer();
  const drawBoard = (s: LabState): void => {
    const key = store.boardShown ? boardKey(s) : '';
    if (key === boardKeyNow) return;
    boardKeyNow = key;
    if (boardGroup) view.scene.remove(boardGroup);
    boardDisposer.dispose();
    boardDisposer = new Disposer();
    boardGroup = key ? createBoardMeshes(s, boardDisposer) : null;
    if (boardGroup) view.scene.add(boardGroup);
    view.canvas.dataset.board = key ? 'shown' : '';
  };
  let disposer = new Disposer();
  let worldKey = '';
  let world: ReturnType<typeof worldOf> | null = null;
  let worldGroup: ReturnType<typeof createWorldMeshes> | null = null;

  view.beforeDraw = () => {
    const s = st();
    const key = `${s.scene}/${s.wheel.join(',')}/${s.scene === 't' ? store.derived.quat.join(',') : ''}`;
    if (key !== worldKey || !world) {
      worldKey = key;
      world = worldOf(s, store.derived.quat);
      if (worldGroup) view.scene.remove(worldGroup);
      disposer.dispose();
      disposer = new Disposer();
      worldGroup = createWorldMeshes(world, s.scene, disposer);
      view.scene.add(worldGroup);
    }
    const half = Math.min(pictureExtent({ ...s, projection: 'linear', d: 1 }), 3) * s.d;
    rig.update({
      eye: s.eye as Vec3,
      yaw: s.yaw * DEG,
      pitch: s.pitch * DEG,
      d: s.d,
      halfWidth: half,
      strings: world.corners.map((c) => c.p),
      eyes: s.stereo === 'off' ? null : (store.derived.stereo as { left: Vec3; right: Vec3 }),
    });
    sphere.beforeDraw(s, world);
    drawBoard(s);
    const hot = world.corners.find((c) => c.id === store.hover);
    hotMarker.visible = !!hot;
    if (hot) hotMarker.position.copy(toThree(hot.p));
    view.canvas.dataset.hot = store.hover ?? '';
    if (view.canvas.dataset.wantAnchors !== undefined) {
      // For tests and automation: where the handles are on the canvas (CSS px).
      view.scene.updateMatrixWorld(true);
      const at = (m: typeof rig.eyeHandle): [number, number] => {
        const p = m.getWorldPosition(new Vector3()).project(view.camera);
        return [
          ((p.x + 1) / 2) * view.canvas.clientWidth,
          ((1 - p.y) / 2) * view.canvas.clientHeight,
        ];
      };
      view.canvas.dataset.handles = JSON.stringify({
        eye: at(rig.eyeHandle),
        aim: at(rig.aimHandle),
        pane: at(rig.paneHandle),
      });
    }
  };

  // Handles.
  const raycaster = new Raycaster();
  type Drag = {
    kind: 'eye' | 'aim' | 'pane';
    plane: Plane;
    vertical: boolean;
    before: Pick<LabState, 'eye' | 'yaw' | 'pitch' | 'd'>;
  };
  const ndc = (e: PointerEvent): Vector2 => pointerNdc(view.canvas, e);
  const onDown = (e: PointerEvent, held = false): Drag | null => {
    const hit = nearestHandle(view.canvas, view.camera, e, [
      rig.eyeHandle,
      rig.aimHandle,
      rig.paneHandle,
    ]);
    if (!hit) return null;
    const kind = hit.name as Drag['kind'];
    const centre = hit.getWorldPosition(new Vector3());
    const s = st();
    const eye = toThree(s.eye as Vec3);
    const camDir = view.camera.getWorldDirection(new Vector3());
    let plane: Plane;
    // Shift with a mouse, a press-and-hold with a finger: the eye goes up and down.
    const vertical = kind === 'eye' && (e.shiftKey || held);
    if (kind === 'eye' && !vertical)
      plane = new Plane().setFromNormalAndCoplanarPoint(new Vector3(0, 1, 0), eye);
    else plane = new Plane().setFromNormalAndCoplanarPoint(camDir.clone().negate(), centre);
    return { kind, plane, vertical, before: { eye: s.eye, yaw: s.yaw, pitch: s.pitch, d: s.d } };
  };
  const onMove = (e: PointerEvent, drag: Drag): void => {
    raycaster.setFromCamera(ndc(e), view.camera);
    const p = raycaster.ray.intersectPlane(drag.plane, new Vector3());
    if (!p) return;
    const s = st();
    const a: Vec3 = [p.x, p.y, -p.z]; // back to the article's frame
    if (drag.kind === 'eye') {
      const eye: Vec3 = drag.vertical ? [s.eye[0], a[1], s.eye[2]] : [a[0], s.eye[1], a[2]];
      attempt(
        () => store.setState({ eye: eye.map((x) => Number(x.toFixed(4))) as unknown as Vec3 }),
        report,
      );
    } else if (drag.kind === 'aim') {
      const v = [a[0] - s.eye[0], a[1] - s.eye[1], a[2] - s.eye[2]];
      const yaw = Math.atan2(v[0]!, v[2]!) / DEG;
      const pitch = Math.atan2(v[1]!, Math.hypot(v[0]!, v[2]!)) / DEG;
      attempt(
        () =>
          store.setState({
            yaw: Number(yaw.toFixed(3)),
            pitch: Number(Math.max(-89, Math.min(89, pitch)).toFixed(3)),
          }),
        report,
      );
    } else {
      const sight = directionFromViewer([0, 0, 1], s.yaw * DEG, s.pitch * DEG);
      const along =
        (a[0] - s.eye[0]) * sight[0] + (a[1] - s.eye[1]) * sight[1] + (a[2] - s.eye[2]) * sight[2];
      attempt(
        () => store.setState({ d: Number(Math.max(0.1, Math.min(20, along)).toFixed(4)) }),
        report,
      );
    }
  };
  const stopDrag = view.onDrag<Drag>({
    start: onDown,
    move: onMove,
    cancel: (drag) => attempt(() => store.setState(drag.before), report),
  });
  view.canvas.addEventListener('keydown', (e) => {
    const s = st();
    const step = e.shiftKey ? 1 : 0.25;
    const fwd = directionFromViewer([0, 0, 1], s.yaw * DEG, 0);
    const right = directionFromViewer([1, 0, 0], s.yaw * DEG, 0);
    const move = (v: Vec3, k: number) =>
      store.setState({
        eye: s.eye.map((x, i) => Number((x + k * v[i]!).toFixed(4))) as unknown as Vec3,
      });
    const actions: Record<string, () => void> = {
      w: () => move(fwd, step),
      s: () => move(fwd, -step),
      a: () => move(right, -step),
      d: () => move(right, step),
      r: () => move([0, 1, 0], step),
      f: () => move([0, 1, 0], -step),
      ArrowLeft: () => store.setState({ yaw: s.yaw - 5 }),
      ArrowRight: () => store.setState({ yaw: s.yaw + 5 }),
      ArrowUp: () => store.setState({ pitch: Math.min(90, s.pitch + 5) }),
      ArrowDown: () => store.setState({ pitch: Math.max(-90, s.pitch - 5) }),
      '[': () => store.setState({ d: Math.max(0.1, Number((s.d - 0.1).toFixed(4))) }),
      ']': () => store.setState({ d: Number((s.d + 0.1).toFixed(4)) }),
    };
    const act = actions[e.key.length === 1 ? e.key.toLowerCase() : e.key];
    if (act) {
      e.preventDefault();
      attempt(act, report);
    }
  });

  const readout = h('p', { class: 'hint', 'data-readout': 'viewer' });
  const viewerMath = h('div', { class: 'math', 'data-readout': 'viewer-math' });
  // W4: the three boxes of Fig 6, measured from the core's own scene.
  const boxesList = h(
    'section',
    { class: 'readout', 'data-readout': 'boxes' },
    h('h3', {}, 'The three boxes of Fig 6 (§2.1, W4)'),
    h(
      'ul',
      { class: 'boxes-list' },
      ...figure6Boxes().map((b) => {
        const [a, p1, p2] = b.corners as [Vec3, Vec3, Vec3];
        const len = Math.hypot(p1[0] - a[0], p1[2] - a[2]);
        const wid = Math.hypot(p2[0] - p1[0], p2[2] - p1[2]);
        const tall = a[1] - b.corners[4]![1];
        const turn = Math.abs((Math.atan2(p1[2] - a[2], p1[0] - a[0]) * 180) / Math.PI);
        const turned = Math.min(turn, 180 - turn);
        const n = (x: number) => textNumber(x, 3).replace(/\.?0+$/, '');
        return h(
          'li',
          { 'data-box': b.name },
          `${b.name}: a ${n(len)} m × ${n(wid)} m top at y = ${n(a[1])}, ${n(tall)} m tall, ${turned < 1e-9 ? 'square to the view (one vanishing point)' : `turned ${n(turned)}° (two vanishing points)`}, a top corner at (${n(a[0])}, ${n(a[1])}, ${n(a[2])})`,
        );
      }),
    ),
  );
  const summary = liveSummary(() => root);
  const root = h(
    'div',
    { class: 'panel scene-panel' },
    summary.element,
    h(
      'header',
      { class: 'panel-head' },
      h('h2', {}, 'The scene, the eye and the picture plane (§2, Fig 5)'),
    ),
    view.element,
    h(
      'p',
      { class: 'hint' },
      'Drag empty space to orbit. Drag the black eye to move the viewer (Shift, or a finger held still first: up and down), the green ball to turn and tilt, the blue centre of the pane to change d. Keys: W A S D move, R F up and down, arrows turn and tilt, [ and ] change d. The red strings run from Table 1’s corners to the eye (Dürer’s string, Fig 1).',
    ),
    readout,
    sphere.field,
    sphere.section,
    boxesList,
    h('h3', {}, 'From the scene to the picture: into the viewer’s frame, then Eq 1'),
    viewerMath,
  );
  container.append(root);

  // `figure`: the projective panel's board, drawn here while that panel shows it.
  const mine = changeGate(store, ['world', 'viewer', 'map', 'stereo', 'figure']);
  return {
    update() {
      if (!mine()) return;
      const s = st();
      boxesList.hidden = s.scene !== 'boxes';
      const eyes = store.derived.stereo;
      readout.textContent = `Eye at (${s.eye.map((x) => x.toFixed(2)).join(', ')}), turned ${s.yaw.toFixed(1)}°, looking up ${s.pitch.toFixed(1)}°, picture plane at d = ${s.d}.${
        s.stereo === 'off'
          ? ''
          : ` Two eyes (§1), ${(s.separation * 100).toFixed(1)} cm apart: the left at (${eyes.left.map((x) => x.toFixed(3)).join(', ')}) with red strings, the right at (${eyes.right.map((x) => x.toFixed(3)).join(', ')}) with cyan ones.`
      }`;
      // §2, Eq 1 and 5: a point P is first taken into the viewer's frame, then projected.
      const moved = `P' = R_{\\text{up}}(${texNumber(s.pitch, 1)}^\\circ)\\,R_{\\text{turn}}(${texNumber(s.yaw, 1)}^\\circ)\\,\\bigl(P - (${s.eye.map((x) => texNumber(x, 2)).join(',\\,')})\\bigr)`;
      const eq1 = `(u, v) = \\tfrac{${texNumber(s.d, 2)}}{z'}\\,(x', y')`;
      renderMath(
        viewerMath,
        [
          `${moved},\\qquad ${eq1}`,
          `\\begin{gathered} ${moved} \\\\ ${eq1} \\end{gathered}`,
          `\\begin{aligned} P' &= R_{\\text{up}}(${texNumber(s.pitch, 1)}^\\circ)\\,R_{\\text{turn}}(${texNumber(s.yaw, 1)}^\\circ) \\\\ &\\quad\\bigl(P - (${s.eye.map((x) => texNumber(x, 2)).join(',\\,')})\\bigr) \\\\ (u, v) &= \\tfrac{${texNumber(s.d, 2)}}{z'}\\,(x', y') \\end{aligned}`,
        ],
        { display: true },
      );
      sphere.update(s);
      const words = viewerWords(s);
      view.describe(words);
      summary.say(`${sentence(words)}.`);
      view.requestDraw();
    },
    destroy() {
      summary.destroy();
      stopHover();
      stopBoard();
      boardDisposer.dispose();
      hotMarker.geometry.dispose();
      (hotMarker.material as MeshBasicMaterial).dispose();
      stopDrag();
      if (worldGroup) view.scene.remove(worldGroup);
      disposer.dispose();
      rig.dispose();
      sphere.dispose();
      view.destroy();
      root.remove();
    },
  };
}

/**
 * The rotation panel's 3-D view: drag the t to turn it (arcball), drag empty space to orbit the
 * view; the keyboard does both (arrows turn the t, Shift + arrows orbit, + and − zoom).
 */
import { Quaternion, Raycaster, Vector2, Vector3 } from 'three';
import type { Quat } from '../../core';
import { quatMultiply, quatNormalize } from '../../core';
import type { LabStore } from '../../state';
import { inputForRotation, rotationKeys } from '../../state';
import { arcballTurn, toBall } from '../../render/arcball';
import { createRotationScene } from '../../render/rotationScene';
import { View3D } from '../../render/view3d';
import { grabRadius } from '../../render/fingers';
import { nearestHandle, pickNear, pointerNdc, spherePoint } from '../../render/viewDrags';
import { attempt } from '../controls';
import { h } from '../panel';
import { VIEW_CAMERAS } from '../viewCameras';

const KEY_STEP = (5 * Math.PI) / 180;

export interface RotationView {
  readonly element: HTMLElement;
  readonly view: View3D;
  update(): void;
  destroy(): void;
}

/** The core quaternion of a three.js one. */
function fromThree(q: Quaternion): Quat {
  return [q.w, q.x, q.y, q.z];
}

export function createRotationView(
  store: LabStore,
  report: (m: string | null) => void,
): RotationView {
  const view = new View3D({
    label: 'The t in 3-D, turned by the rotation',
    cameraPosition: VIEW_CAMERAS.rotation.position,
    fov: VIEW_CAMERAS.rotation.fov,
    keys: 'Arrow keys turn the t about the screen’s axes; Alt + arrow keys move the rotation axis over the sphere; Shift + arrow keys orbit the view; + and − zoom.',
  });
  const scene = createRotationScene(view);
  view.beforeDraw = () => {
    scene.setRotation(store.derived.quat);
    const { axis, angle } = store.derived.axisAngle;
    const n = Math.hypot(...axis);
    scene.setAxis(
      angle === 0 && store.state.mode !== 'axis' ? null : [axis[0] / n, axis[1] / n, axis[2] / n],
    );
    if (view.canvas.dataset.wantAnchors !== undefined) {
      // For tests and automation: where the axis handle is on the canvas (CSS px).
      view.scene.updateMatrixWorld(true);
      const p = scene.axisHandle.getWorldPosition(new Vector3()).project(view.camera);
      const toCss = (v: Vector3): [number, number] => [
        ((v.x + 1) / 2) * view.canvas.clientWidth,
        ((1 - v.y) / 2) * view.canvas.clientHeight,
      ];
      view.canvas.dataset.axisHandle = JSON.stringify(toCss(p));
      // And a point of the t that nothing covers.
      const candidates = [
        [0, 0, 0],
        [0, 0.8, 0],
        [0, -0.2, 0],
        [-0.35, 0.47, 0],
        [0.35, 0.47, 0],
      ] as const;
      for (const c of candidates) {
        const w = scene.body.localToWorld(new Vector3(...c)).project(view.camera);
        raycaster.setFromCamera(new Vector2(w.x, w.y), view.camera);
        const first = raycaster.intersectObjects([scene.body, scene.axisHandle], true)[0];
        if (first?.object.name === 't') {
          view.canvas.dataset.tAnchor = JSON.stringify(toCss(w));
          break;
        }
      }
    }
  };

  /** Applies a world-frame turn (three.js quaternion) after the current rotation. */
  const turnBy = (turn: Quaternion, from: Quat = store.derived.quat): void => {
    const next = quatNormalize(quatMultiply(fromThree(turn), from));
    attempt(() => store.setState(inputForRotation(store.state, next)), report);
  };

  // A drag that starts on the t (or its axis handle) is ours; elsewhere the view orbits.
  const raycaster = new Raycaster();
  let dragging = false;
  const pointerAt = (e: PointerEvent): Vector2 => pointerNdc(view.canvas, e);
  const hitsHandle = (e: PointerEvent): boolean =>
    nearestHandle(view.canvas, view.camera, e, [scene.axisHandle]) !== null;
  /** The point of the unit sphere under the pointer (or the nearest point of its rim). */
  const sphereUnder = (e: PointerEvent): Vector3 => {
    raycaster.setFromCamera(pointerAt(e), view.camera);
    return spherePoint(raycaster.ray);
  };
  // The t is large: a press on it, or a finger's edge on it (a third of the reach of a handle).
  const hitsT = (e: PointerEvent): boolean =>
    pickNear(
      view.canvas,
      e,
      (ndc) => {
        raycaster.setFromCamera(ndc, view.camera);
        return raycaster.intersectObject(scene.body, true).some((hit) => hit.object.name === 't')
          ? true
          : null;
      },
      grabRadius(e) / 3,
    ) === true;
  // A drag on the axis handle moves the axis over the sphere; on the t, an arcball turn.
  type Drag = ({ kind: 'axis' } | { kind: 't'; start: [number, number]; q0: Quat }) & {
    before: ReturnType<typeof rotationKeys>;
  };
  const stopDrag = view.onDrag<Drag>({
    start(e) {
      if (hitsHandle(e)) {
        dragging = true;
        return { kind: 'axis', before: rotationKeys(store.state) };
      }
      if (!hitsT(e)) return null;
      dragging = true;
      view.canvas.classList.add('dragging');
      return {
        kind: 't',
        start: toBall(view.canvas, e.clientX, e.clientY),
        q0: store.derived.quat,
        before: rotationKeys(store.state),
      };
    },
    move(e, drag) {
      if (drag.kind === 'axis') {
        const p = sphereUnder(e);
        const angle =
          store.state.mode === 'axis' ? store.state.angle : store.derived.axisAngle.angle;
        attempt(() => store.setState({ axis: [p.x, p.y, p.z], angle }), report);
      } else {
        turnBy(
          arcballTurn(view.camera, drag.start, toBall(view.canvas, e.clientX, e.clientY)),
          drag.q0,
        );
      }
    },
    end() {
      dragging = false;
      view.canvas.classList.remove('dragging');
    },
    cancel(drag) {
      dragging = false;
      view.canvas.classList.remove('dragging');
      attempt(() => store.setState(drag.before), report);
    },
  });
  const onHover = (e: PointerEvent): void => {
    if (!dragging) view.canvas.style.cursor = hitsHandle(e) || hitsT(e) ? 'grab' : 'move';
  };
  view.canvas.addEventListener('pointermove', onHover);

  const onKey = (e: KeyboardEvent): void => {
    const dirs: Record<string, [number, number]> = {
      ArrowLeft: [-1, 0],
      ArrowRight: [1, 0],
      ArrowUp: [0, 1],
      ArrowDown: [0, -1],
    };
    const d = dirs[e.key];
    if (d && e.altKey) {
      // The axis handle, from the keyboard: the axis turns over the sphere, the angle stays.
      e.preventDefault();
      const screenAxis = d[0] !== 0 ? new Vector3(0, 1, 0) : new Vector3(-1, 0, 0);
      const worldAxis = screenAxis.applyQuaternion(view.camera.quaternion).normalize();
      const { axis, angle } = store.derived.axisAngle;
      const a = new Vector3(...axis)
        .normalize()
        .applyQuaternion(new Quaternion().setFromAxisAngle(worldAxis, (d[0] || d[1]) * KEY_STEP));
      const keep = store.state.mode === 'axis' ? store.state.angle : angle;
      attempt(() => store.setState({ axis: [a.x, a.y, a.z], angle: keep }), report);
    } else if (d) {
      e.preventDefault();
      if (e.shiftKey) {
        view.orbit(-d[0] * KEY_STEP, -d[1] * KEY_STEP);
        return;
      }
      // Turn the t about the screen's up axis (left/right) or its right axis (up/down).
      const screenAxis = d[0] !== 0 ? new Vector3(0, 1, 0) : new Vector3(-1, 0, 0);
      const worldAxis = screenAxis.applyQuaternion(view.camera.quaternion).normalize();
      turnBy(new Quaternion().setFromAxisAngle(worldAxis, (d[0] || d[1]) * KEY_STEP));
    } else if (e.key === '+' || e.key === '=' || e.key === '-') {
      e.preventDefault();
      view.zoom(e.key === '-' ? 1.1 : 1 / 1.1);
    }
  };
  view.canvas.addEventListener('keydown', onKey);

  const sphereToggle = h('input', { type: 'checkbox', checked: '', 'data-field': 'sphere' });
  sphereToggle.addEventListener('change', () => {
    scene.sphere.visible = sphereToggle.checked;
    view.requestDraw();
  });
  const help = h(
    'p',
    { class: 'hint view-help' },
    'Drag the t to turn it; drag the green handle to move the rotation axis over the sphere; drag around to orbit. Keys: arrows turn the t, Alt + arrows move the axis, Shift + arrows orbit, + / − zoom. ',
    h('label', {}, sphereToggle, ' unit sphere (Fig 14)'),
  );
  const element = h('div', { class: 'rotation-view' }, view.element, help);

  return {
    element,
    view,
    update: () => view.requestDraw(),
    destroy() {
      stopDrag();
      scene.dispose();
      view.destroy();
    },
  };
}

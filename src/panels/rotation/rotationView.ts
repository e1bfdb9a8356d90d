/**
 * The rotation panel's 3-D view: drag the t to turn it (arcball), drag empty space to orbit the
 * view; the keyboard does both (arrows turn the t, Shift + arrows orbit, + and − zoom).
 */
import { Quaternion, Raycaster, Vector2, Vector3 } from 'three';
import type { Quat } from '../../core';
import { quatMultiply, quatNormalize } from '../../core';
import type { LabStore } from '../../state';
import { inputForRotation } from '../../state';
import { arcballTurn, toBall } from '../../render/arcball';
import { createRotationScene } from '../../render/rotationScene';
import { View3D } from '../../render/view3d';
import { attempt } from '../controls';
import { h } from '../panel';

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
    label: 'The t in 3-D: drag it to turn it, drag around it to orbit the view',
  });
  const scene = createRotationScene(view);
  view.beforeDraw = () => scene.setRotation(store.derived.quat);

  /** Applies a world-frame turn (three.js quaternion) after the current rotation. */
  const turnBy = (turn: Quaternion, from: Quat = store.derived.quat): void => {
    const next = quatNormalize(quatMultiply(fromThree(turn), from));
    attempt(() => store.setState(inputForRotation(store.state, next)), report);
  };

  // Arcball: a drag that starts on the t turns the t; elsewhere OrbitControls orbits the view.
  // Capture phase on the wrapper runs before OrbitControls' own listener on the canvas.
  const raycaster = new Raycaster();
  let drag: { id: number; start: [number, number]; q0: Quat } | null = null;
  const hitsT = (e: PointerEvent): boolean => {
    const r = view.canvas.getBoundingClientRect();
    const ndc = new Vector2(
      ((e.clientX - r.left) / r.width) * 2 - 1,
      -((e.clientY - r.top) / r.height) * 2 + 1,
    );
    raycaster.setFromCamera(ndc, view.camera);
    return raycaster.intersectObject(scene.body, true).some((hit) => hit.object.name === 't');
  };
  const onDown = (e: PointerEvent): void => {
    if (e.button !== 0 || !hitsT(e)) return;
    view.controls.enabled = false;
    drag = {
      id: e.pointerId,
      start: toBall(view.canvas, e.clientX, e.clientY),
      q0: store.derived.quat,
    };
    view.canvas.setPointerCapture(e.pointerId);
    view.canvas.classList.add('dragging');
  };
  const onMove = (e: PointerEvent): void => {
    if (!drag || e.pointerId !== drag.id) return;
    turnBy(
      arcballTurn(view.camera, drag.start, toBall(view.canvas, e.clientX, e.clientY)),
      drag.q0,
    );
  };
  const onUp = (e: PointerEvent): void => {
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    view.controls.enabled = true;
    view.canvas.classList.remove('dragging');
  };
  const onHover = (e: PointerEvent): void => {
    if (!drag) view.canvas.style.cursor = hitsT(e) ? 'grab' : 'move';
  };
  view.element.addEventListener('pointerdown', onDown, { capture: true });
  view.canvas.addEventListener('pointermove', onMove);
  view.canvas.addEventListener('pointermove', onHover);
  view.canvas.addEventListener('pointerup', onUp);
  view.canvas.addEventListener('pointercancel', onUp);

  const onKey = (e: KeyboardEvent): void => {
    const dirs: Record<string, [number, number]> = {
      ArrowLeft: [-1, 0],
      ArrowRight: [1, 0],
      ArrowUp: [0, 1],
      ArrowDown: [0, -1],
    };
    const d = dirs[e.key];
    if (d) {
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
      const factor = e.key === '-' ? 1.1 : 1 / 1.1;
      const offset = view.camera.position.clone().sub(view.controls.target).multiplyScalar(factor);
      if (
        offset.length() > view.controls.minDistance &&
        offset.length() < view.controls.maxDistance
      ) {
        view.camera.position.copy(view.controls.target).add(offset);
        view.controls.update();
      }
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
    'Drag the t to turn it; drag around it to orbit. Keys: arrows turn the t, Shift + arrows orbit, + / − zoom. ',
    h('label', {}, sphereToggle, ' unit sphere (Fig 14)'),
  );
  const element = h('div', { class: 'rotation-view' }, view.element, help);

  return {
    element,
    view,
    update: () => view.requestDraw(),
    destroy() {
      view.element.removeEventListener('pointerdown', onDown, { capture: true });
      scene.dispose();
      view.destroy();
    },
  };
}

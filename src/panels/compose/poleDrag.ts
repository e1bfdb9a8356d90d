/**
 * Dragging the poles P and Q over the sphere of the compose panel (Fig 18), by mouse or finger:
 * a press within a fingertip of a pole's dot (on the side of the sphere facing the viewer) takes
 * it, and the pole follows the point of the sphere under the pointer (past the rim, the rim's
 * nearest point). The turn's angle stays. A drag the page takes after all is put back.
 */
import { Raycaster, Vector3 } from 'three';
import type { LabStore } from '../../state';
import { spherical } from '../../state';
import { grabRadius } from '../../render/fingers';
import type { View3D } from '../../render/view3d';
import { pointerNdc, spherePoint } from '../../render/viewDrags';
import { attempt } from '../controls';
import { DEG } from '../../core/units';

type Pole = 'p' | 'q';

/** The pole's (θ, φ) in degrees, as the state has them, of a unit vector. */
export function poleAngles(v: readonly [number, number, number]): [number, number] {
  const theta = Math.acos(Math.max(-1, Math.min(1, v[2]))) / DEG;
  const phi = Math.atan2(v[1], v[0]) / DEG;
  return [Number(theta.toFixed(2)), Number(phi.toFixed(2))];
}

/**
 * Lets `view`'s poles be dragged; `moved` hears which pole moved. Returns the function that
 * stops it.
 */
export function dragPoles(
  view: View3D,
  store: LabStore,
  report: (m: string | null) => void,
  moved: (pole: Pole) => void,
): () => void {
  const raycaster = new Raycaster();
  /** Where a pole is drawn on the canvas (CSS px), and whether it faces the viewer. */
  const onCanvas = (pole: Pole): { x: number; y: number; front: boolean } => {
    const [theta, phi] = store.state[pole];
    const v = new Vector3(...spherical(theta, phi));
    const front = v.dot(view.camera.position) > 1 - 1e-9; // nearer than the sphere's silhouette
    const p = v.project(view.camera);
    return {
      x: ((p.x + 1) / 2) * view.canvas.clientWidth,
      y: ((1 - p.y) / 2) * view.canvas.clientHeight,
      front,
    };
  };
  const sphereAt = (e: PointerEvent): Vector3 => {
    raycaster.setFromCamera(pointerNdc(view.canvas, e), view.camera);
    return spherePoint(raycaster.ray);
  };
  // For tests and automation: where the poles are on the canvas.
  const anchors = (): void => {
    if (view.canvas.dataset.wantAnchors === undefined) return;
    view.canvas.dataset.poles = JSON.stringify({ p: onCanvas('p'), q: onCanvas('q') });
  };
  const before = view.beforeDraw;
  view.beforeDraw = () => {
    before?.();
    anchors();
  };
  type Taken = { pole: Pole; was: LabStore['state']['p'] };
  return view.onDrag<Taken>({
    start(e) {
      const r = view.canvas.getBoundingClientRect();
      const x = e.clientX - r.left;
      const y = e.clientY - r.top;
      let best: { pole: Pole; d: number } | null = null;
      for (const pole of ['p', 'q'] as const) {
        const at = onCanvas(pole);
        const d = Math.hypot(at.x - x, at.y - y);
        if (at.front && d <= grabRadius(e) && (!best || d < best.d)) best = { pole, d };
      }
      return best ? { pole: best.pole, was: store.state[best.pole] } : null;
    },
    move(e, { pole }) {
      const v = sphereAt(e);
      const [theta, phi] = poleAngles([v.x, v.y, v.z]);
      moved(pole);
      attempt(() => store.setState({ [pole]: [theta, phi, store.state[pole][2]] }), report);
    },
    cancel({ pole, was }) {
      attempt(() => store.setState({ [pole]: was }), report);
    },
  });
}

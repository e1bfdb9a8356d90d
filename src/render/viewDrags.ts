/**
 * Who a press on a 3-D view belongs to: something of the view's own (a handle, the object, a
 * ring: a `ViewDrag`, tried in the order registered) or, failing that, the camera, which orbits.
 * A mouse or a pen goes to three.js's orbit controls when no drag takes it; a touch follows the
 * finger contract of fingers.ts (sideways drags are the view's, steep swipes the page's, two
 * fingers zoom the view) and never reaches the orbit controls.
 */
import { Vector2, Vector3 } from 'three';
import type { Mesh, PerspectiveCamera, Ray } from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { fingerGestures, grabRadius, probeOffsets } from './fingers';

export interface ViewDrag<T> {
  /**
   * From the press: a value to take the drag, or null to leave it (to the camera's orbit).
   * `held`: a finger pressed and held, which asks for what Shift does with a mouse.
   */
  start: (e: PointerEvent, held?: boolean) => T | null;
  move: (e: PointerEvent, taken: T) => void;
  end?: (taken: T) => void;
  /**
   * The drag was not meant (the page scrolled after all, a second finger came): put back what it
   * changed. Without it, `end`.
   */
  cancel?: (taken: T) => void;
}

/** What a view lends its drags: its elements, its camera, and how it orbits and zooms. */
export interface DragHost {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  orbit(dAzimuth: number, dPolar: number): void;
  zoom(factor: number): void;
}

type Active =
  | { kind: 'drag'; drag: ViewDrag<unknown>; taken: unknown }
  | { kind: 'orbit'; x: number; y: number; position: Vector3 };

export class ViewDrags {
  readonly #drags: ViewDrag<unknown>[] = [];
  #mouse: { id: number; drag: ViewDrag<unknown>; taken: unknown } | null = null;
  #touch: Active | null = null;
  readonly #stop: Array<() => void> = [];

  constructor(host: DragHost) {
    const { element, canvas } = host;
    // A mouse or a pen: a drag that takes the press turns the orbit controls off for its length.
    const down = (e: PointerEvent): void => {
      if (e.pointerType === 'touch' || e.button !== 0 || this.#mouse) return;
      for (const drag of this.#drags) {
        const taken = drag.start(e);
        if (taken === null) continue;
        this.#mouse = { id: e.pointerId, drag, taken };
        host.controls.enabled = false;
        canvas.setPointerCapture?.(e.pointerId);
        return;
      }
    };
    const move = (e: PointerEvent): void => {
      if (this.#mouse && e.pointerId === this.#mouse.id)
        this.#mouse.drag.move(e, this.#mouse.taken);
    };
    const up = (e: PointerEvent): void => {
      if (!this.#mouse || e.pointerId !== this.#mouse.id) return;
      const { drag, taken } = this.#mouse;
      this.#mouse = null;
      host.controls.enabled = true;
      drag.end?.(taken);
    };
    element.addEventListener('pointerdown', down, { capture: true });
    canvas.addEventListener('pointermove', move);
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointercancel', up);
    this.#stop.push(() => {
      element.removeEventListener('pointerdown', down, { capture: true });
      canvas.removeEventListener('pointermove', move);
      canvas.removeEventListener('pointerup', up);
      canvas.removeEventListener('pointercancel', up);
    });
    // A finger: decided by the contract, then a drag of the view's own or the camera's orbit.
    this.#stop.push(
      fingerGestures(
        element,
        {
          begin: (e, held) => {
            for (const drag of this.#drags) {
              const taken = drag.start(e, held);
              if (taken !== null) {
                this.#touch = { kind: 'drag', drag, taken };
                return true;
              }
            }
            this.#touch = {
              kind: 'orbit',
              x: e.clientX,
              y: e.clientY,
              position: host.camera.position.clone(),
            };
            return true;
          },
          move: (e) => {
            const t = this.#touch;
            if (t?.kind === 'drag') t.drag.move(e, t.taken);
            else if (t?.kind === 'orbit') {
              // As three.js's controls turn for a mouse: a full turn across the view's height.
              const k = (2 * Math.PI) / Math.max(1, canvas.clientHeight);
              host.orbit(-(e.clientX - t.x) * k, -(e.clientY - t.y) * k);
              t.x = e.clientX;
              t.y = e.clientY;
            }
          },
          end: () => {
            const t = this.#touch;
            this.#touch = null;
            if (t?.kind === 'drag') t.drag.end?.(t.taken);
          },
          cancel: () => {
            const t = this.#touch;
            this.#touch = null;
            if (t?.kind === 'drag') (t.drag.cancel ?? t.drag.end)?.(t.taken);
            else if (t?.kind === 'orbit') {
              host.camera.position.copy(t.position);
              host.camera.lookAt(host.controls.target);
              host.controls.update();
            }
          },
          // Fingers apart bring the camera nearer.
          pinch: (scale) => host.zoom(1 / scale),
        },
        { touchOnly: true, capture: true },
      ),
    );
  }

  /** Adds a drag; returns the function that removes it. */
  add<T>(drag: ViewDrag<T>): () => void {
    const d = drag as ViewDrag<unknown>;
    this.#drags.push(d);
    return () => {
      const i = this.#drags.indexOf(d);
      if (i >= 0) this.#drags.splice(i, 1);
    };
  }

  dispose(): void {
    for (const stop of this.#stop) stop();
    this.#stop.length = 0;
  }
}

/**
 * What `test` finds under the press or, failing that, within `radius` CSS px of it, nearest first
 * (a handle is grabbed by a fingertip beside it, not only at its centre). `test` gets the point in
 * the canvas's normalised device coordinates, ready for a three.js raycaster.
 */
export function pickNear<R>(
  canvas: HTMLCanvasElement,
  e: PointerEvent,
  test: (ndc: Vector2) => R | null,
  radius = grabRadius(e),
): R | null {
  const r = canvas.getBoundingClientRect();
  if (r.width === 0 || r.height === 0) return null;
  for (const [dx, dy] of radius > 0 ? probeOffsets(radius) : [[0, 0] as const]) {
    const ndc = pointerNdc(canvas, e, dx, dy);
    const found = test(ndc);
    if (found !== null) return found;
  }
  return null;
}

/**
 * The handle whose drawn disc is nearest the press, if the press is within `radius` CSS px of
 * that disc's edge: a fingertip beside a small ball grabs it. The disc is the handle's bounding
 * sphere as the camera sees it; handles that are hidden are skipped.
 */
export function nearestHandle<M extends Mesh>(
  canvas: HTMLCanvasElement,
  camera: PerspectiveCamera,
  e: PointerEvent,
  handles: readonly M[],
  radius = grabRadius(e),
): M | null {
  const r = canvas.getBoundingClientRect();
  if (r.width === 0 || r.height === 0) return null;
  const toCss = (v: Vector3): [number, number] => {
    const p = v.project(camera);
    return [((p.x + 1) / 2) * r.width, ((1 - p.y) / 2) * r.height];
  };
  const x = e.clientX - r.left;
  const y = e.clientY - r.top;
  const right = new Vector3(1, 0, 0).applyQuaternion(camera.quaternion);
  let best: { handle: M; gap: number } | null = null;
  for (const handle of handles) {
    let visible = true;
    handle.traverseAncestors((a) => (visible &&= a.visible));
    if (!handle.visible || !visible) continue;
    handle.updateWorldMatrix(true, false);
    const geometry = handle.geometry;
    if (!geometry.boundingSphere) geometry.computeBoundingSphere();
    const sphere = geometry.boundingSphere!.clone().applyMatrix4(handle.matrixWorld);
    const [cx, cy] = toCss(sphere.center.clone());
    const [ex, ey] = toCss(sphere.center.clone().addScaledVector(right, sphere.radius));
    const gap = Math.hypot(x - cx, y - cy) - Math.hypot(ex - cx, ey - cy);
    if (gap <= radius && (!best || gap < best.gap)) best = { handle, gap };
  }
  return best?.handle ?? null;
}

/**
 * A pointer's place on a canvas in normalised device coordinates (−1 … 1, y up), for a three.js
 * raycaster; `dx`, `dy` move it by CSS px first.
 */
export function pointerNdc(canvas: HTMLCanvasElement, e: PointerEvent, dx = 0, dy = 0): Vector2 {
  const r = canvas.getBoundingClientRect();
  return new Vector2(
    ((e.clientX + dx - r.left) / r.width) * 2 - 1,
    -((e.clientY + dy - r.top) / r.height) * 2 + 1,
  );
}

/**
 * The point of the unit sphere about the origin where `ray` first meets it or, for a ray that
 * misses, the nearest point of the sphere's rim as seen along the ray.
 */
export function spherePoint(ray: Ray): Vector3 {
  const { origin, direction } = ray;
  const b = origin.dot(direction);
  const disc = b * b - (origin.lengthSq() - 1);
  const t = disc >= 0 ? -b - Math.sqrt(disc) : -b;
  return origin.clone().addScaledVector(direction, t).normalize();
}

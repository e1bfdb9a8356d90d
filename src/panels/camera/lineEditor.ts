/**
 * The camera panel's picture with the learner's lines over it: each line has a handle on each
 * of its points to drag (with a loupe for precise placement) or to move from the keyboard, its
 * scene direction shown by colour and changed by a click, and a faint extension to its
 * direction's vanishing point. A drag on empty picture draws a new line; clicks along an edge
 * trace a line of many points (a click on a line's point goes on adding to that line; Enter or
 * Escape ends it); in circle mode a click places one of the reference circle's five points.
 */
import type { Vec2 } from '../../core';
import type { CameraDerived, CameraLine, LabStore, SceneAxis } from '../../state';
import { MAX_POINTS, cameraLine, rangeMessage } from '../../state';
import { deferTouches } from '../../render/deferTouches';
import { attempt } from '../controls';
import { h, svgEl } from '../panel';
import { drawCircle, drawExtensions, drawPrincipal, drawVanishingPoints } from './cameraMarks';
import type { PointKey } from './lineMarks';
import { drawCorrected, drawLines, parseHandle, pointIndex } from './lineMarks';
import { withPoint, withoutPoint } from './linePoints';
import type { CameraFrame } from './frame';
import { createLoupe } from './loupe';

export { AXIS_COLOURS } from './axisColours';
const NEXT: Readonly<Record<SceneAxis, SceneAxis>> = { x: 'y', y: 'z', z: 'x' };

/** What a click or drag on empty picture does. */
export type Tool = SceneAxis | 'circle';

export interface LineEditor {
  readonly element: HTMLElement;
  /** Where the picture itself is drawn (the group's scene or the photo). */
  readonly pictureLayer: SVGGElement;
  /** The group's scene drawn over a photo, when asked. */
  readonly overlayLayer: SVGGElement;
  update(frame: CameraFrame, camera: CameraDerived): void;
  /** Stops adding clicked points to a line (a new click starts a new one). */
  endTrace(): void;
  /** Whether the lines are also drawn as the lens corrects them. */
  showCorrected(on: boolean): void;
  destroy(): void;
}

type Grab =
  | { kind: 'end'; line: number; key: PointKey; moved: boolean }
  | { kind: 'new'; start: Vec2; line: number | null }
  | { kind: 'principal' };

export function createLineEditor(
  store: LabStore,
  report: (m: string | null) => void,
  tool: () => Tool,
): LineEditor {
  let frame: CameraFrame | null = null;
  let camera: CameraDerived | null = null;
  const svg = svgEl('svg', {
    class: 'picture-svg camera-svg',
    role: 'group',
    'aria-label':
      'The picture with the lines drawn over it. Drag on the picture to draw a line; Tab to a line’s end and move it with the arrow keys.',
  });
  const layer = (cls: string) => svgEl('g', { class: cls });
  const pictureLayer = layer('cam-picture');
  const overlayLayer = layer('cam-overlay');
  const extensions = layer('cam-extensions');
  const correctedLayer = layer('cam-corrected');
  const pendingLayer = layer('cam-pending');
  const linesLayer = layer('cam-lines');
  const circleLayer = layer('cam-circle');
  const vpLayer = layer('cam-vps');
  const principalLayer = layer('cam-principal');
  const handlesLayer = layer('cam-handles');
  const frameRect = svgEl('rect', { class: 'cam-frame' });
  svg.append(
    pictureLayer,
    overlayLayer,
    frameRect,
    extensions,
    correctedLayer,
    circleLayer,
    linesLayer,
    vpLayer,
    principalLayer,
    handlesLayer,
    pendingLayer,
  );
  /** The line that clicks on empty picture add points to, or the first point of one to come. */
  let tracing: number | null = null;
  let pending: Vec2 | null = null;
  let corrected = true;

  const element = h('div', { class: 'picture-wrap camera-wrap' }, svg);
  // A finger draws or moves a line only once it goes sideways or is held (a steep swipe scrolls
  // the page); should the page or a second finger take it after all, the lines are put back.
  deferTouches(element, () => {
    const { lines, principal, circle } = store.state;
    return () => attempt(() => store.setState({ lines, principal, circle }), report);
  });
  const loupe = createLoupe(element, () => [pictureLayer, extensions, circleLayer, linesLayer]);
  // Handles, labels and strokes keep their size on screen however wide the picture is drawn:
  // --unit is SVG units per CSS pixel.
  const resize =
    typeof ResizeObserver === 'undefined'
      ? null
      : new ResizeObserver(() => {
          const w = svg.getBoundingClientRect().width;
          if (frame && w > 0) svg.style.setProperty('--unit', String(frame.width / w));
        });
  resize?.observe(svg);
  const showLoupe = (x: number, y: number): void => loupe.show(x, y, frame);
  const hideLoupe = (): void => loupe.hide();

  const setLines = (lines: readonly CameraLine[]): boolean => {
    try {
      store.setState({ lines });
      report(null);
      return true;
    } catch (e) {
      report(rangeMessage(e));
      return false;
    }
  };
  const moved = (i: number, key: PointKey, p: Vec2): CameraLine[] =>
    store.state.lines.map((l, k) =>
      k === i
        ? cameraLine(
            l.dir,
            l.points.map((q, j) => (j === pointIndex(l, key) ? p : q)),
          )
        : l,
    );
  /** A click on empty picture while tracing: the first point, the second (a new line), or one more. */
  const tracePoint = (p: Vec2, dir: SceneAxis): void => {
    const lines = store.state.lines;
    const line = tracing === null ? undefined : lines[tracing];
    if (line) {
      if (line.points.length >= MAX_POINTS)
        return report(
          `A line takes at most ${MAX_POINTS} points: start another (Enter ends this one).`,
        );
      setLines(lines.map((l, k) => (k === tracing ? withPoint(l, p) : l)));
    } else if (pending) {
      if (setLines([...lines, cameraLine(dir, [pending, p])])) tracing = lines.length;
      pending = null;
    } else {
      tracing = null;
      pending = p;
      drawPending();
    }
  };
  const drawPending = (): void => {
    pendingLayer.replaceChildren();
    if (!pending || !frame) return;
    pendingLayer.append(
      svgEl('circle', {
        cx: frame.X(pending[0]),
        cy: frame.Y(pending[1]),
        r: 5,
        class: 'pending-point',
        'data-pending': '',
      }),
    );
  };

  /** The picture point under a pointer event. */
  const pointAt = (e: PointerEvent | MouseEvent): Vec2 | null => {
    if (!frame) return null;
    const r = svg.getBoundingClientRect();
    if (!(r.width > 0)) return null;
    const x = ((e.clientX - r.left) / r.width) * frame.width;
    const y = ((e.clientY - r.top) / r.height) * frame.height;
    return frame.at(x, y);
  };
  const round = (p: Vec2): Vec2 => {
    // Keep a link short: a thousandth of a pixel of the frame is far below what a hand places.
    const q = frame ? 1 / (frame.k * 1000) : 1e-6;
    const r = (x: number) => Math.round(x / q) * q;
    return [Number(r(p[0]).toPrecision(10)), Number(r(p[1]).toPrecision(10))];
  };

  let grab: Grab | null = null;
  let downAt: Vec2 | null = null;
  let pointerId: number | null = null;

  svg.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || !frame) return;
    const p = pointAt(e);
    if (!p) return;
    const target = e.target as Element;
    const handle = target.closest('[data-handle]');
    const line = target.closest('[data-line]');
    if (handle) {
      const { line: i, key } = parseHandle(handle.getAttribute('data-handle')!);
      grab = { kind: 'end', line: i, key, moved: false };
      (handle as SVGElement).focus({ preventScroll: true });
    } else if (target.closest('[data-principal]')) {
      grab = { kind: 'principal' };
    } else if (tool() === 'circle') {
      // Placing the circle's points: a click places one, on a line too (a sixth starts again).
      const c = store.state.circle;
      const next = c.length >= 10 ? [...round(p)] : [...c, ...round(p)];
      try {
        store.setState({ circle: next });
        report(null);
      } catch (err) {
        report(rangeMessage(err));
      }
      return;
    } else if (line && Number(line.getAttribute('data-line')) !== tracing) {
      // A click on a line changes its direction (on pointerup, if it did not move); on the line
      // being traced, it adds a point there like a click beside it.
      grab = null;
      downAt = p;
      pointerId = e.pointerId;
      return;
    } else {
      grab = { kind: 'new', start: round(p), line: null };
    }
    e.preventDefault();
    pointerId = e.pointerId;
    svg.setPointerCapture?.(e.pointerId);
  });

  svg.addEventListener('pointermove', (e) => {
    if (!grab || e.pointerId !== pointerId || !frame) return;
    const p = pointAt(e);
    if (!p) return;
    const q = round(p);
    if (grab.kind === 'end') {
      if (setLines(moved(grab.line, grab.key, q))) grab.moved = true;
    } else if (grab.kind === 'principal') {
      try {
        store.setState({ principal: q });
      } catch (err) {
        report(rangeMessage(err));
      }
    } else {
      const far = Math.hypot(q[0] - grab.start[0], q[1] - grab.start[1]) * frame.k;
      if (grab.line === null) {
        if (far < 6) return; // a click, not a drag
        const dir = tool();
        const lines = store.state.lines;
        if (dir === 'circle') return;
        if (setLines([...lines, cameraLine(dir, [grab.start, q])])) {
          grab = { ...grab, line: lines.length };
          tracing = null;
          pending = null;
          drawPending();
        }
      } else {
        setLines(moved(grab.line, 'to', q));
      }
    }
    const x = frame.X(q[0]);
    const y = frame.Y(q[1]);
    if (grab.kind !== 'principal') showLoupe(x, y);
  });

  const release = (e: PointerEvent): void => {
    if (e.pointerId !== pointerId) return;
    if (grab?.kind === 'end' && !grab.moved && e.type === 'pointerup') {
      // A click on a line's point: clicks on empty picture now add points to that line.
      tracing = grab.line;
      pending = null;
      drawPending();
      if (frame && camera) draw(frame, camera);
    } else if (grab?.kind === 'new' && grab.line === null && e.type === 'pointerup') {
      const dir = tool();
      if (dir !== 'circle') tracePoint(grab.start, dir);
    }
    if (!grab && downAt) {
      const p = pointAt(e);
      const line = (e.target as Element).closest?.('[data-line]');
      if (p && frame && line && Math.hypot(p[0] - downAt[0], p[1] - downAt[1]) * frame.k < 6) {
        const i = Number(line.getAttribute('data-line'));
        const lines = store.state.lines;
        if (lines[i]) setLines(lines.map((l, k) => (k === i ? { ...l, dir: NEXT[l.dir] } : l)));
      }
    }
    grab = null;
    downAt = null;
    pointerId = null;
    hideLoupe();
  };
  svg.addEventListener('pointerup', release);
  svg.addEventListener('pointercancel', release);

  // The keyboard: a focused handle moves with the arrows (Shift: ten times as far, Alt: a
  // tenth), x / y / z set its line's direction, Delete removes the line.
  svg.addEventListener('keydown', (e) => {
    const target = e.target as Element;
    const handle = target.closest?.('[data-handle]');
    const principal = target.closest?.('[data-principal]');
    if ((!handle && !principal) || !frame) return;
    const step = (frame.halfWidth / 200) * (e.shiftKey ? 10 : e.altKey ? 0.1 : 1);
    const arrows: Record<string, Vec2> = {
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const delta = arrows[e.key];
    if (principal) {
      if (!delta) return;
      e.preventDefault();
      e.stopPropagation();
      const p = camera?.principal ?? [0, 0];
      try {
        store.setState({ principal: round([p[0] + delta[0], p[1] + delta[1]]) });
      } catch (err) {
        report(rangeMessage(err));
      }
      return;
    }
    const { line: i, key } = parseHandle(handle!.getAttribute('data-handle')!);
    const lines = store.state.lines;
    const line = lines[i];
    if (!line) return;
    const k = pointIndex(line, key);
    if (delta) {
      e.preventDefault();
      e.stopPropagation();
      const p = line.points[k]!;
      const q = round([p[0] + delta[0], p[1] + delta[1]]);
      if (setLines(moved(i, key, q))) showLoupe(frame.X(q[0]), frame.Y(q[1]));
    } else if (e.key === '+' || e.key === '=' || e.key === 'Insert') {
      // A new point beside this one: halfway to the next (or, from the last, as far beyond).
      e.preventDefault();
      e.stopPropagation();
      if (line.points.length >= MAX_POINTS)
        return report(`A line takes at most ${MAX_POINTS} points.`);
      const p = line.points[k]!;
      const o = line.points[k + 1] ?? line.points[k - 1]!;
      const at = k + 1 < line.points.length ? k + 1 : k;
      const q = round(
        k + 1 < line.points.length
          ? [(p[0] + o[0]) / 2, (p[1] + o[1]) / 2]
          : [2 * p[0] - o[0], 2 * p[1] - o[1]],
      );
      const next = [...line.points.slice(0, at), q, ...line.points.slice(at)];
      // The redraw may come within the change: say first where focus goes.
      refocus = `${i}:${at === next.length - 1 ? 'to' : at}`;
      if (!setLines(lines.map((l, j) => (j === i ? cameraLine(l.dir, next) : l)))) refocus = null;
    } else if (e.key === 'x' || e.key === 'y' || e.key === 'z') {
      e.preventDefault();
      e.stopPropagation();
      setLines(lines.map((l, k) => (k === i ? { ...l, dir: e.key as SceneAxis } : l)));
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      e.stopPropagation();
      if (line.points.length > 2) {
        refocus = `${i}:${k === 0 ? 'from' : k >= line.points.length - 2 ? 'to' : k}`;
        if (!setLines(lines.map((l, j) => (j === i ? withoutPoint(l, k) : l)))) refocus = null;
      } else {
        if (tracing === i) tracing = null;
        else if (tracing !== null && tracing > i) tracing -= 1;
        setLines(lines.filter((_, j) => j !== i));
      }
    }
  });
  svg.addEventListener('keydown', (e) => {
    // Enter or Escape ends a line being traced by clicks.
    if ((e.key === 'Escape' || e.key === 'Enter') && (tracing !== null || pending)) {
      if (e.key === 'Enter' && (e.target as Element).closest?.('[data-handle]') === null) return;
      endTrace();
      e.stopPropagation();
    }
  });
  const endTrace = (): void => {
    if (tracing === null && !pending) return;
    tracing = null;
    pending = null;
    drawPending();
    if (frame && camera) draw(frame, camera);
  };
  /** A handle to give focus to after the next redraw (a point added or removed from the keyboard). */
  let refocus: string | null = null;
  svg.addEventListener('focusout', () => {
    // A redraw replaces the handles and gives focus back; only a real move away hides the loupe.
    setTimeout(() => {
      if (!grab && !focusedHandle()) hideLoupe();
    }, 0);
  });

  /** The handle that had focus before a redraw, so that the keyboard keeps its place. */
  const focusedHandle = (): string | null => {
    const root = svg.getRootNode() as Document | ShadowRoot;
    const a = root.activeElement;
    return a && svg.contains(a) ? a.getAttribute('data-handle') : null;
  };

  function draw(f: CameraFrame, cam: CameraDerived): void {
    frame = f;
    camera = cam;
    svg.setAttribute('viewBox', `0 0 ${f.width} ${f.height}`);
    const w = svg.getBoundingClientRect().width;
    if (w > 0) svg.style.setProperty('--unit', String(f.width / w));
    frameRect.setAttribute('x', String(f.X(-f.halfWidth)));
    frameRect.setAttribute('y', String(f.Y(f.halfHeight)));
    frameRect.setAttribute('width', String(2 * f.k * f.halfWidth));
    frameRect.setAttribute('height', String(2 * f.k * f.halfHeight));
    const keep = refocus ?? focusedHandle();
    refocus = null;
    const lines = store.state.lines;
    if (tracing !== null && !lines[tracing]) tracing = null;
    drawExtensions(extensions, f, cam, lines);
    drawLines(linesLayer, handlesLayer, f, cam, lines, tracing);
    if (corrected) drawCorrected(correctedLayer, f, cam, lines);
    else correctedLayer.replaceChildren();
    drawVanishingPoints(vpLayer, f, cam);
    drawPrincipal(principalLayer, f, cam);
    drawCircle(circleLayer, f, store.state.circle);
    drawPending();
    if (keep) (handlesLayer.querySelector(`[data-handle="${keep}"]`) as SVGElement | null)?.focus();
    loupe.refresh(f);
  }

  return {
    element,
    pictureLayer,
    overlayLayer,
    update: draw,
    endTrace,
    showCorrected(on) {
      corrected = on;
      if (frame && camera) draw(frame, camera);
    },
    destroy() {
      resize?.disconnect();
      element.remove();
    },
  };
}

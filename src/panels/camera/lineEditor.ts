/**
 * The camera panel's picture with the learner's lines over it: each line has two end handles
 * to drag (with a loupe for precise placement) or to move from the keyboard, its scene
 * direction shown by colour and changed by a click, and a faint extension to its direction's
 * vanishing point. A drag on empty picture draws a new line; in circle mode a click places one
 * of the reference circle's five points.
 */
import type { Vec2 } from '../../core';
import type { CameraDerived, CameraLine, LabStore, SceneAxis } from '../../state';
import { textNumber } from '../../render/tex';
import { deferTouches } from '../../render/deferTouches';
import { attempt } from '../controls';
import { h, svgEl } from '../panel';
import { AXIS_COLOURS } from './axisColours';
import { drawCircle, drawExtensions, drawPrincipal, drawVanishingPoints } from './cameraMarks';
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
  destroy(): void;
}

type Grab =
  | { kind: 'end'; line: number; end: 'from' | 'to' }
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
    circleLayer,
    linesLayer,
    vpLayer,
    principalLayer,
    handlesLayer,
  );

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
      report(e instanceof Error ? e.message : String(e));
      return false;
    }
  };
  const moved = (i: number, end: 'from' | 'to', p: Vec2): CameraLine[] =>
    store.state.lines.map((l, k) => (k === i ? { ...l, [end]: p } : l));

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
      const [i, end] = handle.getAttribute('data-handle')!.split(':') as [string, 'from' | 'to'];
      grab = { kind: 'end', line: Number(i), end };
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
        report(err instanceof Error ? err.message : String(err));
      }
      return;
    } else if (line) {
      // A click on a line changes its direction (on pointerup, if it did not move).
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
      setLines(moved(grab.line, grab.end, q));
    } else if (grab.kind === 'principal') {
      try {
        store.setState({ principal: q });
      } catch (err) {
        report(err instanceof Error ? err.message : String(err));
      }
    } else {
      const far = Math.hypot(q[0] - grab.start[0], q[1] - grab.start[1]) * frame.k;
      if (grab.line === null) {
        if (far < 6) return; // a click, not a drag
        const dir = tool();
        const lines = store.state.lines;
        if (dir === 'circle') return;
        if (setLines([...lines, { dir, from: grab.start, to: q }]))
          grab = { ...grab, line: lines.length };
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
        report(err instanceof Error ? err.message : String(err));
      }
      return;
    }
    const [is, end] = handle!.getAttribute('data-handle')!.split(':') as [string, 'from' | 'to'];
    const i = Number(is);
    const lines = store.state.lines;
    const line = lines[i];
    if (!line) return;
    if (delta) {
      e.preventDefault();
      e.stopPropagation();
      const p = line[end];
      const q = round([p[0] + delta[0], p[1] + delta[1]]);
      if (setLines(moved(i, end, q))) showLoupe(frame.X(q[0]), frame.Y(q[1]));
    } else if (e.key === 'x' || e.key === 'y' || e.key === 'z') {
      e.preventDefault();
      e.stopPropagation();
      setLines(lines.map((l, k) => (k === i ? { ...l, dir: e.key as SceneAxis } : l)));
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      e.stopPropagation();
      setLines(lines.filter((_, k) => k !== i));
    }
  });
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

  return {
    element,
    pictureLayer,
    overlayLayer,
    update(f, cam) {
      frame = f;
      camera = cam;
      svg.setAttribute('viewBox', `0 0 ${f.width} ${f.height}`);
      const w = svg.getBoundingClientRect().width;
      if (w > 0) svg.style.setProperty('--unit', String(f.width / w));
      frameRect.setAttribute('x', String(f.X(-f.halfWidth)));
      frameRect.setAttribute('y', String(f.Y(f.halfHeight)));
      frameRect.setAttribute('width', String(2 * f.k * f.halfWidth));
      frameRect.setAttribute('height', String(2 * f.k * f.halfHeight));
      const keep = focusedHandle();
      const lines = store.state.lines;

      drawExtensions(extensions, f, cam, lines);

      linesLayer.replaceChildren();
      handlesLayer.replaceChildren();
      lines.forEach((line, i) => {
        const colour = AXIS_COLOURS[line.dir];
        const flagged = cam.flagged[i] ?? false;
        const g = svgEl('g', {
          'data-line': i,
          'data-dir': line.dir,
          class: flagged ? 'cam-line flagged' : 'cam-line',
        });
        const attrs = {
          x1: f.X(line.from[0]),
          y1: f.Y(line.from[1]),
          x2: f.X(line.to[0]),
          y2: f.Y(line.to[1]),
        };
        g.append(
          svgEl('line', { ...attrs, class: 'hit' }),
          svgEl('line', { ...attrs, class: 'halo' }),
          svgEl('line', { ...attrs, class: 'stroke', stroke: colour }),
        );
        const title = svgEl('title');
        title.textContent = `${line.dir} line ${i + 1}${flagged ? ': far from the other ' + line.dir + ' lines' : ''} (click to change its direction)`;
        g.append(title);
        linesLayer.append(g);
        for (const end of ['from', 'to'] as const) {
          const p = line[end];
          const c = svgEl('circle', {
            cx: f.X(p[0]),
            cy: f.Y(p[1]),
            r: 9,
            class: 'cam-handle',
            stroke: colour,
            tabindex: 0,
            role: 'button',
            'aria-roledescription': 'line end',
            'data-handle': `${i}:${end}`,
            'aria-label': `${line.dir} line ${i + 1}, ${end === 'from' ? 'first' : 'second'} end, at u ${textNumber(p[0], 3)}, v ${textNumber(p[1], 3)}${flagged ? ', far from the others' : ''}. Arrow keys move it; x, y or z sets the direction; Delete removes the line.`,
          });
          handlesLayer.append(c);
        }
      });

      drawVanishingPoints(vpLayer, f, cam);
      drawPrincipal(principalLayer, f, cam);
      drawCircle(circleLayer, f, store.state.circle);
      if (keep)
        (handlesLayer.querySelector(`[data-handle="${keep}"]`) as SVGElement | null)?.focus();
      loupe.refresh(f);
    },
    destroy() {
      resize?.disconnect();
      element.remove();
    },
  };
}

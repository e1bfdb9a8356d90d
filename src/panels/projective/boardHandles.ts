/**
 * The board's draggable points. Pascal's and Brianchon's six move along the circle (a drag, or
 * the arrow keys by 1°, with Shift by 10°). Desargues's A, B, C move freely (the arrow keys by
 * 0.02 of the board) and break the perspective; A′, B′, C′ slide along their rays AA′, BB′,
 * CC′ and keep it. Each is a slider for a screen reader, its value said in words.
 */
import type { Vec2 } from '../../core';
import type { LabState, LabStore } from '../../state';
import { fingerGestures } from '../../render/fingers';
import { attempt } from '../controls';
import { setAttr, svgEl } from '../panel';
import type { DrawingFrame } from './drawingFrame';
import { pointNames } from './figureDrawing';

export interface BoardHandles {
  readonly element: SVGGElement;
  update(state: LabState, frame: DrawingFrame): void;
  destroy(): void;
}

const round = (x: number, digits = 3): number => Number(x.toFixed(digits));

/** The board point under a pointer event, in board coordinates. */
function boardAt(svg: SVGSVGElement, frame: DrawingFrame, e: PointerEvent): Vec2 {
  const r = svg.getBoundingClientRect();
  return frame.fromSvg(
    ((e.clientX - r.left) / r.width) * frame.width,
    ((e.clientY - r.top) / r.height) * frame.height,
  );
}

export function createBoardHandles(
  store: LabStore,
  svg: () => SVGSVGElement | null,
  report: (m: string | null) => void,
): BoardHandles {
  const element = svgEl('g', { class: 'handles' });
  const stops: (() => void)[] = [];
  let frame: DrawingFrame | null = null;
  const set = (input: Parameters<LabStore['setState']>[0]): void => {
    attempt(() => store.setState(input), report);
  };

  /** Moves point i to (near) board point b. */
  const moveTo = (i: number, b: Vec2): void => {
    const s = store.state;
    if (s.figure === 'desargues') {
      const t = [...s.triangles];
      if (i < 3) {
        t[2 * i] = round(b[0]);
        t[2 * i + 1] = round(b[1]);
      } else {
        // Along the ray from its partner through it: the line AA′.
        const a: Vec2 = [t[2 * (i - 3)]!, t[2 * (i - 3) + 1]!];
        const p: Vec2 = [t[2 * i]!, t[2 * i + 1]!];
        const d: Vec2 = [p[0] - a[0], p[1] - a[1]];
        const n = Math.hypot(...d);
        const k = ((b[0] - a[0]) * d[0] + (b[1] - a[1]) * d[1]) / (n * n);
        if (!(Math.abs(k) > 0.05)) return;
        t[2 * i] = a[0] + k * d[0];
        t[2 * i + 1] = a[1] + k * d[1];
      }
      set({ triangles: t as unknown as LabState['triangles'] });
      return;
    }
    const angle = ((Math.atan2(b[1], b[0]) * 180) / Math.PI + 360) % 360;
    set({ hexagon: s.hexagon.map((x, k) => (k === i ? round(angle, 2) : x)) });
  };

  /** Moves point i by a key's step. */
  const step = (i: number, e: KeyboardEvent): boolean => {
    const s = store.state;
    const big = e.shiftKey ? 10 : 1;
    const dir =
      e.key === 'ArrowRight' || e.key === 'ArrowUp'
        ? 1
        : e.key === 'ArrowLeft' || e.key === 'ArrowDown'
          ? -1
          : 0;
    if (!dir) return false;
    if (s.figure !== 'desargues') {
      set({
        hexagon: s.hexagon.map((x, k) =>
          k === i ? round((((x + dir * big) % 360) + 360) % 360, 2) : x,
        ),
      });
      return true;
    }
    const t = s.triangles;
    const p: Vec2 = [t[2 * i]!, t[2 * i + 1]!];
    if (i < 3) {
      const horizontal = e.key === 'ArrowLeft' || e.key === 'ArrowRight';
      const d = 0.02 * big * dir;
      moveTo(i, horizontal ? [p[0] + d, p[1]] : [p[0], p[1] + d]);
    } else {
      const a: Vec2 = [t[2 * (i - 3)]!, t[2 * (i - 3) + 1]!];
      const k = 1 + 0.02 * big * dir;
      moveTo(i, [a[0] + k * (p[0] - a[0]), a[1] + k * (p[1] - a[1])]);
    }
    return true;
  };

  const handles = [0, 1, 2, 3, 4, 5].map((i) => {
    const g = svgEl('g', {
      class: 'handle',
      tabindex: '0',
      role: 'slider',
      'data-point': String(i),
    });
    g.append(
      svgEl('circle', { class: 'hit', r: 22 }),
      svgEl('circle', { class: 'dot', r: 8 }),
      svgEl('text', { x: 11, y: -11 }),
    );
    g.addEventListener('keydown', (e) => {
      if (step(i, e)) e.preventDefault();
    });
    // Under the finger contract (render/fingers.ts): a steep swipe scrolls the page, a sideways
    // drag or a held finger moves the point, and a drag the page takes back is undone.
    let before: Pick<LabState, 'hexagon' | 'triangles'> | null = null;
    stops.push(
      fingerGestures(g, {
        begin(e) {
          before = { hexagon: store.state.hexagon, triangles: store.state.triangles };
          if (e.pointerType !== 'touch') g.focus({ preventScroll: true });
          return true;
        },
        move(e) {
          const s = svg();
          if (s && frame) moveTo(i, boardAt(s, frame, e));
        },
        end() {
          before = null;
        },
        cancel() {
          if (before) set(before);
          before = null;
        },
      }),
    );
    element.append(g);
    return g;
  });

  return {
    element,
    update(state, f) {
      frame = f;
      const names = pointNames(state.figure);
      const riemann = state.figure === 'riemann';
      handles.forEach((g, i) => {
        g.toggleAttribute('hidden', riemann);
        if (riemann) return;
        const p: Vec2 =
          state.figure === 'desargues'
            ? [state.triangles[2 * i]!, state.triangles[2 * i + 1]!]
            : [
                Math.cos((state.hexagon[i]! * Math.PI) / 180),
                Math.sin((state.hexagon[i]! * Math.PI) / 180),
              ];
        setAttr(g, 'transform', `translate(${f.x(p[0]).toFixed(1)} ${f.y(p[1]).toFixed(1)})`);
        setAttr(g, 'class', `handle${state.figure === 'desargues' && i >= 3 ? ' image' : ''}`);
        g.querySelector('text')!.textContent = names[i]!;
        if (state.figure === 'desargues') {
          setAttr(
            g,
            'aria-label',
            i < 3
              ? `${names[i]}: arrow keys move it, and break the perspective`
              : `${names[i]}: slides along its ray from ${names[i - 3]}`,
          );
          setAttr(g, 'aria-valuemin', '-100');
          setAttr(g, 'aria-valuemax', '100');
          setAttr(g, 'aria-valuenow', String(round(p[0])));
          setAttr(g, 'aria-valuetext', `${names[i]} at ${p[0].toFixed(2)}, ${p[1].toFixed(2)}`);
        } else {
          setAttr(g, 'aria-label', `${names[i]}, on the circle`);
          setAttr(g, 'aria-valuemin', '0');
          setAttr(g, 'aria-valuemax', '360');
          setAttr(g, 'aria-valuenow', String(state.hexagon[i]));
          setAttr(
            g,
            'aria-valuetext',
            `${names[i]} at ${round(state.hexagon[i]!, 1)} degrees round the circle`,
          );
        }
      });
    },
    destroy() {
      stops.forEach((stop) => stop());
      element.remove();
    },
  };
}

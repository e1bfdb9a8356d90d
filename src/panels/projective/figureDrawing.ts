/**
 * One drawing of the board's figure — Pascal's hexagon, Brianchon's, Desargues's triangles —
 * in a flat frame: square-on on the board, or in the viewer's picture. The two drawings are
 * made by the same code from the same kind of data, so that what differs between them is
 * only what the change of view changed.
 */
import type { BrianchonResult, DesarguesResult, PascalResult, Vec2, Vec3 } from '../../core';
import { cross3 } from '../../core/vec3';
import type { ProjectiveFigure } from '../../state';
import { svgEl } from '../panel';
import type { DrawingFrame } from './drawingFrame';
import { edgePoint, lineInFrame, pathOf, place } from './drawingFrame';

/** What one drawing shows. */
export interface FigureData {
  readonly figure: ProjectiveFigure;
  /** The figure's points where they are seen (null: behind the eye). */
  readonly points: readonly (Vec2 | null)[];
  /** The same points for lines: every point off the eye's plane, those behind the eye included. */
  readonly algebraic: readonly (Vec2 | null)[];
  /** The figure's edges (the hexagon's, the triangles'), as seen. */
  readonly edges: readonly (readonly Vec2[])[];
  /** The circle, as seen, and (dashed) the image of its part behind the eye: the conic's other branch. */
  readonly conic: readonly (readonly Vec2[])[];
  readonly otherBranch: readonly (readonly Vec2[])[];
  readonly pascal?: PascalResult | undefined;
  readonly brianchon?: BrianchonResult | undefined;
  readonly desargues?: DesarguesResult | undefined;
  /** The tangents of Brianchon's figure: the lines through the touching points. */
  readonly tangents?: readonly Vec3[];
  /** Points to mark by name (the grid's vanishing points, in the picture). */
  readonly marks?: readonly { readonly p: Vec2 | Vec3; readonly label: string }[];
  /** Draw the figure's points with their names (the picture's, which are not dragged). */
  readonly named?: boolean;
}

/** The colours of the three pairs of opposite sides, and of their meets. */
export const PAIR_CLASSES = ['pair-1', 'pair-2', 'pair-3'] as const;

/** The six points' names, in the hexagon's order (or A, B, C, A′, B′, C′). */
export function pointNames(figure: ProjectiveFigure): readonly string[] {
  return figure === 'desargues'
    ? ['A', 'B', 'C', 'A′', 'B′', 'C′']
    : figure === 'brianchon'
      ? ['T₁', 'T₂', 'T₃', 'T₄', 'T₅', 'T₆']
      : figure === 'riemann'
        ? ['P', 'O', 'Q']
        : ['A', 'B', 'C', 'D', 'E', 'F'];
}

function homogeneous(p: Vec2): Vec3 {
  return [p[0], p[1], 1];
}

/** The line through two points, or null. */
function through(p: Vec2 | null, q: Vec2 | null): Vec3 | null {
  if (!p || !q) return null;
  const l = cross3(homogeneous(p), homogeneous(q));
  return Math.hypot(l[0], l[1]) > 1e-15 ? l : null;
}

function lineEl(frame: DrawingFrame, line: Vec3 | null, cls: string): SVGElement | null {
  if (!line) return null;
  const seg = lineInFrame(frame, line);
  if (!seg) return null;
  return svgEl('line', {
    class: cls,
    x1: frame.x(seg[0][0]).toFixed(1),
    y1: frame.y(seg[0][1]).toFixed(1),
    x2: frame.x(seg[1][0]).toFixed(1),
    y2: frame.y(seg[1][1]).toFixed(1),
  });
}

/** A marked point: a dot where it is in the frame, an arrow at the edge where it is outside or at infinity. */
function markEl(frame: DrawingFrame, p: Vec3, label: string, cls: string): SVGElement {
  const g = svgEl('g', { class: `meet ${cls}` });
  const at = place(frame, p);
  if (at.kind === 'inside') {
    const [x, y] = [frame.x(at.at[0]), frame.y(at.at[1])];
    g.append(svgEl('circle', { cx: x.toFixed(1), cy: y.toFixed(1), r: 5 }));
    const t = svgEl('text', { x: (x + 8).toFixed(1), y: (y - 8).toFixed(1) });
    t.textContent = label;
    g.append(t);
    return g;
  }
  const towards: Vec2 =
    at.kind === 'infinity'
      ? at.towards
      : [
          at.at[0] - (frame.box.minX + frame.box.maxX) / 2,
          at.at[1] - (frame.box.minY + frame.box.maxY) / 2,
        ];
  const [x, y] = edgePoint(frame, towards);
  const angle = (Math.atan2(-towards[1], towards[0]) * 180) / Math.PI;
  g.append(
    svgEl('path', {
      class: 'arrow',
      d: 'M 0 0 L -12 -6 L -12 6 Z',
      transform: `translate(${x.toFixed(1)} ${y.toFixed(1)}) rotate(${angle.toFixed(1)})`,
    }),
  );
  const t = svgEl('text', {
    x: (x - Math.sign(towards[0] || 1) * 12).toFixed(1),
    y: (y + (towards[1] > 0 ? 22 : -12)).toFixed(1),
    'text-anchor': towards[0] > 0 ? 'end' : 'start',
  });
  t.textContent = at.kind === 'infinity' ? `${label} at infinity` : `${label} →`;
  g.append(t);
  return g;
}

/** Everything but the draggable points, drawn anew into `into`. */
export function drawFigure(into: SVGGElement, frame: DrawingFrame, data: FigureData): void {
  const parts: (SVGElement | null)[] = [];
  const path = (parts2: readonly (readonly Vec2[])[], cls: string): SVGElement =>
    svgEl('path', { class: cls, d: pathOf(frame, parts2) });
  parts.push(path(data.otherBranch, 'conic other-branch'), path(data.conic, 'conic'));
  const a = data.algebraic;
  if (data.figure === 'pascal') {
    for (let i = 0; i < 6; i++)
      parts.push(lineEl(frame, through(a[i]!, a[(i + 1) % 6]!), `side ${PAIR_CLASSES[i % 3]}`));
    parts.push(path(data.edges, 'edge'));
    if (data.pascal) {
      parts.push(lineEl(frame, data.pascal.line, 'theorem-line'));
      data.pascal.points.forEach((p, i) =>
        parts.push(markEl(frame, p, ['X', 'Y', 'Z'][i]!, PAIR_CLASSES[i]!)),
      );
    }
  } else if (data.figure === 'brianchon') {
    data.tangents?.forEach((l, i) => parts.push(lineEl(frame, l, `side ${PAIR_CLASSES[i % 3]}`)));
    if (data.brianchon) {
      const v = data.brianchon.vertices;
      for (let i = 0; i < 3; i++)
        parts.push(lineEl(frame, cross3(v[i]!, v[i + 3]!), `theorem-line ${PAIR_CLASSES[i]}`));
      v.forEach((p, i) => parts.push(markEl(frame, p, `V${'₁₂₃₄₅₆'[i]}`, 'vertex')));
      parts.push(markEl(frame, data.brianchon.point, 'P', 'theorem-point'));
    }
  } else if (data.figure === 'riemann') {
    parts.push(path(data.edges, 'edge grid'));
  } else {
    for (let i = 0; i < 3; i++) parts.push(lineEl(frame, through(a[i]!, a[i + 3]!), 'ray'));
    for (let i = 0; i < 3; i++) {
      const j = (i + 1) % 3;
      parts.push(lineEl(frame, through(a[i]!, a[j]!), `side ${PAIR_CLASSES[i]}`));
      parts.push(lineEl(frame, through(a[i + 3]!, a[j + 3]!), `side ${PAIR_CLASSES[i]}`));
    }
    parts.push(path(data.edges, 'edge'));
    if (data.desargues) {
      parts.push(
        lineEl(frame, cross3(data.desargues.axis[0], data.desargues.axis[1]), 'theorem-line'),
      );
      data.desargues.axis.forEach((p, i) =>
        parts.push(markEl(frame, p, ['X', 'Y', 'Z'][i]!, PAIR_CLASSES[i]!)),
      );
      parts.push(markEl(frame, data.desargues.centre, 'O', 'theorem-point'));
    }
  }
  data.marks?.forEach((m) =>
    parts.push(markEl(frame, m.p.length === 2 ? [m.p[0], m.p[1], 1] : m.p, m.label, 'vanishing')),
  );
  if (data.named) {
    const names = pointNames(data.figure);
    data.points.forEach((p, i) => {
      if (!p || data.figure === 'riemann') return;
      const at = place(frame, [p[0], p[1], 1]);
      if (at.kind !== 'inside') return;
      const g = svgEl('g', {
        class: `point${data.figure === 'desargues' && i >= 3 ? ' image' : ''}`,
      });
      const [x, y] = [frame.x(at.at[0]), frame.y(at.at[1])];
      g.append(svgEl('circle', { cx: x.toFixed(1), cy: y.toFixed(1), r: 4 }));
      const t = svgEl('text', { x: (x + 7).toFixed(1), y: (y - 7).toFixed(1) });
      t.textContent = names[i]!;
      g.append(t);
      parts.push(g);
    });
  }
  into.replaceChildren(...parts.filter((p): p is SVGElement => p !== null));
}

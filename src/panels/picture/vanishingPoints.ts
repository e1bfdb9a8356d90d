/**
 * Vanishing points (§2.1, Eq 3 and 4): where the images of each family of parallel edges meet,
 * marked in the picture and listed with their coordinates; with two perpendicular horizontal
 * families on a level view, Eq 4 (u_g = −d²/u_b) checked live. On request each family's edges
 * are carried on to their vanishing point (the construction an artist draws). Labels are placed
 * so that they overlap neither each other nor the boxes; a vanishing point off the picture is an
 * arrow at the picture's edge with its coordinates. In Airy's projection a family of lines meets
 * at two points on opposite sides of the map, so none is listed.
 */
import type { Vec2, Vec3 } from '../../core';
import { projectLinear, vanishingPoint } from '../../core';
import { texNumber, textNumber } from '../../render/tex';
import { h } from '../panel';
import { edgeArrow } from '../edgeArrow';
import { formulaList } from '../formulaList';
import type { PictureFrame } from './svg';
import { H, W, svgEl } from './svg';
import type { Box } from './vpLabels';
import { LABEL_H, familyNames, labelScale, labelWidth, placeLabel } from './vpLabels';
import { MAP_WORDS } from '../mapNames';

export interface VanishingPoints {
  readonly element: HTMLElement;
  /** Marks the vanishing points in `layer` and lists them. */
  update(frame: PictureFrame, layer: SVGGElement): void;
  /** Places the labels again (the picture's scale on screen, and so its labels' size, changed). */
  relabel(): void;
}

export function createVanishingPoints(): VanishingPoints {
  const list = formulaList({ 'data-readout': 'vanishing' });
  const note = h('p', { class: 'readout-text' });
  const constructionBox = h('input', { type: 'checkbox', 'data-field': 'construction' });
  const constructionId = `construction-${Math.random().toString(36).slice(2)}`;
  constructionBox.id = constructionId;
  let redraw: (() => void) | null = null;
  constructionBox.addEventListener('change', () => redraw?.());
  const element = h(
    'section',
    { class: 'readout' },
    h('h3', {}, 'Vanishing points (Eq 3, 4)'),
    h(
      'div',
      { class: 'field check' },
      h(
        'label',
        { for: constructionId },
        constructionBox,
        'Carry each family of edges on to its vanishing point',
      ),
    ),
    list.element,
    note,
  );
  let lastLayer: SVGGElement | null = null;
  const self: VanishingPoints = {
    element,
    update(frame, layer) {
      lastLayer = layer;
      redraw = () => {
        if (lastLayer) {
          for (const g of lastLayer.querySelectorAll('.vp, .construction')) g.remove();
          draw(frame, lastLayer);
        }
      };
      draw(frame, layer);
    },
    relabel() {
      redraw?.();
    },
  };

  function draw(frame: PictureFrame, layer: SVGGElement): void {
    const { state: s } = frame;
    const vps = vanishingPointsOf(frame);
    const drawing = boxesOf(frame);
    if (constructionBox.checked && s.projection === 'linear')
      layer.append(construction(frame, vps));
    markPoints(frame, vps, drawing, layer);
    const rows = listRows(vps, s.pitch === 0 ? s.d : null);
    list.show(rows);
    note.textContent = rows.length
      ? ''
      : s.projection !== 'linear'
        ? `In ${MAP_WORDS[s.projection].inSentence} straight lines bend, and parallel lines meet at two points, on opposite sides of the map: where they run to and where they come from (those the map shows).`
        : 'No finite vanishing points here.';
  }
  return self;
}

/** A family of parallel edges and its vanishing point in the picture (null: none finite). */
interface FamilyPoint {
  readonly id: string;
  readonly label: string;
  readonly color: string;
  readonly dir: Vec3;
  readonly p: Vec2 | null;
}

/** Each family's vanishing point (Eq 3), in linear perspective only. */
function vanishingPointsOf(frame: PictureFrame): FamilyPoint[] {
  const { state: s, world, dirToView } = frame;
  return world.directions.map((d) => ({
    id: d.id,
    label: d.label,
    color: d.color,
    dir: d.dir,
    p: s.projection === 'linear' ? vanishingPoint(dirToView(d.dir), s.d) : null,
  }));
}

/**
 * What labels keep clear of: each box of the drawing, as the extent of its edges in the picture
 * (SVG units). A label that must stay by its arrow may still cross one.
 */
function boxesOf(frame: PictureFrame): Box[] {
  const { state: s, world, X, Y, toView } = frame;
  const byColour = new Map<string, Box>();
  if (s.projection !== 'linear') return [];
  for (const line of world.lines) {
    if (line.points.length !== 2) continue;
    for (const p of line.points) {
      const q = projectLinear(toView(p), s.d);
      if (!q) continue;
      const x = X(q[0]);
      const y = Y(q[1]);
      const b = byColour.get(line.color) ?? { x0: x, y0: y, x1: x, y1: y };
      b.x0 = Math.min(b.x0, x);
      b.y0 = Math.min(b.y0, y);
      b.x1 = Math.max(b.x1, x);
      b.y1 = Math.max(b.y1, y);
      byColour.set(line.color, b);
    }
  }
  return [...byColour.values()];
}

/** The construction: each edge of a family carried on, faintly, to its vanishing point. */
function construction(frame: PictureFrame, vps: readonly FamilyPoint[]): SVGGElement {
  const { state: s, world, X, Y, toView } = frame;
  const g = svgEl('g', { class: 'construction' });
  const far = 4 * W;
  const clamp = (v: number) => Math.max(-far, Math.min(far, v));
  for (const vp of vps) {
    if (!vp.p) continue;
    for (const line of world.lines) {
      if (line.points.length !== 2) continue;
      const [a, b] = line.points as [Vec3, Vec3];
      const e: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
      const len = Math.hypot(...e);
      const along = Math.abs(e[0] * vp.dir[0] + e[1] * vp.dir[1] + e[2] * vp.dir[2]);
      if (!(len > 0) || along < 0.999 * len * Math.hypot(...vp.dir)) continue;
      const pa = projectLinear(toView(a), s.d);
      const pb = projectLinear(toView(b), s.d);
      if (!pa || !pb) continue;
      const da = Math.hypot(pa[0] - vp.p[0], pa[1] - vp.p[1]);
      const db = Math.hypot(pb[0] - vp.p[0], pb[1] - vp.p[1]);
      const near = da < db ? pa : pb;
      g.append(
        svgEl('line', {
          x1: X(near[0]),
          y1: Y(near[1]),
          x2: clamp(X(vp.p[0])),
          y2: clamp(Y(vp.p[1])),
          stroke: vp.color,
          'data-construction': vp.id,
        }),
      );
    }
  }
  return g;
}

const coordinates = (p: Vec2): string => `(${textNumber(p[0], 3)}, ${textNumber(p[1], 3)})`;

/**
 * Marks each vanishing point in `layer`: a dot with its coordinates inside the picture, an
 * arrow at the edge pointing its way outside. Families that meet at one point (the verticals of
 * three boxes looking up) share one label, which names them all. Labels overlap neither each
 * other, nor a point, nor (where they can) the `drawing`'s boxes.
 */
function markPoints(
  frame: PictureFrame,
  vps: readonly FamilyPoint[],
  drawing: readonly Box[],
  layer: SVGGElement,
): void {
  const { X, Y } = frame;
  const taken: Box[] = [];
  const k = labelScale(layer);
  const families = new Map<string, string[]>();
  for (const vp of vps)
    if (vp.p)
      families.set(coordinates(vp.p), [...(families.get(coordinates(vp.p)) ?? []), vp.label]);
  const labelled = new Set<string>();
  /** A label of one or more lines near (x, y), clear of what is taken, and taken itself. */
  const label = (
    lines: readonly string[],
    x: number,
    y: number,
    beside = false,
  ): SVGTextElement => {
    const w = Math.max(...lines.map((l) => labelWidth(l.length))) * k;
    const height = LABEL_H * k * lines.length;
    const box = placeLabel(x, y, w, height, taken, undefined, drawing, beside ? 22 : Infinity);
    taken.push(box);
    // A label left of its point ends at its point's side (its width is generous: the text
    // hugs the point, not the far end of its box).
    const left = box.x1 <= x;
    const tx = left ? box.x1 - 3 * k : box.x0 + 3 * k;
    const t = svgEl('text', {
      x: tx,
      y: box.y0 + (LABEL_H - 4) * k,
      ...(left ? { 'text-anchor': 'end' } : {}),
    });
    lines.forEach((line, i) => {
      const span = svgEl('tspan', { x: tx, dy: i ? LABEL_H * k : 0 });
      span.textContent = line;
      t.append(span);
    });
    return t;
  };
  const onPicture = (vp: FamilyPoint): boolean => {
    const x = X(vp.p![0]);
    const y = Y(vp.p![1]);
    return x >= 4 && x <= W - 4 && y >= 4 && y <= H - 4;
  };
  // Points off the picture are labelled first: their labels have only the room beside their
  // arrows at the edge, a point inside has room all round.
  const order = vps.filter((vp) => vp.p);
  order.sort((a, b) => Number(onPicture(a)) - Number(onPicture(b)));
  // No label covers a point, whichever is labelled first.
  for (const vp of order)
    if (onPicture(vp)) {
      const x = X(vp.p![0]);
      const y = Y(vp.p![1]);
      taken.push({ x0: x - 6, y0: y - 6, x1: x + 6, y1: y + 6 });
    }
  for (const vp of order) {
    if (!vp.p) continue;
    const x = X(vp.p[0]);
    const y = Y(vp.p[1]);
    const text = coordinates(vp.p);
    const shared = families.get(text)!;
    const first = !labelled.has(text);
    labelled.add(text);
    // The families a shared point serves go on a line of their own.
    const serves = shared.length > 1 ? [familyNames(shared)] : [];
    const g = svgEl('g', { class: 'vp', 'data-vp': vp.id });
    if (onPicture(vp)) {
      g.append(svgEl('circle', { cx: x, cy: y, r: 5, fill: vp.color }));
      if (first) g.append(label([text, ...serves], x, y));
    } else {
      // Off the picture: an arrow at its edge, pointing the way, with the coordinates.
      const arrow = edgeArrow(x, y, W, H, vp.color);
      const [ex, ey] = arrow.at;
      g.classList.add('off-frame');
      g.append(arrow.element);
      // Its label beside its own arrow (placed before the arrow is taken, from the arrow's
      // inner end), in two short lines, so that it never reaches a point further in.
      const inward = Math.hypot(W / 2 - ex, H / 2 - ey) || 1;
      const ix = ex + (8 * (W / 2 - ex)) / inward;
      const iy = ey + (8 * (H / 2 - ey)) / inward;
      if (first) g.append(label([text, 'off the picture', ...serves], ix, iy, true));
      taken.push({ x0: ex - 14, y0: ey - 14, x1: ex + 14, y1: ey + 14 });
    }
    layer.append(g);
  }
}

/**
 * The list of vanishing points, and, with the two blue families both finite on a level view
 * (`levelD`: the picture plane's distance d, null when the view is not level), Eq 4's check
 * u_g = −d²/u_b.
 */
function listRows(
  vps: readonly FamilyPoint[],
  levelD: number | null,
): { id: string; label: string; tex: string }[] {
  const rows = vps
    .filter((v) => v.p)
    .map((v) => ({
      id: v.id,
      label: v.label,
      tex: `(${texNumber(v.p![0], 3)},\\ ${texNumber(v.p![1], 3)})`,
    }));
  const right = vps.find((v) => v.id === 'blue-0')?.p;
  const left = vps.find((v) => v.id === 'blue-1')?.p;
  if (right && left && levelD !== null)
    rows.push({
      id: 'eq4',
      label: 'Eq 4, u_g = −d²/u_b',
      tex: `u_g = ${texNumber(left[0], 4)},\\quad -d^2/u_b = ${texNumber((-levelD * levelD) / right[0], 4)}`,
    });
  return rows;
}

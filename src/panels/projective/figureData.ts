/**
 * What the two drawings of the board show, from `derived.projective`: square-on, the figure in
 * board coordinates; in the picture, the same figure through the group's viewer (Eq 1), with
 * its edges and the board's circle cut where they pass behind the eye.
 */
import type { Vec2, Vec3 } from '../../core';
import { polar, toViewer } from '../../core';
import { DEG } from '../../core/units';
import type { LabState } from '../../state';
import type { ProjectiveDerived } from '../../state/projective';
import { UNIT_CIRCLE, boardFrame, onBoard } from '../../state/projective';
import type { FigureData } from './figureDrawing';

/** Nearer the eye's plane than this (viewer depth) a point is not drawn. */
const NEAR = 1e-3;

/** The board's circle, sampled. */
const CIRCLE: readonly Vec2[] = Array.from({ length: 241 }, (_, i): Vec2 => [
  Math.cos((i * Math.PI) / 120),
  Math.sin((i * Math.PI) / 120),
]);

/** The figure's edges in board coordinates: the hexagon, or the two triangles. */
function boardEdges(p: ProjectiveDerived): Vec2[][] {
  const pts = p.world.points;
  if (p.figure === 'pascal') return [[...pts, pts[0]!]];
  if (p.figure === 'riemann') return GRID.map((l) => [...l]);
  if (p.figure === 'desargues')
    return [
      [pts[0]!, pts[1]!, pts[2]!, pts[0]!],
      [pts[3]!, pts[4]!, pts[5]!, pts[3]!],
    ];
  return [];
}

/** The board's grid, u = k and v = k for k = −2…2, as far as the board goes. */
export const GRID: readonly (readonly Vec2[])[] = [-2, -1, 0, 1, 2].flatMap((k) => [
  Array.from({ length: 41 }, (_, i): Vec2 => [k, -2 + i / 10]),
  Array.from({ length: 41 }, (_, i): Vec2 => [-2 + i / 10, k]),
]);

function figureOf(p: ProjectiveDerived): FigureData['figure'] {
  return p.figure;
}

/**
 * How much of the board to show: the circle and its margin, and as far out as the theorem's
 * points where they are not too far (beyond that an arrow at the edge points their way).
 */
export function boardHalfWidth(p: ProjectiveDerived): number {
  if (p.figure === 'riemann') return 2.3;
  const w = p.world;
  const marks = [
    ...(w.pascal?.points ?? []),
    ...(w.brianchon ? [w.brianchon.point] : []),
    ...(w.desargues ? [w.desargues.centre, ...w.desargues.axis] : []),
  ];
  let reach = 1.6;
  for (const m of marks) {
    if (Math.abs(m[2]) < 1e-9) continue;
    const r = Math.max(Math.abs(m[0] / m[2]), Math.abs(m[1] / m[2])) * 1.15;
    if (r < 4) reach = Math.max(reach, r);
  }
  for (const q of w.points) reach = Math.max(reach, Math.abs(q[0]) * 1.15, Math.abs(q[1]) * 1.15);
  return Math.min(reach, 4);
}

/** The figure square-on: its true shape on the board. */
export function boardData(p: ProjectiveDerived): FigureData {
  const figure = figureOf(p);
  return {
    figure,
    points: p.world.points,
    algebraic: p.world.points,
    edges: boardEdges(p),
    conic: figure === 'desargues' ? [] : [CIRCLE],
    otherBranch: [],
    pascal: p.world.pascal,
    brianchon: p.world.brianchon,
    desargues: p.world.desargues,
    tangents:
      figure === 'brianchon' ? p.world.points.map((t) => polar(UNIT_CIRCLE, [t[0], t[1], 1])) : [],
  };
}

/** Board coordinates to the viewer's frame. */
export function viewerMap(state: LabState): (b: Vec2) => Vec3 {
  const frame = boardFrame(state.board);
  const yaw = state.yaw * DEG;
  const pitch = state.pitch * DEG;
  return (b) => toViewer(onBoard(frame, b), state.eye, yaw, pitch);
}

/**
 * A board polyline as the picture shows it: cut where it passes behind the eye (at depth NEAR)
 * into the runs in front, each projected by Eq 1. With `behind`, the runs behind the eye instead,
 * projected by the same formula (they land on the conic's other branch).
 */
export function seen(state: LabState, line: readonly Vec2[], behind = false): Vec2[][] {
  const toView = viewerMap(state);
  const d = state.d;
  const sign = behind ? -1 : 1;
  const runs: Vec2[][] = [];
  let run: Vec2[] = [];
  const proj = (q: Vec3): Vec2 => [(d * q[0]) / q[2], (d * q[1]) / q[2]];
  let prev: Vec3 | null = null;
  for (const b of line) {
    const q = toView(b);
    const inside = sign * q[2] > NEAR;
    if (prev) {
      const prevInside = sign * prev[2] > NEAR;
      if (inside !== prevInside) {
        // Where the segment crosses depth sign·NEAR.
        const t = (sign * NEAR - prev[2]) / (q[2] - prev[2]);
        const x: Vec3 = [
          prev[0] + t * (q[0] - prev[0]),
          prev[1] + t * (q[1] - prev[1]),
          sign * NEAR,
        ];
        if (inside) run = [proj(x)];
        else {
          run.push(proj(x));
          runs.push(run);
          run = [];
        }
      }
    }
    if (inside) run.push(proj(q));
    prev = q;
  }
  if (run.length > 1) runs.push(run);
  return runs.filter((r) => r.length > 1);
}

/** The figure in the picture of the group's viewer. */
export function pictureData(state: LabState, p: ProjectiveDerived): FigureData {
  const figure = figureOf(p);
  const dense = (poly: readonly Vec2[]): Vec2[] =>
    poly.flatMap((a, i) => {
      const b = poly[i + 1];
      if (!b) return [a];
      return Array.from({ length: 24 }, (_, k): Vec2 => [
        a[0] + ((b[0] - a[0]) * k) / 24,
        a[1] + ((b[1] - a[1]) * k) / 24,
      ]);
    });
  const conic = p.picture.conic;
  let tangents: Vec3[] = [];
  if (figure === 'brianchon' && conic)
    tangents = p.picture.algebraic.flatMap((t) => (t ? [polar(conic, [t[0], t[1], 1])] : []));
  const marks: { p: Vec3; label: string }[] = [];
  if (figure === 'riemann' && p.riemann) {
    const { u, v } = p.riemann.vanishing;
    marks.push(
      { p: [state.d * u[0], state.d * u[1], u[2]], label: 'V' },
      { p: [state.d * v[0], state.d * v[1], v[2]], label: 'U' },
    );
  }
  return {
    figure,
    named: true,
    marks,
    points: p.picture.points,
    algebraic: p.picture.algebraic,
    edges: boardEdges(p).flatMap((e) => seen(state, dense(e))),
    conic: figure === 'desargues' || !conic ? [] : seen(state, CIRCLE),
    // Dashed: the image of the circle's part behind the eye, the conic's other branch.
    otherBranch: figure === 'desargues' || !conic ? [] : seen(state, CIRCLE, true),
    pascal: p.picture.pascal,
    brianchon: p.picture.brianchon,
    desargues: p.picture.desargues,
    tangents,
  };
}

/**
 * How much of the picture plane to show: at least the field of view's half-width `hw`, and as
 * far out as the figure's points and the theorem's where they are not too far (four times `hw`),
 * so that a theorem whose points leave the frame can still be seen to hold.
 */
export function pictureHalfWidth(data: FigureData, hw: number): number {
  const marks: Vec3[] = [
    ...(data.pascal?.points ?? []),
    ...(data.brianchon ? [data.brianchon.point] : []),
    ...(data.desargues ? [data.desargues.centre, ...data.desargues.axis] : []),
    ...data.points.flatMap((p) => (p ? [[p[0], p[1], 1] as Vec3] : [])),
  ];
  let reach = hw;
  for (const m of marks) {
    if (Math.abs(m[2]) < 1e-9 * Math.hypot(...m)) continue;
    const r = Math.max(Math.abs(m[0] / m[2]), (Math.abs(m[1] / m[2]) * 4) / 3) * 1.1;
    if (r <= 4 * hw) reach = Math.max(reach, r);
  }
  return reach;
}

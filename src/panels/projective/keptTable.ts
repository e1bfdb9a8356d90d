/**
 * Klein's definition made visible (§1): a small live table of what the change of view — from
 * the board square-on to the viewer's picture — changed (lengths, angles, ratios of lengths)
 * and what it kept (incidence, the cross-ratio, being a conic).
 */
import type { Vec2 } from '../../core';
import type { ProjectiveDerived } from '../../state/projective';
import { h, setAttr, setText } from '../panel';
import { pointNames } from './figureDrawing';
import type { TableText } from '../worksheet';

/** Two values count as one below this (the rows that stay). */
export const KEPT_TOLERANCE = 1e-9;

interface Row {
  readonly id: string;
  readonly what: string;
  /** true: projective geometry says it stays; false: it changes with the view. */
  readonly kept: boolean;
  readonly board: number | string | null;
  readonly picture: number | string | null;
}

function dist(p: Vec2, q: Vec2): number {
  return Math.hypot(q[0] - p[0], q[1] - p[1]);
}

function angleAt(a: Vec2, b: Vec2, c: Vec2): number {
  const u = [a[0] - b[0], a[1] - b[1]];
  const v = [c[0] - b[0], c[1] - b[1]];
  return (
    (Math.abs(Math.atan2(u[0]! * v[1]! - u[1]! * v[0]!, u[0]! * v[0]! + u[1]! * v[1]!)) * 180) /
    Math.PI
  );
}

/** A residual as "0" to rounding, with its size. */
export function residualText(r: number): string {
  if (r === 0) return '0';
  const [m, e] = r.toExponential(1).split('e');
  const sup = (e ?? '')
    .replace('-', '⁻')
    .replace('+', '')
    .replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]!);
  return r < 1e-9 ? `0 (to rounding: ${m} × 10${sup})` : `${m} × 10${sup}`;
}

function shown(v: number | string | null, row: Row): string {
  if (v === null) return '—';
  if (typeof v === 'string') return v;
  if (row.id.startsWith('incidence')) return residualText(v);
  if (row.id === 'angle') return `${v.toFixed(2)}°`;
  return v.toPrecision(6);
}

function rows(p: ProjectiveDerived): Row[] {
  const [a, b, c] = p.world.points as [Vec2, Vec2, Vec2];
  const seen = p.picture.points;
  const [pa, pb, pc] = [seen[0], seen[1], seen[2]];
  const all = pa && pb && pc;
  const names = pointNames(p.figure);
  const [A, B, C] = names as [string, string, string];
  const out: Row[] = [
    {
      id: 'length',
      what: `the length ${A}${B}`,
      kept: false,
      board: dist(a, b),
      picture: all ? dist(pa, pb) : null,
    },
    {
      id: 'angle',
      what: `the angle ${A}${B}${C}`,
      kept: false,
      board: angleAt(a, b, c),
      picture: all ? angleAt(pa, pb, pc) : null,
    },
    {
      id: 'ratio',
      what: `the ratio ${A}${B} : ${B}${C}`,
      kept: false,
      board: dist(a, b) / dist(b, c),
      picture: all ? dist(pa, pb) / dist(pb, pc) : null,
    },
  ];
  const w = p.world;
  const q = p.picture;
  if (p.figure === 'pascal')
    out.push({
      id: 'incidence-pascal',
      what: 'X, Y, Z on one line (Pascal)',
      kept: true,
      board: w.pascal?.residual ?? null,
      picture: q.pascal?.residual ?? null,
    });
  if (p.figure === 'brianchon')
    out.push({
      id: 'incidence-brianchon',
      what: 'the three diagonals through one point (Brianchon)',
      kept: true,
      board: w.brianchon?.residual ?? null,
      picture: q.brianchon?.residual ?? null,
    });
  if (p.figure === 'desargues')
    out.push(
      {
        id: 'incidence-centre',
        what: 'AA′, BB′, CC′ through one point O',
        kept: true,
        board: w.desargues?.centreResidual ?? null,
        picture: q.desargues?.centreResidual ?? null,
      },
      {
        id: 'incidence-axis',
        what: 'X, Y, Z on one line (Desargues)',
        kept: true,
        board: w.desargues?.axisResidual ?? null,
        picture: q.desargues?.axisResidual ?? null,
      },
    );
  if (p.figure === 'pascal')
    out.push({
      id: 'cross-ratio',
      what: 'the cross-ratio (X, Y; Z, W), W where the Pascal line meets AD',
      kept: true,
      board: w.crossRatio,
      picture: q.crossRatio,
    });
  if (p.figure !== 'desargues')
    out.push({
      id: 'conic',
      what: 'the circle’s picture is a conic',
      kept: true,
      board: 'a circle (an ellipse)',
      picture: q.conicKind === 'degenerate' ? 'a line (edge-on)' : `a ${q.conicKind}`,
    });
  return out;
}

/** The verdict on one row, computed from its two values. */
function verdict(row: Row): string {
  const { board, picture } = row;
  if (board === null || picture === null) return row.kept ? 'kept (not measurable here)' : '—';
  if (typeof board === 'string' || typeof picture === 'string')
    return picture.toString().startsWith('a line') ? 'lost: seen edge-on' : 'kept: a conic';
  const same = row.id.startsWith('incidence')
    ? board <= KEPT_TOLERANCE && picture <= KEPT_TOLERANCE
    : Math.abs(board - picture) <= KEPT_TOLERANCE * Math.max(1, Math.abs(board));
  if (row.kept) return same ? 'kept' : 'changed!';
  return same ? 'the same from here' : 'changed';
}

export interface KeptTable {
  readonly element: HTMLElement;
  update(p: ProjectiveDerived): void;
  /** The table as shown, for a worksheet. */
  text(): TableText;
}

export function createKeptTable(): KeptTable {
  const body = h('tbody');
  const table = h(
    'table',
    { class: 'kept-table', 'data-readout': 'kept' },
    h('caption', {}, 'What the change of view changed, and what it kept'),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col' }, ''),
        h('th', { scope: 'col' }, 'on the board'),
        h('th', { scope: 'col' }, 'in the picture'),
        h('th', { scope: 'col' }, ''),
      ),
    ),
    body,
  );
  let shape = '';
  let cells: HTMLElement[][] = [];
  return {
    text: () => ({
      caption: 'What the change of view changed, and what it kept (§1, Fig 4)',
      head: ['', 'on the board', 'in the picture', ''],
      rows: cells.map((row) => row.map((c) => c.textContent ?? '')),
    }),
    element: h('div', { class: 'table-scroll' }, table),
    update(p) {
      const rs = rows(p);
      const now = rs.map((r) => r.id).join();
      if (now !== shape) {
        shape = now;
        cells = rs.map(() => [h('th', { scope: 'row' }), h('td'), h('td'), h('td')]);
        body.replaceChildren(...cells.map((c, i) => h('tr', { 'data-row': rs[i]!.id }, ...c)));
      }
      rs.forEach((r, i) => {
        const [what, board, picture, v] = cells[i]!;
        setText(what!, r.what);
        setText(board!, shown(r.board, r));
        setText(picture!, shown(r.picture, r));
        setAttr(board!, 'data-value', String(r.board));
        setAttr(picture!, 'data-value', String(r.picture));
        const text = verdict(r);
        setText(v!, text);
        setAttr(v!, 'class', r.kept ? 'kept' : 'changed');
      });
    },
  };
}

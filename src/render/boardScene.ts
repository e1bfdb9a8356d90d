/**
 * The projective panel's board (§1, Fig 4) in the scene's 3-D world: its square, its circle and
 * its figure (Pascal's or Brianchon's hexagon, Desargues's two triangles, the grid), where the
 * `board` key stands it, so that the eye dragged in the scene is seen moving about it.
 */
import {
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
} from 'three';
import type { Vec2 } from '../core';
import type { LabState } from '../state';
import { boardFrame, figurePoints, onBoard } from '../state/projective';
import type { Disposer } from './axes';
import { toThree } from './worldMeshes';

/** Half the board's side, in board units (its circle has radius 1). */
const HALF = 1.3;

/** What the board shows depends on: the board and its figure. */
export const boardKey = (s: LabState): string =>
  JSON.stringify([s.board, s.figure, s.hexagon, s.triangles]);

/** The board of `s` as three.js objects, their resources given to `d`. */
export function createBoardMeshes(s: LabState, d: Disposer): Group {
  const frame = boardFrame(s.board);
  const at = (p: Vec2) => toThree(onBoard(frame, p));
  const line = (pts: readonly Vec2[], color: string, closed = false): Line => {
    const g = d.add(new BufferGeometry());
    g.setAttribute(
      'position',
      new Float32BufferAttribute(
        pts.flatMap((p) => at(p).toArray()),
        3,
      ),
    );
    const m = d.add(new LineBasicMaterial({ color }));
    return closed ? new LineLoop(g, m) : new Line(g, m);
  };
  const group = new Group();
  group.name = 'board';
  // The board itself: a pale square, seen from both sides.
  const square: Vec2[] = [
    [-HALF, -HALF],
    [HALF, -HALF],
    [HALF, HALF],
    [-HALF, HALF],
  ];
  const face = d.add(new BufferGeometry());
  const [a, b, c, e] = square.map(at);
  face.setAttribute(
    'position',
    new Float32BufferAttribute(
      [a, b, c, a, c, e].flatMap((v) => v!.toArray()),
      3,
    ),
  );
  group.add(
    new Mesh(
      face,
      d.add(
        new MeshBasicMaterial({
          color: '#f1e9d2',
          transparent: true,
          opacity: 0.8,
          side: DoubleSide,
        }),
      ),
    ),
    line(square, '#8a7f66', true),
  );
  const circle = Array.from({ length: 96 }, (_, i): Vec2 => [
    Math.cos((i * Math.PI) / 48),
    Math.sin((i * Math.PI) / 48),
  ]);
  if (s.figure !== 'desargues') group.add(line(circle, '#1d1d1f', true));
  const pts = figurePoints(s);
  if (s.figure === 'pascal') group.add(line(pts, '#1d1d1f', true));
  if (s.figure === 'desargues')
    group.add(line(pts.slice(0, 3), '#2f6fd6', true), line(pts.slice(3), '#b06d00', true));
  if (s.figure === 'riemann')
    for (const k of [-1, 0, 1])
      group.add(
        line(
          [
            [k, -HALF],
            [k, HALF],
          ],
          '#8a7f66',
        ),
        line(
          [
            [-HALF, k],
            [HALF, k],
          ],
          '#8a7f66',
        ),
      );
  const dot = d.add(new SphereGeometry(0.045, 12, 8));
  const ink = d.add(new MeshBasicMaterial({ color: '#1f5fbf' }));
  if (s.figure !== 'riemann')
    for (const p of pts) {
      const m = new Mesh(dot, ink);
      m.position.copy(at(p));
      group.add(m);
    }
  return group;
}

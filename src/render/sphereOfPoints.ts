/**
 * A unit sphere in a 3-D view with curves drawn on it and named points: the projective panel's
 * Riemann sphere and sphere of directions (§1, note 14). Points are given in a frame with z up
 * (the Riemann sphere's: its north pole N is (0, 0, 1)); three.js has y up.
 */
import {
  BufferGeometry,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  SphereGeometry,
} from 'three';
import type { Vec3 } from '../core';
import { Disposer, label } from './axes';
import type { View3D } from './view3d';

export interface SphereCurve {
  readonly points: readonly Vec3[];
  readonly color: string;
  /** Drawn fainter: a curve's other half, say. */
  readonly faint?: boolean;
}

export interface SphereMark {
  readonly p: Vec3;
  readonly text: string;
  readonly color: string;
}

/** z up to three.js's y up, the view facing the reader. */
const toThree = (p: Vec3): [number, number, number] => [p[0], p[2], -p[1]];

export function createSphereOfPoints(view: View3D): {
  update(curves: readonly SphereCurve[], marks: readonly SphereMark[]): void;
  dispose(): void;
} {
  const fixed = new Disposer();
  const sphere = new Mesh(
    fixed.add(new SphereGeometry(0.995, 48, 24)),
    fixed.add(
      new MeshStandardMaterial({
        color: '#dfe6f2',
        transparent: true,
        opacity: 0.5,
        roughness: 0.9,
      }),
    ),
  );
  const dynamic = new Group();
  view.scene.add(sphere, dynamic);
  let d = new Disposer();
  return {
    update(curves, marks) {
      dynamic.clear();
      d.dispose();
      d = new Disposer();
      for (const c of curves) {
        const g = d.add(new BufferGeometry());
        g.setAttribute(
          'position',
          new Float32BufferAttribute(
            c.points.flatMap((p) => toThree([p[0] * 1.004, p[1] * 1.004, p[2] * 1.004])),
            3,
          ),
        );
        const m = d.add(
          new LineBasicMaterial({
            color: c.color,
            transparent: !!c.faint,
            opacity: c.faint ? 0.45 : 1,
          }),
        );
        dynamic.add(new Line(g, m));
      }
      for (const mark of marks) {
        const dot = new Mesh(
          d.add(new SphereGeometry(0.04, 12, 8)),
          d.add(new MeshBasicMaterial({ color: mark.color })),
        );
        dot.position.set(...toThree(mark.p));
        const tag = label(mark.text, mark.color, d, 0.24);
        tag.position.set(...toThree([mark.p[0] * 1.18, mark.p[1] * 1.18, mark.p[2] * 1.18]));
        dynamic.add(dot, tag);
      }
      view.requestDraw();
    },
    dispose() {
      view.scene.remove(sphere, dynamic);
      d.dispose();
      fixed.dispose();
    },
  };
}

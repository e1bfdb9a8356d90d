/**
 * Rodrigues' construction on the unit sphere (Fig 18, Fig 19, Appendix 2): the poles P and Q of
 * two turns, the pole R of their composite, its conjugate S, and the spherical triangle PQR
 * drawn with great-circle arcs.
 */
import {
  CatmullRomCurve3,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  SphereGeometry,
  TubeGeometry,
  Vector3,
} from 'three';
import type { Vec3 } from '../core';
import { Disposer, axisTriad, label } from './axes';
import type { View3D } from './view3d';

export interface ComposePoints {
  readonly p: Vec3;
  readonly q: Vec3;
  readonly r: Vec3;
  readonly s: Vec3;
}

/** Points along the shorter great circle from a to b (unit vectors), slightly above the sphere. */
function arc(a: Vec3, b: Vec3, lift = 1.006, steps = 48): Vector3[] {
  const va = new Vector3(...a).normalize();
  const vb = new Vector3(...b).normalize();
  const angle = va.angleTo(vb);
  const out: Vector3[] = [];
  for (let i = 0; i <= steps; i++) {
    const t = i / steps;
    if (angle < 1e-9) out.push(va.clone().multiplyScalar(lift));
    else {
      const s = Math.sin(angle);
      const p = va
        .clone()
        .multiplyScalar(Math.sin((1 - t) * angle) / s)
        .add(vb.clone().multiplyScalar(Math.sin(t * angle) / s));
      out.push(p.multiplyScalar(lift));
    }
  }
  return out;
}

export function createComposeScene(view: View3D): {
  update(points: ComposePoints): void;
  dispose(): void;
} {
  const disposer = new Disposer();
  const sphere = new Mesh(
    disposer.add(new SphereGeometry(1, 64, 32)),
    disposer.add(
      new MeshStandardMaterial({
        color: '#dfe6f2',
        transparent: true,
        opacity: 0.55,
        roughness: 0.9,
      }),
    ),
  );
  const axes = axisTriad(['x', 'y', 'z'], 1.45, disposer, 0.01);
  const dynamic = new Group();
  view.scene.add(sphere, axes, dynamic);
  let dynamicDisposer = new Disposer();

  const marker = (v: Vec3, color: string, text: string, d: Disposer): Group => {
    const g = new Group();
    const dot = new Mesh(
      d.add(new SphereGeometry(0.045, 16, 12)),
      d.add(new MeshBasicMaterial({ color })),
    );
    dot.position.set(...v);
    const tag = label(text, color, d, 0.26);
    tag.position.set(v[0] * 1.16, v[1] * 1.16, v[2] * 1.16);
    const spoke = new Mesh(
      d.add(
        new TubeGeometry(
          new CatmullRomCurve3([new Vector3(0, 0, 0), new Vector3(...v)]),
          2,
          0.006,
          6,
        ),
      ),
      d.add(new MeshBasicMaterial({ color, transparent: true, opacity: 0.6 })),
    );
    g.add(dot, tag, spoke);
    return g;
  };
  const edge = (a: Vec3, b: Vec3, color: string, d: Disposer): Mesh =>
    new Mesh(
      d.add(new TubeGeometry(new CatmullRomCurve3(arc(a, b)), 48, 0.011, 6)),
      d.add(new MeshBasicMaterial({ color })),
    );

  return {
    update({ p, q, r, s }) {
      view.scene.remove(dynamic);
      dynamic.clear();
      dynamicDisposer.dispose();
      dynamicDisposer = new Disposer();
      const d = dynamicDisposer;
      dynamic.add(
        marker(p, '#c0392b', 'P', d),
        marker(q, '#1f6fb2', 'Q', d),
        marker(r, '#1e8449', 'R', d),
        marker(s, '#7d3c98', 'S', d),
        edge(p, q, '#333333', d),
        edge(p, r, '#c0392b', d),
        edge(q, r, '#1f6fb2', d),
        edge(p, s, '#c0392b', d),
        edge(q, s, '#1f6fb2', d),
      );
      view.scene.add(dynamic);
    },
    dispose() {
      view.scene.remove(sphere, axes, dynamic);
      dynamicDisposer.dispose();
      disposer.dispose();
    },
  };
}

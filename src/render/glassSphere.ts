/**
 * §1's glass sphere around the eye, in the scene panel's 3-D overview: a pane of glass bent
 * round the eye at the picture plane's distance (so the flat picture touches it on the line of
 * sight, as the gnomonic map's plane does), the points where the scene's rays to the eye pierce
 * it, and the patch of the sphere that the picture shows: the picture's frame carried back
 * through its map (great-circle arcs for linear perspective, other curves for the other maps).
 */
import {
  BufferGeometry,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Points,
  PointsMaterial,
  SphereGeometry,
} from 'three';
import type { PictureProjection, Vec3 } from '../core';
import { directionFromViewer, inverseProjection } from '../core';
import { Disposer } from './axes';
import { toThree } from './worldMeshes';

export interface GlassSphereState {
  readonly eye: Vec3;
  /** Radians. */
  readonly yaw: number;
  readonly pitch: number;
  /** The sphere's radius: the picture plane's distance. */
  readonly d: number;
  readonly projection: PictureProjection;
  /** Radians. */
  readonly balance: number;
  /** Half the picture's width and height, in picture units (its frame). */
  readonly halfWidth: number;
  readonly halfHeight: number;
  /** Points of the scene whose rays to the eye are marked where they pierce the sphere. */
  readonly points: readonly Vec3[];
}

export interface GlassSphere {
  readonly group: Group;
  update(s: GlassSphereState): void;
  dispose(): void;
}

export function createGlassSphere(): GlassSphere {
  const d = new Disposer();
  const group = new Group();
  group.name = 'glass-sphere';
  const glass = new Mesh(
    d.add(new SphereGeometry(1, 48, 32)),
    d.add(
      new MeshBasicMaterial({
        color: '#9cc7e8',
        transparent: true,
        opacity: 0.18,
        depthWrite: false,
      }),
    ),
  );
  const rimGeometry = d.add(new BufferGeometry());
  const rim = new LineSegments(rimGeometry, d.add(new LineBasicMaterial({ color: '#1f5fbf' })));
  const pierceGeometry = d.add(new BufferGeometry());
  const pierced = new Points(
    pierceGeometry,
    d.add(new PointsMaterial({ color: '#c0392b', size: 0.09, sizeAttenuation: true })),
  );
  group.add(glass, rim, pierced);

  return {
    group,
    update(s) {
      const eye = toThree(s.eye);
      glass.position.copy(eye);
      glass.scale.setScalar(s.d);
      /** A direction of the viewer's frame as a point of the sphere, in three.js's frame. */
      const onSphere = (v: Vec3): [number, number, number] => {
        const w = directionFromViewer(v, s.yaw, s.pitch);
        const p = toThree([s.eye[0] + s.d * w[0], s.eye[1] + s.d * w[1], s.eye[2] + s.d * w[2]]);
        return [p.x, p.y, p.z];
      };
      // The frame's edge, sampled, carried back through the map (none where it is off the map).
      const edge: [number, number][] = [];
      const n = 48;
      const [a, b] = [s.halfWidth, s.halfHeight];
      for (let i = 0; i < n; i++) edge.push([-a + (2 * a * i) / n, b]);
      for (let i = 0; i < n; i++) edge.push([a, b - (2 * b * i) / n]);
      for (let i = 0; i < n; i++) edge.push([a - (2 * a * i) / n, -b]);
      for (let i = 0; i < n; i++) edge.push([-a, -b + (2 * b * i) / n]);
      const segments: number[] = [];
      for (let i = 0; i < edge.length; i++) {
        const p = inverseProjection(s.projection, edge[i]!, s.d, s.balance);
        const q = inverseProjection(s.projection, edge[(i + 1) % edge.length]!, s.d, s.balance);
        if (p && q) segments.push(...onSphere(p), ...onSphere(q));
      }
      rimGeometry.setAttribute('position', new Float32BufferAttribute(segments, 3));
      rimGeometry.computeBoundingSphere();
      const dots: number[] = [];
      for (const p of s.points) {
        const v = [p[0] - s.eye[0], p[1] - s.eye[1], p[2] - s.eye[2]];
        const len = Math.hypot(v[0]!, v[1]!, v[2]!);
        if (!(len > 0)) continue;
        const q = toThree([
          s.eye[0] + (s.d * v[0]!) / len,
          s.eye[1] + (s.d * v[1]!) / len,
          s.eye[2] + (s.d * v[2]!) / len,
        ]);
        dots.push(q.x, q.y, q.z);
      }
      pierceGeometry.setAttribute('position', new Float32BufferAttribute(dots, 3));
      pierceGeometry.computeBoundingSphere();
    },
    dispose() {
      d.dispose();
    },
  };
}

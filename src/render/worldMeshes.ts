/**
 * The world of §2 as solid, shaded three.js meshes. The article's frame is left-handed (x right,
 * y up, z forward); three.js is right-handed with the camera looking down −z, so a point
 * (x, y, z) of the article is (x, y, −z) here.
 */
import {
  BufferGeometry,
  CurvePath,
  DoubleSide,
  Float32BufferAttribute,
  Group,
  LineCurve3,
  Mesh,
  MeshStandardMaterial,
  PlaneGeometry,
  TubeGeometry,
  Vector3,
} from 'three';
import type { Vec3 } from '../core';
import { figure6Boxes } from '../core';
import type { World } from '../state';
import type { Disposer } from './axes';

/** The article's point (x, y, z) in three.js coordinates. */
export const toThree = (p: Vec3): Vector3 => new Vector3(p[0], p[1], -p[2]);

function boxMesh(corners: readonly Vec3[], color: string, d: Disposer): Mesh {
  const faces = [
    [0, 1, 2, 3],
    [4, 7, 6, 5],
    [0, 4, 5, 1],
    [1, 5, 6, 2],
    [2, 6, 7, 3],
    [3, 7, 4, 0],
  ];
  const pos: number[] = [];
  for (const [a, b, c, e] of faces) {
    for (const i of [a, b, c, a, c, e]) {
      const v = toThree(corners[i!]!);
      pos.push(v.x, v.y, v.z);
    }
  }
  const g = d.add(new BufferGeometry());
  g.setAttribute('position', new Float32BufferAttribute(pos, 3));
  g.computeVertexNormals();
  return new Mesh(
    g,
    d.add(new MeshStandardMaterial({ color, roughness: 0.7, side: DoubleSide, flatShading: true })),
  );
}

/** Solid geometry for a world: boxes as boxes, every other line as a tube, a floor where there is one. */
export function createWorldMeshes(world: World, scene: string, d: Disposer): Group {
  const g = new Group();
  if (scene === 'boxes') {
    for (const b of figure6Boxes()) g.add(boxMesh(b.corners, b.color, d));
  } else {
    for (const line of world.lines) {
      if (line.points.length < 2) continue;
      const path = new CurvePath<Vector3>();
      for (let i = 0; i + 1 < line.points.length; i++)
        path.add(new LineCurve3(toThree(line.points[i]!), toThree(line.points[i + 1]!)));
      const radius = scene === 'arches' ? 0.05 * (line.width ?? 1) : 0.012 * (line.width ?? 1);
      const tube = d.add(
        new TubeGeometry(path, Math.max(2, line.points.length * 2), radius, 8, false),
      );
      g.add(new Mesh(tube, d.add(new MeshStandardMaterial({ color: line.color, roughness: 0.6 }))));
    }
  }
  if (scene === 'arches') {
    const floor = new Mesh(
      d.add(new PlaneGeometry(60, 80)),
      d.add(new MeshStandardMaterial({ color: '#e8dfcd', roughness: 0.95 })),
    );
    floor.rotation.x = -Math.PI / 2;
    floor.position.set(0, -3.01, -30);
    // The solid pictures draw their own ground, to the horizon; the overview keeps this one.
    floor.name = 'floor';
    g.add(floor);
  }
  return g;
}

/**
 * The letter "t" of Figs 16 and 20 as a solid: a lower-case t in the x–y plane, face towards +z
 * at the identity, stem along +y, crossbar above the middle, foot curling towards +x. Front and
 * back faces have different colours, so each of the 24 axis-aligned orientations looks different.
 */
import { ExtrudeGeometry, Group, Mesh, MeshStandardMaterial, Shape, Vector2 } from 'three';
import { tOutlinePoints } from '../core';

export const T_COLORS = { front: '#f08a24', back: '#6a4fc2', side: '#e9e4d8' } as const;

/** The outline of the t as a three.js shape, from the core's outline (one source for both). */
export function tOutline(): Shape {
  return new Shape(tOutlinePoints().map(([x, y]) => new Vector2(x, y)));
}

/** The extruded t, centred on z = 0, with materials [back, front, side]. */
export function createT(depth = 0.28): { group: Group; dispose: () => void } {
  const geometry = new ExtrudeGeometry(tOutline(), {
    depth,
    bevelEnabled: false,
    curveSegments: 16,
  });
  geometry.translate(0, 0, -depth / 2);
  // Group 0 holds both lids, the back (z = −depth/2) first, then the front: split them.
  const lids = geometry.groups[0]!;
  const sides = geometry.groups[1]!;
  const half = lids.count / 2;
  geometry.clearGroups();
  geometry.addGroup(lids.start, half, 0);
  geometry.addGroup(lids.start + half, half, 1);
  geometry.addGroup(sides.start, sides.count, 2);
  const materials = [
    new MeshStandardMaterial({ color: T_COLORS.back, roughness: 0.6 }),
    new MeshStandardMaterial({ color: T_COLORS.front, roughness: 0.5 }),
    new MeshStandardMaterial({ color: T_COLORS.side, roughness: 0.8 }),
  ];
  const mesh = new Mesh(geometry, materials);
  mesh.name = 't';
  const group = new Group();
  group.add(mesh);
  return {
    group,
    dispose() {
      geometry.dispose();
      materials.forEach((m) => m.dispose());
    },
  };
}

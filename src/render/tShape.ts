/**
 * The letter "t" of Figs 16 and 20 as a solid: a lower-case t in the x–y plane, face towards +z
 * at the identity, stem along +y, crossbar above the middle, foot curling towards +x. Front and
 * back faces have different colours, so each of the 24 axis-aligned orientations looks different.
 */
import { ExtrudeGeometry, Group, Mesh, MeshStandardMaterial, Shape } from 'three';

export const T_COLORS = { front: '#f08a24', back: '#6a4fc2', side: '#e9e4d8' } as const;

/** The outline of the t (counter-clockwise), about 2 units tall, centred near the origin. */
export function tOutline(): Shape {
  const s = new Shape();
  s.moveTo(-0.16, 1.0);
  s.lineTo(-0.16, 0.6);
  s.lineTo(-0.46, 0.6);
  s.lineTo(-0.46, 0.34);
  s.lineTo(-0.16, 0.34);
  s.lineTo(-0.16, -0.36);
  s.quadraticCurveTo(-0.16, -0.82, 0.26, -0.82); // the foot, outside
  s.quadraticCurveTo(0.52, -0.82, 0.62, -0.56);
  s.lineTo(0.42, -0.5); // its tip
  s.quadraticCurveTo(0.36, -0.56, 0.26, -0.56); // the foot, inside
  s.quadraticCurveTo(0.16, -0.56, 0.16, -0.3);
  s.lineTo(0.16, 0.34);
  s.lineTo(0.5, 0.34);
  s.lineTo(0.5, 0.6);
  s.lineTo(0.16, 0.6);
  s.lineTo(0.16, 0.95);
  s.closePath();
  return s;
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

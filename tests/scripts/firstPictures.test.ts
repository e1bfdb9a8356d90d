import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Quaternion, Vector3 } from 'three';
import { tOutlinePoints } from '../../src/core';
import { DEFAULT_STATE, derive, reconcile } from '../../src/state';
import { FIRST_PICTURES } from '../../src/panels/firstPicture';
import type { FirstPicture } from '../../src/panels/firstPicture';
import { PLACEHOLDERS } from '../../src/panels/placeholderTable';
import { VIEW_CAMERAS } from '../../src/panels/viewCameras';
import { firstPictures, moduleText } from '../../scripts/drawFirstPictures';

const drawn = firstPictures();

/** Every point of a path's data, as [x, y]. */
const points = (d: string): [number, number][] => {
  const out: [number, number][] = [];
  for (const m of d.matchAll(/[ML](-?[\d.]+) (-?[\d.]+)/g)) out.push([Number(m[1]), Number(m[2])]);
  return out;
};
const all = (p: FirstPicture): [number, number][] => p.paths.flatMap(([, d]) => points(d));
const has = (p: FirstPicture, at: readonly [number, number], within = 0.11): boolean =>
  all(p).some(([x, y]) => Math.abs(x - at[0]) <= within && Math.abs(y - at[1]) <= within);

describe('the first pictures (npm run first-pictures)', () => {
  it('are written as the core draws them now, one module for each kind', () => {
    for (const [kind, picture] of Object.entries(drawn)) {
      const file = readFileSync(`src/panels/firstPictures/${kind}.ts`, 'utf8');
      // Else the default state or the core changed since: run `npm run first-pictures`.
      expect(file, kind).toBe(moduleText(picture));
    }
  });

  it('cover every kind a placeholder is made for, each in the frame and shape it says', () => {
    expect(Object.keys(FIRST_PICTURES).sort()).toEqual(Object.keys(PLACEHOLDERS).sort());
    for (const [kind, entry] of Object.entries(FIRST_PICTURES)) {
      const picture = drawn[kind === 'q8' ? 'rotation' : kind]!;
      expect(picture.frame, kind).toBe(entry.frame);
      expect(picture.width / picture.height, kind).toBeCloseTo(entry.wide ? 8 / 5 : 4 / 3, 9);
    }
  });

  it('lie within their view boxes, and are light (a few kilobytes each)', () => {
    for (const [kind, p] of Object.entries(drawn)) {
      const pts = all(p);
      expect(pts.length, kind).toBeGreaterThan(10);
      const margin = 0.1 * p.width;
      for (const [x, y] of pts) {
        expect(x, kind).toBeGreaterThan(-margin);
        expect(x, kind).toBeLessThan(p.width + margin);
        expect(y, kind).toBeGreaterThan(-margin);
        expect(y, kind).toBeLessThan(p.height + margin);
      }
      for (const [, , x, y] of p.labels) {
        expect(x >= 0 && x <= p.width && y >= 0 && y <= p.height, `${kind} label`).toBe(true);
      }
      expect(moduleText(p).length, kind).toBeLessThan(10_000);
    }
  });

  it('draw the t where three.js’s own camera puts it: the rotation view’s first state (Eq 9, W6)', () => {
    // The rotation view's camera (panels/viewCameras.ts) as three.js makes it.
    const { position, target, fov } = VIEW_CAMERAS.rotation;
    const camera = new PerspectiveCamera(fov, 4 / 3, 0.05, 100);
    camera.position.set(...position);
    camera.lookAt(...target);
    camera.updateMatrixWorld();
    const [w, x, y, z] = derive(reconcile(DEFAULT_STATE)).quat;
    const q = new Quaternion(x, y, z, w);
    const seen = (p: Vector3): [number, number] => {
      const v = p.applyQuaternion(q).project(camera);
      return [((v.x + 1) / 2) * 400, ((1 - v.y) / 2) * 300];
    };
    const rotation = drawn.rotation!;
    // Every point of the t's outline is on the lid that faces the eye (here its front, +z).
    for (const [px, py] of tOutlinePoints())
      expect(has(rotation, seen(new Vector3(px, py, 0.14))), `(${px}, ${py})`).toBe(true);
    // The tip of the world's y axis, 1.7 up.
    expect(has(rotation, seen(new Vector3(0, 1.7, 0).applyQuaternion(q.clone().invert())))).toBe(
      true,
    );
  });

  it('draw the boxes of Fig 6 by Eq 1 in the picture panel’s frame (u = x/z, v = y/z at d = 1)', () => {
    const picture = drawn.picture!;
    // The picture's half-width is d·tan 45° = 1 unit, 380 SVG units (800 wide, 20 margin).
    const at = (p: readonly [number, number, number]): [number, number] => [
      400 + 380 * (p[0] / p[2]),
      300 - 380 * (p[1] / p[2]),
    ];
    // The green box's near top corners, and the blue box's top corner of W4 (1, −1, 4).
    for (const corner of [
      [-3, 1, 5],
      [-1, 1, 5],
      [1, -1, 4],
    ] as const)
      expect(has(picture, at(corner)), corner.join(', ')).toBe(true);
    expect(has(picture, [172, 224])).toBe(true);
    // The camera panel's own picture: the same drawing in its frame, with the plate of §2.2.
    expect(drawn.camera!.paths.length).toBeGreaterThan(picture.paths.length);
  });

  it('draw Airy’s r(θ) through r(1) = 1.0244 (Eq 26, W12)', () => {
    const airy = drawn.airy!;
    // The plot's frame (scripts/drawFirstPictures.ts): θ from 0 to 2.7 over 44–386, r from 0 to 4.2 over 210–14.
    const X = (t: number) => 44 + (t / 2.7) * 342;
    const Y = (r: number) => 210 - (r / 4.2) * 196;
    const curve = airy.paths.find(([i]) => airy.styles[i]!.stroke === '#2f6fd6')!;
    const near = points(curve[1]).filter(([x]) => Math.abs(x - X(1)) < 2.5);
    expect(near.length).toBeGreaterThan(0);
    for (const [, y] of near) expect(Math.abs(y - Y(1.0244))).toBeLessThan(1.5);
  });
});

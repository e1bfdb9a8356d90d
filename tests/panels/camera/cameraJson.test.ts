/**
 * The recovered camera as JSON, checked against three.js itself: a PerspectiveCamera with the
 * exported fov, aspect and quaternion, placed at the eye, puts scene points where the
 * article's Eq 1 puts them (the article's (x, y, z) is three.js's (x, y, −z)).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { PerspectiveCamera, Quaternion, Vector3 } from 'three';
import type { Vec3 } from '../../../src/core';
import { directionToRolledViewer, projectLinear } from '../../../src/core';
import { cameraJson } from '../../../src/panels/camera/cameraJson';

const DEG = Math.PI / 180;

describe('cameraJson', () => {
  it('matches three.js’s projection for any yaw, pitch, roll and d', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -80, max: 80, noNaN: true }),
        fc.double({ min: -80, max: 80, noNaN: true }),
        fc.double({ min: -60, max: 60, noNaN: true }),
        fc.double({ min: 0.3, max: 3, noNaN: true }),
        (yaw, pitch, roll, d) => {
          const json = cameraJson(
            { d, yaw, pitch, roll, principal: [0, 0] },
            { halfWidth: 1, halfHeight: 0.75 },
            'half-widths',
          );
          expect(json.horizontalFov).toBeCloseTo((2 * Math.atan(1 / d)) / DEG, 9);
          const cam = new PerspectiveCamera(json.threejs.fov, json.threejs.aspect, 0.01, 100);
          cam.quaternion.copy(new Quaternion(...json.threejs.quaternion));
          cam.updateMatrixWorld();
          // A point in front of the viewer, in the article's frame.
          const inView = directionToRolledViewer([0.3, -0.2, 1], 0, 0, 0);
          const p: Vec3 = [inView[0], inView[1], inView[2]];
          // Where the article's viewer frame puts it...
          const q = directionToRolledViewer(p, yaw * DEG, pitch * DEG, roll * DEG);
          if (q[2] < 0.2) return;
          const [u, v] = projectLinear(q, d)!;
          // ...and where three.js puts it (NDC: x from −1 to 1 across the width).
          const ndc = new Vector3(p[0], p[1], -p[2]).project(cam);
          expect(ndc.x).toBeCloseTo(u / 1, 9);
          expect(ndc.y).toBeCloseTo(v / 0.75, 9);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('writes the article’s numbers beside three.js’s', () => {
    const json = cameraJson(
      { d: 1, yaw: 30, pitch: 0, roll: 0, principal: [0, 0] },
      { halfWidth: 1, halfHeight: 0.75 },
      'picture units of Eq 1',
    );
    expect(json).toMatchObject({ d: 1, yaw: 30, pitch: 0, roll: 0, horizontalFov: 90 });
    expect(json.threejs.aspect).toBeCloseTo(4 / 3, 10);
    expect(json.threejs.fov).toBeCloseTo((2 * Math.atan(0.75)) / DEG, 9);
    // Yaw 30° to the right: a turn of −30° about three.js's y (up).
    const [x, y, z, w] = json.threejs.quaternion;
    expect([x, z]).toEqual([0, 0]);
    expect(Math.abs(y)).toBeCloseTo(Math.sin(15 * DEG), 12);
    expect(Math.sign(y) * Math.sign(w)).toBe(-1);
  });
});

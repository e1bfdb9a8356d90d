/**
 * The math core against its peer, measured in the same run (compare the ratio, not the times).
 * core-rotate: Eq 21b (`quatRotate`) on 10⁵ vectors against three.js Vector3.applyQuaternion.
 */
import { bench, describe } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import type { Quat, Vec3 } from '../src/core';
import {
  airyMisrepresentation,
  eulerToMatrix,
  matrixToEuler,
  quatNormalize,
  quatRotate,
} from '../src/core';
import { qRotate } from '../src/core/quat';

const N = 100_000;
const vectors: Vec3[] = Array.from({ length: N }, (_, i) => [
  Math.sin(i),
  Math.cos(i * 0.7),
  Math.sin(i * 1.3),
]);
const q: Quat = quatNormalize([0.8, 0.2, -0.4, 0.3]);
const tq = new Quaternion(q[1], q[2], q[3], q[0]);
const tv = vectors.map((v) => new Vector3(...v));
let sink = 0;

describe('core-rotate: 10⁵ vectors', () => {
  bench('three.js Vector3.applyQuaternion (baseline)', () => {
    const out = new Vector3();
    for (let i = 0; i < N; i++) sink += out.copy(tv[i]!).applyQuaternion(tq).x;
  });
  bench('core quatRotate (checked, Eq 21b)', () => {
    for (let i = 0; i < N; i++) sink += quatRotate(q, vectors[i]!)[0];
  });
  bench('core qRotate (unchecked hot path)', () => {
    for (let i = 0; i < N; i++) sink += qRotate(q, vectors[i]!)[0];
  });
});

describe('core: one call each', () => {
  bench('airyMisrepresentation(π/2), Table 2', () => {
    sink += airyMisrepresentation(Math.PI / 2);
  });
  bench('eulerToMatrix + matrixToEuler round trip', () => {
    sink += matrixToEuler(eulerToMatrix([0.3, 0.4, 0.5], 'ZYX', 'intrinsic'), 'ZYX', 'intrinsic')
      .solutions.length;
  });
});

export { sink };

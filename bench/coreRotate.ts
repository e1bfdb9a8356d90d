/**
 * `core-rotate`, run in Node on a production build of the core (vite build --ssr, so that calls
 * are plain function calls as in the app): Eq 21b through the checked `quatRotate` on 10⁶
 * vectors against three.js `Vector3.applyQuaternion`, and the batch `quatRotateAll` over the same
 * vectors packed in a Float64Array, alternating, the median of several rounds; the ratios are
 * the medians of each round's own ratios, so that a slow stretch of the machine counts for both.
 * Prints one JSON line.
 */
import { Quaternion, Vector3 } from 'three';
import type { Quat, Vec3 } from '../src/core';
import { quatNormalize, quatRotate, quatRotateAll } from '../src/core';

const N = 1_000_000;
const ROUNDS = 15;
const vectors: Vec3[] = Array.from({ length: N }, (_, i) => [
  Math.sin(i),
  Math.cos(i * 0.7),
  Math.sin(i * 1.3),
]);
const q: Quat = quatNormalize([0.8, 0.2, -0.4, 0.3]);
const tq = new Quaternion(q[1], q[2], q[3], q[0]);
const tv = vectors.map((v) => new Vector3(...v));
const packed = Float64Array.from(vectors.flat());
const packedOut = new Float64Array(packed.length);
let sink = 0;

function three(): number {
  const start = performance.now();
  const out = new Vector3();
  for (let i = 0; i < N; i++) sink += out.copy(tv[i]!).applyQuaternion(tq).x;
  return performance.now() - start;
}

function core(): number {
  const start = performance.now();
  for (let i = 0; i < N; i++) sink += quatRotate(q, vectors[i]!)[0];
  return performance.now() - start;
}

function batch(): number {
  const start = performance.now();
  sink += quatRotateAll(q, packed, packedOut)[0]!;
  return performance.now() - start;
}

const times = { three: [] as number[], core: [] as number[], batch: [] as number[] };
for (let r = 0; r < ROUNDS; r++) {
  times.three.push(three());
  times.core.push(core());
  times.batch.push(batch());
}
const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;
const ratio = (xs: number[]): number => median(xs.map((x, r) => x / times.three[r]!));
process.stdout.write(
  `${JSON.stringify({ n: N, core: median(times.core), batch: median(times.batch), three: median(times.three), coreRatio: ratio(times.core), batchRatio: ratio(times.batch), finite: Number.isFinite(sink) })}\n`,
);

import { describe, expect, it } from 'vitest';
import {
  BoxGeometry,
  BufferGeometry,
  Color,
  Group,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  PerspectiveCamera,
  Scene,
} from 'three';
import type { Object3D, WebGLRenderer } from 'three';
import { warmPipelines } from '../../src/render/pipelineWarmup';

/**
 * A stand-in for three.js's WebGLRenderer (Node has no WebGL): it records, at each render, which
 * drawables were visible and the scissor, and each read of a pixel, with the time it was made in
 * (a sleep stands in for the rasteriser's work), so that the test sees which steps shared a task.
 */
function fakeRenderer(objects: readonly Object3D[], rasterMs: number) {
  const seen: { visible: string[]; scissor: string; task: number }[] = [];
  let scissorTest = false;
  let scissor = '';
  let clear = new Color('#123456');
  let clearAlpha = 0.5;
  let task = 0;
  let reads = 0;
  // A new task (macrotask) is counted whenever a timer has had a chance to run.
  const tick = setInterval(() => task++, 0);
  const gl = {
    RGBA: 1,
    UNSIGNED_BYTE: 2,
    readPixels() {
      reads++;
      const until = Date.now() + rasterMs;
      while (Date.now() < until); // the rasteriser at work, waited for
    },
  };
  const renderer = {
    render() {
      seen.push({
        visible: objects.filter((o) => o.visible).map((o) => o.name),
        scissor: scissorTest ? scissor : 'none',
        task,
      });
    },
    getContext: () => gl,
    getClearColor: (c: Color) => c.copy(clear),
    getClearAlpha: () => clearAlpha,
    setClearColor(c: Color | number, a: number) {
      clear = new Color(c);
      clearAlpha = a;
    },
    clear() {},
    setScissorTest(on: boolean) {
      scissorTest = on;
    },
    setScissor(x: number, y: number, w: number, h: number) {
      scissor = `${x},${y},${w},${h}`;
    },
  };
  return {
    renderer: renderer as unknown as WebGLRenderer,
    seen,
    reads: () => reads,
    state: () => ({ scissorTest, clear: clear.getHexString(), clearAlpha }),
    stop: () => clearInterval(tick),
  };
}

function scene() {
  const s = new Scene();
  const box = new Mesh(new BoxGeometry(), new MeshBasicMaterial());
  box.name = 'box';
  const group = new Group();
  const line = new Line(new BufferGeometry(), new LineBasicMaterial());
  line.name = 'line';
  const hidden = new Mesh(new BoxGeometry(), new MeshBasicMaterial());
  hidden.name = 'hidden';
  hidden.visible = false;
  const inner = new Mesh(new BoxGeometry(), new MeshBasicMaterial());
  inner.name = 'inner';
  group.add(line, inner);
  s.add(box, group, hidden);
  return { scene: s, objects: [box, line, inner, hidden] };
}

describe('pipelines made one object at a time (pipelineWarmup.ts)', () => {
  it('draws each visible object alone into one pixel, reads it back, and leaves the scene and the renderer as they were', async () => {
    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 0);
    await warmPipelines(fake.renderer, s, new PerspectiveCamera());
    fake.stop();
    // Every drawable that was visible, each alone; the hidden one never.
    expect(fake.seen.map((r) => r.visible)).toEqual([['box'], ['line'], ['inner']]);
    expect(fake.seen.every((r) => r.scissor === '0,0,1,1')).toBe(true);
    expect(fake.reads()).toBe(3);
    expect(objects.map((o) => o.visible)).toEqual([true, true, true, false]);
    expect(fake.state()).toEqual({ scissorTest: false, clear: '123456', clearAlpha: 0.5 });
  });

  it('yields to the browser between objects that take long: each costly one has a task of its own', async () => {
    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 30);
    await warmPipelines(fake.renderer, s, new PerspectiveCamera());
    fake.stop();
    const tasks = fake.seen.map((r) => r.task);
    expect(new Set(tasks).size).toBe(3);
  });

  it('resolves at once for a scene with nothing to draw, and skips an object taken out meanwhile', async () => {
    const empty = fakeRenderer([], 0);
    await warmPipelines(empty.renderer, new Scene(), new PerspectiveCamera());
    empty.stop();
    expect(empty.seen).toEqual([]);

    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 30);
    const warming = warmPipelines(fake.renderer, s, new PerspectiveCamera());
    // The box is drawn in the first step; the line leaves the scene before the next one.
    objects[1]!.removeFromParent();
    await warming;
    fake.stop();
    expect(fake.seen.map((r) => r.visible.filter((n) => n !== 'line'))).toEqual([
      ['box'],
      ['inner'],
    ]);
  });
});

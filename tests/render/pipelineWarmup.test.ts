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
  Vector4,
} from 'three';
import type { Object3D, WebGLRenderer, WebGLRenderTarget } from 'three';
import { warmPipelines } from '../../src/render/pipelineWarmup';

/**
 * A stand-in for three.js's WebGLRenderer (Node has no WebGL): it records, at each render, which
 * drawables were visible and the scissor, and each read of a pixel, with the time it was made in
 * (a sleep stands in for the rasteriser's work), so that the test sees which steps shared a task.
 */
function fakeRenderer(objects: readonly Object3D[], rasterMs: number) {
  const seen: { visible: string[]; scissor: string; task: number; target: string }[] = [];
  let target: { name: string; scissor: Vector4; scissorTest: boolean } | null = null;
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
      if (target) throw new Error('read from a render target');
      reads++;
      const until = Date.now() + rasterMs;
      while (Date.now() < until); // the rasteriser at work, waited for
    },
  };
  const renderer = {
    render() {
      seen.push({
        visible: objects.filter((o) => o.visible).map((o) => o.name),
        scissor: target
          ? target.scissorTest
            ? target.scissor.toArray().join(',')
            : 'none'
          : scissorTest
            ? scissor
            : 'none',
        task,
        target: target?.name ?? 'canvas',
      });
    },
    getRenderTarget: () => target,
    setRenderTarget(t: typeof target) {
      target = t;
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
    state: () => ({ scissorTest, clear: clear.getHexString(), clearAlpha, target: target?.name }),
    setTarget: (t: typeof target) => (target = t),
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
  it('draws each visible object alone, then all together, into one pixel, reads it back, and leaves the scene and the renderer as they were', async () => {
    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 0);
    await warmPipelines(fake.renderer, s, new PerspectiveCamera());
    fake.stop();
    // Every drawable that was visible, each alone, then all of them together; the hidden one never.
    expect(fake.seen.map((r) => r.visible)).toEqual([
      ['box'],
      ['line'],
      ['inner'],
      ['box', 'line', 'inner'],
    ]);
    expect(fake.seen.every((r) => r.scissor === '0,0,1,1')).toBe(true);
    expect(fake.reads()).toBe(5);
    expect(objects.map((o) => o.visible)).toEqual([true, true, true, false]);
    expect(fake.state()).toEqual({
      scissorTest: false,
      clear: '123456',
      clearAlpha: 0.5,
      target: undefined,
    });
  });

  it('draws into one pixel of a render target when given one, reads the canvas, and puts the target back as it was', async () => {
    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 0);
    const cube = { name: 'cube', scissor: new Vector4(0, 0, 512, 512), scissorTest: false };
    const other = { name: 'other', scissor: new Vector4(), scissorTest: false };
    fake.setTarget(other);
    await warmPipelines(
      fake.renderer,
      s,
      new PerspectiveCamera(),
      cube as unknown as WebGLRenderTarget,
    );
    fake.stop();
    expect(fake.seen.map((r) => [r.target, r.scissor])).toEqual([
      ['cube', '0,0,1,1'],
      ['cube', '0,0,1,1'],
      ['cube', '0,0,1,1'],
      ['cube', '0,0,1,1'],
    ]);
    expect(fake.reads()).toBe(5);
    expect(cube.scissor.toArray()).toEqual([0, 0, 512, 512]);
    expect(cube.scissorTest).toBe(false);
    expect(fake.state().target).toBe('other');
  });

  it('draws an object the camera does not see, and leaves its culling as it was', async () => {
    const { scene: s, objects } = scene();
    const culled: boolean[] = [];
    const fake = fakeRenderer(objects, 0);
    const render = fake.renderer.render.bind(fake.renderer);
    fake.renderer.render = (sc, cam) => {
      culled.push(objects.filter((o) => o.visible).every((o) => !o.frustumCulled));
      render(sc, cam);
    };
    await warmPipelines(fake.renderer, s, new PerspectiveCamera());
    fake.stop();
    // Alone, never culled; together, as the scene has it.
    expect(culled).toEqual([true, true, true, false]);
    expect(objects.map((o) => o.frustumCulled)).toEqual([true, true, true, true]);
  });

  it('yields to the browser between objects that take long: each costly one has a task of its own', async () => {
    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 30);
    await warmPipelines(fake.renderer, s, new PerspectiveCamera());
    fake.stop();
    const tasks = fake.seen.map((r) => r.task);
    expect(new Set(tasks).size).toBe(4);
  });

  it('stops at the next step once told to (input came): the draw that answers it makes the rest', async () => {
    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 0);
    // The reader reaches for the view once the first object has been drawn.
    await warmPipelines(
      fake.renderer,
      s,
      new PerspectiveCamera(),
      null,
      () => fake.seen.length > 0,
    );
    fake.stop();
    expect(fake.seen.map((r) => r.visible)).toEqual([['box']]);
    expect(objects.map((o) => o.visible)).toEqual([true, true, true, false]);
  });

  it('resolves at once for a scene with nothing to draw, and skips an object taken out meanwhile', async () => {
    const empty = fakeRenderer([], 0);
    await warmPipelines(empty.renderer, new Scene(), new PerspectiveCamera());
    empty.stop();
    expect(empty.seen).toEqual([]);

    const { scene: s, objects } = scene();
    const fake = fakeRenderer(objects, 30);
    const warming = warmPipelines(fake.renderer, s, new PerspectiveCamera());
    // The line leaves the scene before its step comes.
    objects[1]!.removeFromParent();
    await warming;
    fake.stop();
    expect(fake.seen.map((r) => r.visible.filter((n) => n !== 'line'))).toEqual([
      ['box'],
      ['inner'],
      ['box', 'inner'],
    ]);
  });
});

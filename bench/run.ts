/**
 * `npm run bench`: the app's speed and size, each as a ratio against a baseline measured in the
 * same run on the same machine, so that the figures mean the same on a fast desktop and on a
 * school laptop. Builds the app and the baselines, serves them with `vite preview`, measures
 * in headless Chromium (with --disable-frame-rate-limit --disable-gpu-vsync, so frames are not
 * held to the display's rate) and in Node, prints a table and writes bench-results.json.
 * `npm run bench -- --record` (or `--readme`, its old name) also puts the table, and what each
 * row measured in that run, in docs/performance.md.
 *
 * Frame times are the mean interval between animation frames while something changes every
 * frame; the CPU each frame costs (all of Chromium's processes: the page, the GPU process that
 * rasterises WebGL in software here, the browser) is reported beside it.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, release, totalmem, type as osType } from 'node:os';
import { gzipSync } from 'node:zlib';
import type { Browser, CDPSession, Page } from 'playwright-core';
import { PICTURE_PROJECTIONS } from '../src/core';
import { launch } from '../scripts/chromium';
import { startPreview } from '../scripts/preview';
import { readerRows, writeReaderPages } from './reader';
import { touchRows } from './touch';

export interface Metric {
  readonly name: string;
  readonly value: number;
  readonly unit: string;
  readonly baseline: number;
  readonly ratio: number;
  /** The largest ratio that meets the goal. */
  readonly goal: number;
  readonly note: string;
}

/** Where `--record` writes the table (between its bench markers). */
const RECORD = 'docs/performance.md';
const VIEWPORT = { width: 1200, height: 900 };
const WARM_FRAMES = 40;
const FRAMES = 200;
const ROUNDS = 3;
/** Rounds of the drag rows: each the app's drag right after the cube's frames and its drag. */
const DRAG_ROUNDS = 7;
/**
 * Rounds of the frame rows that compare two pages (rotation-frame, panels-one-page): short and
 * many, each page's round right after the other's, so that a change in the machine's load
 * (a busy neighbour on a shared host) falls on both pages of a round alike.
 */
const PAIRED_ROUNDS = 9;
const PAIRED_WARM_FRAMES = 20;
const PAIRED_FRAMES = 100;

function run(command: string, args: string[]): void {
  const r = spawnSync(command, args, { stdio: 'inherit' });
  if (r.status !== 0) throw new Error(`${command} ${args.join(' ')} failed`);
}

function build(): void {
  if (!process.env.BENCH_SKIP_BUILD) run('npm', ['run', 'build', '--silent']);
  run('node_modules/.bin/vite', [
    'build',
    '--config',
    'vite.bench.config.ts',
    '--logLevel',
    'error',
  ]);
  run('node_modules/.bin/vite', [
    'build',
    '--config',
    'vite.bench.config.ts',
    '--ssr',
    '../coreRotate.ts',
    '--outDir',
    '../../dist/bench/node',
    '--logLevel',
    'error',
  ]);
  // Pages of the built embed, dist/perspective-lab.js: one panel, and twenty in one group.
  const KINDS = ['rotation', 'gimbal', 'compose', 'scene', 'picture', 'airy'];
  const page = (title: string, panels: string[]): string =>
    `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><title>${title}</title>
<style>body { margin: 0 auto; max-width: 1100px; font: 16px system-ui, sans-serif; }</style>
<script type="module" src="../perspective-lab.js"></script></head>
<body>
${panels.map((p, i) => `<perspective-lab panel="${p}" group="g"${i === 0 ? ' preset="eq9"' : ''}></perspective-lab>`).join('\n')}
</body>
</html>
`;
  mkdirSync('dist/bench', { recursive: true });
  writeFileSync('dist/bench/one-panel.html', page('One embedded panel', ['rotation']));
  writeFileSync('dist/bench/embed-airy.html', page('One embedded airy panel', ['airy']));
  writeReaderPages('dist/bench');
  writeFileSync('dist/bench/panels-1.html', page('1 panel', ['rotation']));
  writeFileSync(
    'dist/bench/panels-20.html',
    page(
      '20 panels',
      Array.from({ length: 20 }, (_, i) => KINDS[i % KINDS.length]!),
    ),
  );
}

// --- in the page ------------------------------------------------------------------------------

type Step = 'turn-t' | 'turn-cube' | 'yaw';

/** Runs `n` animation frames, changing something in each; returns the frame intervals (ms). */
async function frames(page: Page, step: Step, n: number): Promise<number[]> {
  return page.evaluate(
    ([kind, count]) =>
      new Promise<number[]>((resolve, reject) => {
        const w = window as unknown as { __i?: number; frame?: (i: number) => void };
        const el = document.querySelector('perspective-lab') as unknown as {
          setState(p: Record<string, unknown>): void;
        } | null;
        const u = [1, 2, 3].map((x) => x / Math.sqrt(14));
        const stamps: number[] = [];
        const tick = (): void => {
          try {
            change();
          } catch (e) {
            reject(e instanceof Error ? e : new Error(String(e)));
            return;
          }
          if (stamps.length <= count) requestAnimationFrame(tick);
          else resolve(stamps.slice(1).map((t, k) => t - stamps[k]!));
        };
        const change = (): void => {
          stamps.push(performance.now());
          const i = (w.__i = (w.__i ?? 0) + 1);
          if (kind === 'turn-cube') w.frame!(i);
          else if (kind === 'turn-t') {
            const a = (i * Math.PI) / 360; // 1° a frame
            el!.setState({ quat: [Math.cos(a), ...u.map((x) => x * Math.sin(a))] });
          } else el!.setState({ yaw: 30 * Math.sin(i / 15) });
        };
        requestAnimationFrame(tick);
      }),
    [step, n] as const,
  );
}

const mean = (xs: readonly number[]): number => xs.reduce((a, b) => a + b, 0) / xs.length;
const median = (xs: readonly number[]): number => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;

/** CPU seconds used so far by every Chromium process. */
async function cpuSeconds(cdp: CDPSession): Promise<number> {
  const { processInfo } = (await cdp.send('SystemInfo.getProcessInfo' as never)) as {
    processInfo: { cpuTime: number }[];
  };
  return processInfo.reduce((s, p) => s + p.cpuTime, 0);
}

interface FrameFigures {
  /** Mean frame interval, ms (median over rounds). */
  readonly frame: number;
  /** CPU per frame, all processes, ms (median over rounds). */
  readonly cpu: number;
  /** Median over rounds of this round's frame against the last page's frame in the same round. */
  readonly frameRatio: number;
  /** The same for the CPU per frame. */
  readonly cpuRatio: number;
}

/**
 * Measures pages' frames in rounds, each page's round right after the other pages' rounds; the
 * ratios are taken round by round against the last page (the baseline), and their median is
 * the figure, so that a slow stretch of the machine counts against neither page.
 */
async function frameRounds(
  cdp: CDPSession,
  pages: readonly { page: Page; step: Step }[],
): Promise<FrameFigures[]> {
  const results = pages.map(() => ({ frame: [] as number[], cpu: [] as number[] }));
  for (let r = 0; r < PAIRED_ROUNDS; r++) {
    for (const [k, { page, step }] of pages.entries()) {
      await page.bringToFront();
      await frames(page, step, PAIRED_WARM_FRAMES);
      const before = await cpuSeconds(cdp);
      const intervals = await frames(page, step, PAIRED_FRAMES);
      const after = await cpuSeconds(cdp);
      results[k]!.frame.push(mean(intervals));
      results[k]!.cpu.push(((after - before) * 1000) / (PAIRED_FRAMES + 1));
    }
  }
  const base = results[results.length - 1]!;
  const ratios = (xs: readonly number[], ys: readonly number[]): number =>
    median(xs.map((x, i) => x / ys[i]!));
  return results.map((r) => ({
    frame: median(r.frame),
    cpu: median(r.cpu),
    frameRatio: ratios(r.frame, base.frame),
    cpuRatio: ratios(r.cpu, base.cpu),
  }));
}

async function open(browser: Browser, url: string): Promise<Page> {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`  page error on ${url}: ${e.message}`));
  page.on('crash', () => console.error(`  the page crashed: ${url}`));
  await page.goto(url);
  await page.waitForLoadState('load');
  await page.waitForTimeout(1500); // first draws, fonts
  return page;
}

/** Waits for the panel's first 3-D draw and returns the view's size and triangle count. */
async function viewInfo(
  page: Page,
  selector: string,
): Promise<{ w: number; h: number; tris: number }> {
  return page.evaluate((sel) => {
    const el = document.querySelector('perspective-lab')!;
    const canvas = el.shadowRoot!.querySelector(sel) as HTMLCanvasElement;
    const debug = (
      customElements.get('perspective-lab') as unknown as {
        debug(): { lastDraw: { triangles: number } };
      }
    ).debug();
    return { w: canvas.clientWidth, h: canvas.clientHeight, tris: debug.lastDraw.triangles };
  }, selector);
}

// --- the benchmarks ---------------------------------------------------------------------------

function metric(
  name: string,
  value: number,
  unit: string,
  baseline: number,
  goal: number,
  note: string,
  /** The ratio, when it is not value / baseline (the median of rounds' ratios). */
  ratio = value / baseline,
): Metric {
  return { name, value, unit, baseline, ratio, goal, note };
}

async function rotationFrame(browser: Browser, base: string, cdp: CDPSession): Promise<Metric[]> {
  const app = await open(browser, `${base}index.html?panel=rotation&preset=eq9`);
  const view = await viewInfo(app, '.rotation-view canvas');
  const cube = await open(
    browser,
    `${base}bench/cube.html?w=${view.w}&h=${view.h}&tris=${view.tris}`,
  );
  const baseTris = await cube.evaluate(
    () => (window as unknown as { triangles: number }).triangles,
  );
  const [a, c] = await frameRounds(cdp, [
    { page: app, step: 'turn-t' },
    { page: cube, step: 'turn-cube' },
  ]);
  await app.context().close();
  await cube.context().close();
  const size = `${view.w}×${view.h} canvas, ${view.tris} vs ${baseTris} triangles`;
  return [
    metric(
      'rotation-frame',
      a!.frame,
      'ms/frame',
      c!.frame,
      1.3,
      `the rotation panel (app, ?panel=rotation) with the t turned 1° a frame, against a bare three.js cube; ${size}; ratio: the median of ${PAIRED_ROUNDS} rounds' ratios`,
      a!.frameRatio,
    ),
    metric(
      'rotation-frame-cpu',
      a!.cpu,
      'CPU ms/frame',
      c!.cpu,
      1.3,
      'the same frames: CPU of every Chromium process (page, software GPU, browser)',
      a!.cpuRatio,
    ),
  ];
}

/**
 * The median time from a pointer move on `selector` (in the page, or in the lab's shadow root
 * when `inLab`) to the frame drawn after it, over one drag of 120 moves: the move's time is
 * taken in a capture listener; two animation frames later the frame drawn after it has been
 * produced (the view draws in the first). With `turnCube`, the listener turns the bare cube in
 * the next frame, as the app's view does the t: the same input through a page with nothing else.
 * Moves come one after another, as fast as the page takes them.
 */
async function dragOnce(
  page: Page,
  selector: string,
  options: { inLab: boolean; turnCube: boolean },
): Promise<number> {
  await page.bringToFront();
  const target = options.inLab
    ? page.locator('perspective-lab').locator(selector)
    : page.locator(selector);
  await target.scrollIntoViewIfNeeded();
  const box = (await target.boundingBox())!;
  await page.evaluate(
    ([sel, { inLab, turnCube }]) => {
      const w = window as unknown as {
        __lat: number[];
        __listening?: boolean;
        __i?: number;
        frame?: (i: number) => void;
      };
      w.__lat = [];
      if (w.__listening) return;
      w.__listening = true;
      const root = inLab ? document.querySelector('perspective-lab')!.shadowRoot! : document;
      root.querySelector(sel)!.addEventListener(
        'pointermove',
        () => {
          const t0 = performance.now();
          if (turnCube) requestAnimationFrame(() => w.frame!((w.__i = (w.__i ?? 0) + 1)));
          requestAnimationFrame(() =>
            requestAnimationFrame(() => w.__lat.push(performance.now() - t0)),
          );
        },
        { capture: true },
      );
    },
    [selector, options] as const,
  );
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let i = 0; i < 120; i++)
    await page.mouse.move(cx + 60 * Math.sin(i / 10), cy + 40 * Math.cos(i / 13));
  await page.mouse.up();
  await page.waitForTimeout(300);
  const got = await page.evaluate(() => (window as unknown as { __lat: number[] }).__lat);
  return median(got.slice(20));
}

/**
 * `drag-latency`: dragging the t, from a pointer move to the frame that shows it, in frames of
 * the bare cube measured just before in the same round (the issue's goal). `drag-latency-cube-drag`: the same against the same drag
 * of the bare cube, turned in the frame after each move, whose latency carries the browser's
 * own cost of input too; the ratio is the median of the rounds' own ratios.
 */
async function dragLatency(browser: Browser, base: string): Promise<Metric[]> {
  const app = await open(browser, `${base}index.html?panel=rotation&preset=eq9`);
  const view = await viewInfo(app, '.rotation-view canvas');
  const cube = await open(
    browser,
    `${base}bench/cube.html?w=${view.w}&h=${view.h}&tris=${view.tris}`,
  );
  const cubeFrames: number[] = [];
  const latencies: number[] = [];
  const cubeLatencies: number[] = [];
  for (let r = 0; r < DRAG_ROUNDS; r++) {
    await cube.bringToFront();
    await frames(cube, 'turn-cube', WARM_FRAMES);
    cubeFrames.push(mean(await frames(cube, 'turn-cube', FRAMES)));
    latencies.push(await dragOnce(app, '.rotation-view canvas', { inLab: true, turnCube: false }));
    cubeLatencies.push(await dragOnce(cube, 'canvas', { inLab: false, turnCube: true }));
  }
  await app.context().close();
  await cube.context().close();
  return [
    metric(
      'drag-latency',
      median(latencies),
      'ms',
      median(cubeFrames),
      1.5,
      `dragging the t in the rotation panel: from a pointer move to the frame that shows it, in frames of the bare three.js cube; ratio: the median of ${DRAG_ROUNDS} rounds' ratios`,
      median(latencies.map((l, r) => l / cubeFrames[r]!)),
    ),
    metric(
      'drag-latency-cube-drag',
      median(latencies),
      'ms',
      median(cubeLatencies),
      1.3,
      `the same, against the same drag of the bare cube (turned in the frame after each move): the browser's own cost of input counted on both sides; ratio: the median of ${DRAG_ROUNDS} rounds' ratios`,
      median(latencies.map((l, r) => l / cubeLatencies[r]!)),
    ),
  ];
}

async function pictureBench(browser: Browser, base: string): Promise<Metric[]> {
  const page = await open(browser, `${base}index.html?panel=picture&fov=150`);
  const setState = (p: Record<string, unknown>) =>
    page.evaluate((s) => {
      (
        document.querySelector('perspective-lab') as unknown as {
          setState(x: Record<string, unknown>): void;
        }
      ).setState(s);
    }, p);
  const timings = (collect?: boolean) =>
    page.evaluate(
      (c) =>
        (
          customElements.get('perspective-lab') as unknown as {
            timings(on?: boolean): Record<string, number[]>;
          }
        ).timings(c ?? undefined),
      collect ?? null,
    );
  const collect = async (): Promise<Record<string, number[]>> => {
    const all: Record<string, number[]> = {};
    for (let r = 0; r < ROUNDS; r++) {
      await frames(page, 'yaw', WARM_FRAMES);
      await timings(true);
      await frames(page, 'yaw', FRAMES);
      for (const [k, v] of Object.entries(await timings(false))) (all[k] ??= []).push(mean(v));
    }
    return Object.fromEntries(Object.entries(all).map(([k, v]) => [k, [median(v)]]));
  };

  // The solid views: both are drawn every frame, side by side, at the same size.
  await page.evaluate(() =>
    document
      .querySelector('perspective-lab')!
      .shadowRoot!.querySelector('.solid-views')!
      .scrollIntoView({ block: 'center' }),
  );
  await page.waitForTimeout(500);
  const sizes = await page.evaluate(() =>
    [
      ...document.querySelector('perspective-lab')!.shadowRoot!.querySelectorAll('canvas.solid'),
    ].map((c) => `${(c as HTMLCanvasElement).width}×${(c as HTMLCanvasElement).height}`),
  );
  const solid = await collect();
  // The same view through each of the other maps of the picture sphere (issue 29): the right
  // solid view is the picture's own map, timed under the same name.
  const maps = PICTURE_PROJECTIONS.filter((k) => k !== 'linear' && k !== 'airy');
  const solidMaps: { map: string; ms: number; linear: number }[] = [];
  for (const map of maps) {
    await setState({ projection: map });
    const t = await collect();
    solidMaps.push({ map, ms: t['solid-airy']![0]!, linear: t['solid-linear']![0]! });
  }
  await setState({ projection: 'airy' });

  // The vector picture of the arches (adaptive subdivision for Airy) against the linear one.
  await page.evaluate(() => window.scrollTo(0, 0));
  await setState({ scene: 'arches', projection: 'airy', fov: 120 });
  const airy = await collect();
  await setState({ projection: 'linear' });
  const linear = await collect();
  await page.context().close();

  const airyMs = airy['picture-redraw']![0]!;
  const linearMs = linear['picture-redraw']![0]!;
  return [
    metric(
      'airy-frame',
      solid['solid-airy']![0]!,
      'ms/draw',
      solid['solid-linear']![0]!,
      2,
      `the solid Airy view against the linear view of the same scene (Fig 6, fov 150°), each ${sizes[0]}, drawn as the viewer turns`,
    ),
    ...solidMaps.map(({ map, ms, linear }) =>
      metric(
        `solid-${map}-frame`,
        ms,
        'ms/draw',
        linear,
        2,
        `the solid view through the ${map} map against the linear view, as airy-frame`,
      ),
    ),
    metric(
      'picture-redraw',
      airyMs,
      'ms',
      linearMs,
      1.5,
      'recompute and redraw the vector picture (arches, fov 120°) after a turn of the viewer: Airy with adaptive subdivision against linear',
    ),
    metric(
      'picture-redraw-frame',
      airyMs,
      'ms',
      1000 / 60,
      1,
      'the Airy redraw against one frame at 60 Hz (16.7 ms)',
    ),
  ];
}

/**
 * Gzipped bytes of everything a page loads before it has painted its first screen (without
 * fonts, where `fonts` is false: they are counted apart).
 */
async function loadedBytes(
  browser: Browser,
  url: string,
  { fonts = true }: { fonts?: boolean } = {},
): Promise<{ bytes: number; files: number }> {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  const sizes: Promise<number>[] = [];
  page.on('response', (response) => {
    if (!fonts && /\.(woff2?|ttf)$/.test(new URL(response.url()).pathname)) return;
    if (response.status() >= 200 && response.status() < 300)
      sizes.push(
        response
          .body()
          .then((b) => gzipSync(b, { level: 9 }).length)
          .catch(() => 0),
      );
  });
  await page.goto(url);
  await page.waitForLoadState('networkidle');
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  await page.waitForTimeout(300);
  const all = await Promise.all(sizes);
  await context.close();
  return { bytes: all.reduce((a, b) => a + b, 0), files: all.length };
}

async function bundle(browser: Browser, base: string): Promise<Metric[]> {
  const app = await loadedBytes(browser, `${base}index.html`);
  const minimal = await loadedBytes(browser, `${base}bench/minimal.html`);
  const libraries = await loadedBytes(browser, `${base}bench/libraries.html`, { fonts: false });
  const rotation = await loadedBytes(browser, `${base}bench/one-panel.html`, { fonts: false });
  const airy = await loadedBytes(browser, `${base}bench/embed-airy.html`, { fonts: false });
  const kb = (x: number) => x / 1024;
  return [
    metric(
      'bundle',
      kb(app.bytes),
      'KiB gzip',
      kb(minimal.bytes),
      1.3,
      `the app's first screen (index.html, ${app.files} files: the lab loads its parts as they near the screen) against a minimal three.js + KaTeX page (${minimal.files} files), both as loaded until the first screen is drawn`,
    ),
    metric(
      'bundle-embed-rotation',
      kb(rotation.bytes),
      'KiB gzip',
      kb(libraries.bytes),
      1.3,
      `one embedded rotation panel (dist/perspective-lab.js and the chunks it imports, ${rotation.files} files) against a page with all of three.js and KaTeX (${libraries.files} files), fonts apart in both`,
    ),
    metric(
      'bundle-embed-airy',
      kb(airy.bytes),
      'KiB gzip',
      kb(rotation.bytes),
      0.5,
      `one embedded airy panel (no three.js; d3 for its plots; ${airy.files} files) against one embedded rotation panel, fonts apart in both; goal: less than half`,
    ),
  ];
}

function coreRotate(): Metric[] {
  const r = spawnSync('node', ['dist/bench/node/coreRotate.js'], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`core-rotate failed: ${r.stderr}`);
  const { n, core, batch, three, coreRatio, batchRatio } = JSON.parse(r.stdout) as Record<
    string,
    number
  >;
  return [
    metric(
      'core-rotate',
      core!,
      'ms',
      three!,
      1.5,
      `quatRotate (checked, a new tuple each) over ${n} vectors in Node against three.js Vector3.applyQuaternion (in place); ratio: the median of the rounds' ratios`,
      coreRatio,
    ),
    metric(
      'core-rotate-batch',
      batch!,
      'ms',
      three!,
      1.5,
      'quatRotateAll over the same vectors packed in a Float64Array (checked once), against the same baseline',
      batchRatio,
    ),
  ];
}

async function panelsOnePage(browser: Browser, base: string, cdp: CDPSession): Promise<Metric[]> {
  const one = await open(browser, `${base}bench/panels-1.html`);
  const twenty = await open(browser, `${base}bench/panels-20.html`);
  const visible = await twenty.evaluate(
    () =>
      [...document.querySelectorAll('perspective-lab')].filter((el) => {
        const r = el.getBoundingClientRect();
        return r.bottom > 0 && r.top < innerHeight;
      }).length,
  );
  const [a, b] = await frameRounds(cdp, [
    { page: twenty, step: 'turn-t' },
    { page: one, step: 'turn-t' },
  ]);
  await one.context().close();
  await twenty.context().close();
  return [
    metric(
      'panels-one-page',
      a!.frame,
      'ms/frame',
      b!.frame,
      1.3,
      `20 panels of all six kinds in one group (${visible} on screen), the t turned every frame, against 1 panel; ratio: the median of ${PAIRED_ROUNDS} rounds' ratios`,
      a!.frameRatio,
    ),
    metric(
      'panels-one-page-cpu',
      a!.cpu,
      'CPU ms/frame',
      b!.cpu,
      1.3,
      'the same frames: CPU of every Chromium process',
      a!.cpuRatio,
    ),
  ];
}

// --- report -------------------------------------------------------------------------------------

function fmt(x: number): string {
  if (!Number.isFinite(x)) return '—';
  return x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2);
}

export function table(metrics: readonly Metric[]): string {
  const rows = metrics.map(
    (m) =>
      `| ${m.name} | ${fmt(m.value)} ${m.unit} | ${fmt(m.baseline)} | ${fmt(m.ratio)} | ${Number.isFinite(m.goal) ? `≤ ${m.goal}` : '—'} | ${!Number.isFinite(m.goal) ? '' : m.ratio <= m.goal ? 'met' : '**missed**'} |`,
  );
  return [
    '| metric | value | baseline | ratio | goal | |',
    '| --- | --- | --- | --- | --- | --- |',
    ...rows,
  ].join('\n');
}

function machine(chromiumVersion: string): string {
  const cpu = cpus();
  return `${cpu.length} × ${cpu[0]?.model.trim() ?? 'CPU'}, ${(totalmem() / 2 ** 30).toFixed(0)} GiB, ${osType()} ${release()}, Node ${process.version}, Chromium ${chromiumVersion} (software WebGL: no GPU)`;
}

export async function main(argv: readonly string[] = process.argv.slice(2)): Promise<void> {
  build();
  // BENCH_ONLY=rotation,picture runs some of them (while working on one).
  const only = process.env.BENCH_ONLY?.split(',');
  const want = (name: string): boolean => !only || only.includes(name);
  const metrics: Metric[] = [];
  if (want('core')) {
    console.log('core-rotate (Node)…');
    metrics.push(...coreRotate());
  }
  const { base, stop } = await startPreview();
  const browser = await launch(['--disable-frame-rate-limit', '--disable-gpu-vsync']);
  try {
    const cdp = await browser.newBrowserCDPSession();
    const steps: [string, () => Promise<Metric[]>][] = [
      ['bundle', () => bundle(browser, base)],
      ['rotation', () => rotationFrame(browser, base, cdp)],
      ['drag', () => dragLatency(browser, base)],
      ['picture', () => pictureBench(browser, base)],
      ['panels', () => panelsOnePage(browser, base, cdp)],
      ['reader', () => readerRows(browser, base)],
      ['touch', () => touchRows(browser, base)],
    ];
    for (const [name, measure] of steps) {
      if (!want(name)) continue;
      console.log(`${name}…`);
      metrics.push(...(await measure()));
    }
    const where = machine(browser.version());
    const date = new Date().toISOString().slice(0, 10);
    writeFileSync(
      'bench-results.json',
      `${JSON.stringify({ date, machine: where, metrics }, null, 2)}\n`,
    );
    const text = `${table(metrics)}\n\n${date}, ${where}.`;
    const notes = metrics.map((m) => `- ${m.name}: ${m.note}`).join('\n');
    console.log(`\n${text}\n`);
    console.log(notes);
    if (argv.includes('--record') || argv.includes('--readme')) {
      const readme = readFileSync(RECORD, 'utf8');
      const start = '<!-- bench:start -->';
      const end = '<!-- bench:end -->';
      const a = readme.indexOf(start);
      const b = readme.indexOf(end);
      if (a < 0 || b < a) throw new Error(`${RECORD} has no bench markers`);
      writeFileSync(
        RECORD,
        `${readme.slice(0, a + start.length)}\n\n${text}\n\nWhat each row measured, in this run:\n\n${notes}\n\n${readme.slice(b)}`,
      );
      run('node_modules/.bin/prettier', ['--write', '--log-level', 'warn', RECORD]);
      console.log(`${RECORD} updated.`);
    }
  } finally {
    await browser.close();
    stop();
  }
}

/**
 * The package in other people's projects (issue 27): the packed tarball installed beside a
 * framework from the npm registry, in scratch projects (frameworkProjects.ts, installed in the
 * background by the e2e global setup), checked and built as their users do, and opened in
 * Chromium:
 * - React 19 TSX (tsc, strict, no skipLibCheck), Vue 3.5 with vue-tsc's strictTemplates, Svelte 5
 *   with svelte-check accept the element with its attributes and its `statechange` handler once
 *   the package's framework types are opted into, and refuse a panel that does not exist and a
 *   misspelt handler;
 * - a React, a Vue and a Svelte app built with Vite show the element's state through their own;
 * - an Astro 5 site imports the element in its frontmatter (the server) and in an MDX page;
 * - a plain esbuild page, which moves the loader and leaves the fonts behind, copies them and
 *   says where with setAssetPath; a host with its own three.js and KaTeX takes the module entry.
 * In Chromium nothing fails to load and the formulas draw with the element's KaTeX faces.
 */
import { execFile } from 'node:child_process';
import {
  cpSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  readdirSync,
  rmSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { loadedFonts, serveFolder, useBrowser } from './browser';
import { installProjects, READY, type ProjectName } from './frameworkProjects';

let browser: Browser;
useBrowser((b) => (browser = b));

const exec = promisify(execFile);
let dir = inject('frameworksDir');
const ownDir = !dir;
const at = (name: ProjectName): string => join(dir, name);

/** Runs a checker; its exit code and output (a failing check is a result here, not a throw). */
async function check(cmd: string, args: readonly string[], cwd: string) {
  try {
    const { stdout, stderr } = await exec(cmd, args, { cwd, maxBuffer: 1 << 24 });
    return { code: 0, out: `${stdout}${stderr}` };
  } catch (e) {
    const x = e as { code?: number; stdout?: string; stderr?: string };
    return { code: x.code ?? 1, out: `${x.stdout ?? ''}${x.stderr ?? ''}` };
  }
}

/**
 * How many copies of a library a folder of bundled scripts holds, by a warning each copy has
 * once: three.js's of another copy, KaTeX's of quirks mode.
 */
const copies = (folder: string, marker: RegExp): number =>
  readdirSync(folder)
    .filter((f) => f.endsWith('.js'))
    .reduce((n, f) => n + (readFileSync(join(folder, f), 'utf8').match(marker)?.length ?? 0), 0);
const THREE_COPY = /Multiple instances of Three\.js/g;
const KATEX_COPY = /quirks mode\. Make sure your/g;

/**
 * A built site in Chromium at a made-up origin (this file runs beside the other browser tests,
 * without their server): its page, and what failed to load or threw.
 */
async function openSite(folder: string, name: string, path = 'index.html') {
  const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
  const page = await context.newPage();
  const errors: string[] = [];
  const failed: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('requestfailed', (r) => failed.push(r.url()));
  page.on('response', (r) => {
    if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
  });
  const root = await serveFolder(page, name, folder, `http://${name}.test/`);
  await page.goto(`${root}${path}`);
  return {
    page,
    errors,
    failed,
    /** Expects nothing to have failed to load or thrown (and, `fonts`, KaTeX's faces the element's own), then closes. */
    async done(fonts = true): Promise<void> {
      if (fonts) expect(await loadedFonts(page)).toContain('PerspectiveLab-KaTeX_Main');
      expect(failed).toEqual([]);
      expect(errors).toEqual([]);
      await context.close();
    },
  };
}

/** Waits until the page's first element has drawn: its panel, a formula typeset by KaTeX. */
const drawn = (page: Page, selector = '.katex') =>
  page.waitForFunction(
    (s) => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector(s),
    selector,
    { timeout: 30_000 },
  );

/** The app shows the element's state through its framework's, from the first statechange on. */
async function showsState(page: Page): Promise<void> {
  await page.waitForFunction(
    () => document.querySelector('#seen')?.textContent === '45.0',
    undefined,
    {
      timeout: 30_000,
    },
  );
  await page.evaluate(() =>
    (
      document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
    ).setState({ angles: [10, 20, 30] }),
  );
  await page.waitForFunction(() => document.querySelector('#seen')?.textContent === '10.0');
}

/**
 * React reorders a keyed list by moving its DOM nodes: each moved element keeps its state and
 * its panel (issue 41).
 */
async function keepsStateWhenReordered(page: Page): Promise<void> {
  const before = await page.evaluate(() => {
    const a = document.getElementById('item-a') as unknown as {
      setState(x: unknown): void;
      shadowRoot: ShadowRoot;
    };
    a.setState({ element: 'k' });
    (window as unknown as { panelA: unknown }).panelA = a.shadowRoot.querySelector('.panel');
    return [...document.querySelectorAll('#list perspective-lab')].map((el) => el.id);
  });
  expect(before).toEqual(['item-a', 'item-b']);
  await page.click('#reverse');
  await page.waitForFunction(
    () => document.querySelector('#list perspective-lab')?.id === 'item-b',
  );
  const after = await page.evaluate(async () => {
    await new Promise((r) => setTimeout(r, 50));
    const a = document.getElementById('item-a') as unknown as {
      state: { element: string };
      shadowRoot: ShadowRoot;
    };
    return {
      element: a.state.element,
      samePanel:
        a.shadowRoot.querySelector('.panel') === (window as unknown as { panelA: unknown }).panelA,
    };
  });
  expect(after).toEqual({ element: 'k', samePanel: true });
}

const tsc = resolve('node_modules/.bin/tsc');
const bin = (name: ProjectName, tool: string): string => join(at(name), 'node_modules/.bin', tool);

/**
 * The builds and checks, each a command in a project: all started once the installs are done,
 * three at a time (they are most of this file's time, and a 2-core machine runs two at once).
 */
const JOBS = {
  // The longest first.
  astroSite: () => [bin('astro', 'astro'), ['build'], 'astro'],
  svelte: () => [
    bin('svelte', 'svelte-check'),
    ['--tsconfig', 'tsconfig.json', '--threshold', 'error'],
    'svelte',
  ],
  vueTypes: () => [bin('vue', 'vue-tsc'), ['--noEmit', '-p', 'tsconfig.json'], 'vue'],
  esbuildMain: () => ['node', ['build.mjs', 'main.js', 'out'], 'esbuild'],
  esbuildModule: () => ['node', ['build.mjs', 'module.js', 'out-module'], 'esbuild'],
  esbuildBoth: () => ['node', ['build.mjs', 'both.js', 'out-both'], 'esbuild'],
  reactTypes: () => [tsc, ['-p', 'tsconfig.json'], 'react'],
  reactApp: () => [bin('react', 'vite'), ['build'], 'react'],
  vueApp: () => [bin('vue', 'vite'), ['build'], 'vue'],
  svelteApp: () => [bin('svelte', 'vite'), ['build'], 'svelte'],
} satisfies Record<string, () => [string, string[], ProjectName]>;
type Job = keyof typeof JOBS;
const results = new Map<Job, Promise<{ code: number; out: string }>>();

/** Starts every job, at most `width` at once; each test awaits its own with `done`. */
function startJobs(width: number): void {
  const queue = Object.keys(JOBS) as Job[];
  const gates: (() => void)[] = [];
  let running = 0;
  const next = (): void => {
    running--;
    gates.shift()?.();
  };
  for (const job of queue)
    results.set(
      job,
      (async () => {
        if (running >= width) await new Promise<void>((r) => gates.push(r));
        running++;
        const [cmd, args, project] = JOBS[job]();
        try {
          return await check(cmd, args, at(project));
        } finally {
          next();
        }
      })(),
    );
}
const done = (job: Job) => results.get(job)!;
/** A job that must succeed: its output on failure. */
async function succeeded(job: Job): Promise<void> {
  const r = await done(job);
  expect(r.code, r.out).toBe(0);
}

beforeAll(async () => {
  if (ownDir) {
    dir = mkdtempSync(join(tmpdir(), 'perspective-lab-frameworks-'));
    await installProjects(dir);
  }
  // The global setup's installs: the slowest (Astro's) sets the time.
  const ready = join(dir, READY);
  const until = Date.now() + 540_000;
  while (!existsSync(ready) && Date.now() < until) await new Promise((r) => setTimeout(r, 250));
  const result = JSON.parse(readFileSync(ready, 'utf8')) as { ok?: true; error?: string };
  if (!result.ok) throw new Error(`installing the scratch projects: ${result.error}`);
  process.env.ASTRO_TELEMETRY_DISABLED = '1';
  startJobs(3);
}, 600_000);

afterAll(() => {
  if (ownDir) rmSync(dir, { recursive: true, force: true });
});

describe('a plain esbuild page (issue 27)', () => {
  it('finds its fonts where setAssetPath says: nothing fails to load, formulas in the element’s faces', async () => {
    // esbuild's own binary comes from the registry as an optional dependency; its install script
    // (skipped) only checks it.
    const esbuild = at('esbuild');
    await succeeded('esbuildMain');
    const out = join(esbuild, 'out');
    mkdirSync(join(out, 'fonts'));
    const fonts = join(esbuild, 'node_modules/perspective-lab/dist/perspective-lab');
    for (const f of readdirSync(fonts))
      if (f.endsWith('.woff2')) cpSync(join(fonts, f), join(out, 'fonts', f));
    writeFileSync(
      join(out, 'index.html'),
      `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>esbuild</title>
<script type="module" src="./main.js"></script></head>
<body><perspective-lab panel="rotation" preset="eq9"></perspective-lab></body></html>`,
    );
    const site = await openSite(out, 'esbuild-site');
    await drawn(site.page, '[data-readout="matrix"] .katex');
    await site.done();
  });
});

describe('one three.js (issue 27): perspective-lab/module', () => {
  it('a host with three.js, KaTeX and d3 of its own bundles one copy of each; rotation and airy panels draw', async () => {
    const esbuild = at('esbuild');
    await succeeded('esbuildModule');
    await succeeded('esbuildBoth');
    const out = join(esbuild, 'out-module');
    expect(copies(out, THREE_COPY)).toBe(1);
    expect(copies(out, KATEX_COPY)).toBe(1);
    // The self-contained entry brings its own: the copies that the module entry saves.
    const both = join(esbuild, 'out-both');
    expect(copies(both, THREE_COPY)).toBe(2);
    expect(copies(both, KATEX_COPY)).toBe(2);
    mkdirSync(join(out, 'fonts'));
    const fonts = join(esbuild, 'node_modules/perspective-lab/dist/module/perspective-lab');
    for (const f of readdirSync(fonts))
      if (f.endsWith('.woff2')) cpSync(join(fonts, f), join(out, 'fonts', f));
    writeFileSync(
      join(out, 'index.html'),
      `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>module</title>
<script type="module" src="./module.js"></script></head>
<body><perspective-lab panel="rotation" preset="eq9"></perspective-lab>
<perspective-lab panel="airy"></perspective-lab></body></html>`,
    );
    const site = await openSite(out, 'module-site');
    const { page } = site;
    await page.waitForFunction(
      () => {
        const [rotation, airy] = [...document.querySelectorAll('perspective-lab')].map(
          (el) => el.shadowRoot,
        );
        return (
          !!rotation?.querySelector('[data-readout="matrix"] .katex') &&
          !!rotation.querySelector('canvas') &&
          !!airy?.querySelector('svg .tick')
        );
      },
      undefined,
      { timeout: 30_000 },
    );
    expect(await page.evaluate(() => (window as unknown as { hostThree: string }).hostThree)).toBe(
      '187',
    );
    await site.done();
  });
});

describe('framework types (opt-in entries perspective-lab/react, /vue, /svelte)', () => {
  it('React 19 TSX: the element, its attributes and onstatechange; no nonsense panel, no onStateChange', async () => {
    const r = await done('reactTypes');
    expect(r.out).toBe('');
    expect(r.code).toBe(0);
  });

  it('Vue 3.5 with strictTemplates: the element and @statechange; no nonsense panel', async () => {
    const r = await done('vueTypes');
    expect(r.out).toBe('');
    expect(r.code).toBe(0);
  });

  it('Svelte 5 with svelte-check: the element and onstatechange; panel="nonsense" refused', async () => {
    // The app (src/Run.svelte) and bad/Bad.svelte in one run: one error, Bad's "nonsense".
    const r = await done('svelte');
    expect(r.code).not.toBe(0);
    expect(r.out).toMatch(/found 1 error\b/);
    expect(r.out).toMatch(/Bad\.svelte[\s\S]*"nonsense"/);
    expect(r.out).not.toMatch(/Run\.svelte/);
  });
});

describe('apps built with Vite, opened in Chromium (issue 27)', () => {
  for (const name of ['react', 'vue', 'svelte'] as const)
    it(`${name}: the element draws, and its statechange reaches the app's own state`, async () => {
      await succeeded(`${name}App`);
      const site = await openSite(join(at(name), 'dist'), `${name}-app`);
      await drawn(site.page, '[data-readout="matrix"] .katex');
      await showsState(site.page);
      if (name === 'react') await keepsStateWhenReordered(site.page);
      await site.done();
    });
});

describe('an Astro 5 site (issue 27)', () => {
  it('imports the element in its frontmatter and in an MDX page: built, both pages draw', async () => {
    const root = at('astro');
    await succeeded('astroSite');
    const out = join(root, 'dist');
    // The server's render left the bare tags in the HTML, for the browser to define.
    expect(readFileSync(join(out, 'index.html'), 'utf8')).toMatch(
      /<perspective-lab panel="rotation" preset="eq9"><\/perspective-lab>/,
    );
    for (const [path, panel] of [
      ['index.html', 'rotation'],
      ['notes/index.html', 'gimbal'],
    ] as const) {
      const site = await openSite(out, 'astro-site', path);
      await drawn(site.page);
      expect(
        await site.page.evaluate(() =>
          document.querySelector('perspective-lab')?.getAttribute('panel'),
        ),
      ).toBe(panel);
      await site.done(false);
    }
  });
});

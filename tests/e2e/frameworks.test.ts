/**
 * The package in other people's projects (issue 27): the packed tarball installed beside a
 * framework from the npm registry, in scratch projects set up side by side, and their template
 * checkers run as their users run them. React 19 TSX (tsc, strict, no skipLibCheck), Vue 3.5
 * with vue-tsc's strictTemplates, Svelte 5 with svelte-check: each accepts the element with its
 * attributes and its `statechange` handler once the package's framework types are opted into,
 * and refuses a panel that does not exist and a misspelt handler. A plain esbuild page, which
 * moves the loader and leaves the fonts behind, copies them and says where with setAssetPath:
 * in Chromium nothing fails to load and the formulas draw with the element's KaTeX faces.
 */
import { execFile, execFileSync } from 'node:child_process';
import {
  cpSync,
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
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadedFonts, serveFolder, useBrowser } from './browser';

let browser: Browser;
useBrowser((b) => (browser = b));

const exec = promisify(execFile);
const dir = mkdtempSync(join(tmpdir(), 'perspective-lab-frameworks-'));
let tarball = '';

/** A scratch project with these registry dependencies and the tarball installed. */
async function project(name: string, deps: readonly string[], files: Record<string, string>) {
  const root = join(dir, name);
  mkdirSync(root, { recursive: true });
  writeFileSync(
    join(root, 'package.json'),
    JSON.stringify({ name: `scratch-${name}`, private: true, type: 'module' }),
  );
  for (const [path, text] of Object.entries(files)) {
    mkdirSync(join(root, path, '..'), { recursive: true });
    writeFileSync(join(root, path), text);
  }
  await exec(
    'npm',
    [
      'install',
      '--no-audit',
      '--no-fund',
      '--ignore-scripts',
      '--loglevel',
      'error',
      tarball,
      ...deps,
    ],
    { cwd: root, maxBuffer: 1 << 24 },
  );
  return root;
}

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

const TSCONFIG = (extra: Record<string, unknown>, files: readonly string[]) =>
  JSON.stringify({
    compilerOptions: {
      target: 'ES2022',
      module: 'ESNext',
      moduleResolution: 'Bundler',
      lib: ['ES2022', 'DOM'],
      strict: true,
      noEmit: true,
      skipLibCheck: false,
      ...extra,
    },
    files,
  });

const REACT = `import type {} from 'perspective-lab/react';
import 'perspective-lab';

export function Turn() {
  return (
    <>
      <perspective-lab
        panel="rotation"
        angles="45,30,18"
        onstatechange={(e) => console.log(e.detail.angles[0].toFixed(1))}
      />
      {/* @ts-expect-error: no such panel */}
      <perspective-lab panel="nonsense" />
      {/* @ts-expect-error: React 19 calls only the lowercase onstatechange */}
      <perspective-lab onStateChange={() => {}} />
    </>
  );
}
`;

const VUE = `<script setup lang="ts">
import type {} from 'perspective-lab/vue';
import 'perspective-lab';
const seen = (e: CustomEvent<{ angles: readonly number[] }>) => console.log(e.detail.angles[0]);
</script>
<template>
  <perspective-lab panel="rotation" angles="45,30,18" @statechange="seen" />
  <!-- @vue-expect-error no such panel -->
  <perspective-lab panel="nonsense" />
</template>
`;

const SVELTE_GOOD = `<script lang="ts">
  import type {} from 'perspective-lab/svelte';
  import 'perspective-lab';
</script>
<perspective-lab panel="rotation" angles="45,30,18" onstatechange={(e) => console.log(e.detail.angles[0])}></perspective-lab>
`;
const SVELTE_BAD = `<script lang="ts">
  import type {} from 'perspective-lab/svelte';
</script>
<perspective-lab panel="nonsense"></perspective-lab>
`;

const ESBUILD_MAIN = `import { setAssetPath } from 'perspective-lab';
// esbuild puts the loader in out/; its fonts are copied to out/fonts/ (docs/frameworks.md).
setAssetPath(new URL('./fonts/', import.meta.url));
`;
const ESBUILD_BUILD = `import { build } from 'esbuild';
const [entry, outdir] = process.argv.slice(2);
await build({
  entryPoints: [entry],
  bundle: true,
  format: 'esm',
  splitting: true,
  outdir,
  logLevel: 'error',
});
`;
/** A host with three.js of its own: the element's module entry shares it (peer dependencies). */
const ESBUILD_MODULE = `import * as THREE from 'three';
import katex from 'katex';
import { setAssetPath } from 'perspective-lab/module';
setAssetPath(new URL('./fonts/', import.meta.url));
window.hostThree = THREE.REVISION;
window.hostKatex = katex.renderToString('x^2');
`;
/** The same host with the self-contained entry: two copies of three.js. */
const ESBUILD_BOTH = `import * as THREE from 'three';
import katex from 'katex';
import 'perspective-lab';
window.hostThree = THREE.REVISION;
window.hostKatex = katex.renderToString('x^2');
`;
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

const tsc = resolve('node_modules/.bin/tsc');
let react = '';
let vue = '';
let svelte = '';
let esbuild = '';

beforeAll(async () => {
  const packed = JSON.parse(
    execFileSync('npm', ['pack', '--json', '--pack-destination', dir], { encoding: 'utf8' }),
  ) as { filename: string }[];
  tarball = join(dir, packed[0]!.filename);
  // Three installs from the registry at once: the slowest sets the time.
  [react, vue, svelte, esbuild] = await Promise.all([
    project('react', ['@types/react@19'], {
      'main.tsx': REACT,
      'tsconfig.json': TSCONFIG({ jsx: 'react-jsx', types: [] }, ['main.tsx']),
    }),
    project('vue', ['vue@3.5', 'vue-tsc@2', 'typescript@5'], {
      'src/App.vue': VUE,
      'src/env.d.ts': 'export {};\n',
      'tsconfig.json': JSON.stringify({
        compilerOptions: JSON.parse(TSCONFIG({ jsx: 'preserve', types: [] }, [])).compilerOptions,
        vueCompilerOptions: { strictTemplates: true },
        include: ['src/**/*.ts', 'src/**/*.vue'],
      }),
    }),
    project('svelte', ['svelte@5', 'svelte-check@4', 'typescript@5'], {
      'src/Good.svelte': SVELTE_GOOD,
      'tsconfig.json': JSON.stringify({
        compilerOptions: JSON.parse(TSCONFIG({ types: [] }, [])).compilerOptions,
        include: ['src/**/*.svelte', 'src/**/*.ts'],
      }),
    }),
    // The host's own three.js, KaTeX and d3, at the versions the package is built with.
    project(
      'esbuild',
      [
        'esbuild@0.25',
        'three@0.187',
        'katex@0.19',
        'd3-axis@3',
        'd3-scale@4',
        'd3-selection@3',
        'd3-shape@3',
      ],
      {
        'main.js': ESBUILD_MAIN,
        'module.js': ESBUILD_MODULE,
        'both.js': ESBUILD_BOTH,
        'build.mjs': ESBUILD_BUILD,
      },
    ),
  ]);
}, 300_000);

afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('a plain esbuild page (issue 27)', () => {
  it('finds its fonts where setAssetPath says: nothing fails to load, formulas in the element’s faces', async () => {
    // esbuild's own binary comes from the registry as an optional dependency; its install script
    // (skipped) only checks it.
    await exec('node', ['build.mjs', 'main.js', 'out'], { cwd: esbuild });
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
    const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    const page = await context.newPage();
    const errors: string[] = [];
    const failed: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('requestfailed', (r) => failed.push(r.url()));
    page.on('response', (r) => {
      if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
    });
    // A made-up origin: this file runs beside the other browser tests, without their server.
    const root = await serveFolder(page, 'esbuild-site', out, 'http://scratch.test/');
    await page.goto(`${root}index.html`);
    await page.waitForFunction(
      () =>
        !!document
          .querySelector('perspective-lab')
          ?.shadowRoot?.querySelector('[data-readout="matrix"] .katex'),
      undefined,
      { timeout: 30_000 },
    );
    expect(await loadedFonts(page)).toContain('PerspectiveLab-KaTeX_Main');
    expect(failed).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('one three.js (issue 27): perspective-lab/module', () => {
  it('a host with three.js, KaTeX and d3 of its own bundles one copy of each; rotation and airy panels draw', async () => {
    await Promise.all([
      exec('node', ['build.mjs', 'module.js', 'out-module'], { cwd: esbuild }),
      exec('node', ['build.mjs', 'both.js', 'out-both'], { cwd: esbuild }),
    ]);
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
    const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    const page = await context.newPage();
    const errors: string[] = [];
    const failed: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('requestfailed', (r) => failed.push(r.url()));
    page.on('response', (r) => {
      if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
    });
    const root = await serveFolder(page, 'module-site', out, 'http://scratch-module.test/');
    await page.goto(`${root}index.html`);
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
    expect(await loadedFonts(page)).toContain('PerspectiveLab-KaTeX_Main');
    expect(failed).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('framework types (opt-in entries perspective-lab/react, /vue, /svelte)', () => {
  it('React 19 TSX: the element, its attributes and onstatechange; no nonsense panel, no onStateChange', async () => {
    const r = await check(tsc, ['-p', 'tsconfig.json'], react);
    expect(r.out).toBe('');
    expect(r.code).toBe(0);
  });

  it('Vue 3.5 with strictTemplates: the element and @statechange; no nonsense panel', async () => {
    const r = await check(
      join(vue, 'node_modules/.bin/vue-tsc'),
      ['--noEmit', '-p', 'tsconfig.json'],
      vue,
    );
    expect(r.out).toBe('');
    expect(r.code).toBe(0);
  });

  it('Svelte 5 with svelte-check: the element and onstatechange; panel="nonsense" refused', async () => {
    const bin = join(svelte, 'node_modules/.bin/svelte-check');
    const good = await check(bin, ['--tsconfig', 'tsconfig.json', '--threshold', 'error'], svelte);
    expect(good.out).toMatch(/0 errors/);
    expect(good.code).toBe(0);
    writeFileSync(join(svelte, 'src/Bad.svelte'), SVELTE_BAD);
    const bad = await check(bin, ['--tsconfig', 'tsconfig.json', '--threshold', 'error'], svelte);
    expect(bad.code).not.toBe(0);
    expect(bad.out).toMatch(/Bad\.svelte[\s\S]*"nonsense"/);
  });
});

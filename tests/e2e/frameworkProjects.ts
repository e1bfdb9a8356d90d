/**
 * The scratch projects of tests/e2e/frameworks.test.ts (issue 27): for each, its registry
 * dependencies and its files, as a user of that framework would write them. They are installed
 * beside the packed tarball by the e2e global setup, in the background while the other browser
 * tests run (installs wait on the network, not the CPU); the test waits for them.
 */
import { execFile, execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { promisify } from 'node:util';

const exec = promisify(execFile);

const TSCONFIG = (extra: Record<string, unknown>, more: Record<string, unknown>) =>
  JSON.stringify({
    compilerOptions: {
      target: 'ES2022',
      module: 'ESNext',
      moduleResolution: 'Bundler',
      lib: ['ES2022', 'DOM'],
      strict: true,
      noEmit: true,
      skipLibCheck: false,
      types: [],
      ...extra,
    },
    ...more,
  });

/** A page of a Vite app: its root element and its entry script. */
const INDEX = (root: string, entry: string) =>
  `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>app</title></head>
<body><div id="${root}"></div><script type="module" src="${entry}"></script></body></html>
`;

/** What the React type check reads: the element, a misspelt panel and handler refused. */
export const REACT_TYPES = `import type {} from 'perspective-lab/react';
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

/**
 * The React app: the element's state shown beside it through React's own state, and a keyed
 * list of two more elements that a button reverses (React moves their DOM nodes).
 */
const REACT_APP = `import type {} from 'perspective-lab/react';
import 'perspective-lab';
import { useState } from 'react';
import { createRoot } from 'react-dom/client';

function App() {
  const [angle, setAngle] = useState('');
  const [order, setOrder] = useState(['a', 'b']);
  return (
    <main>
      <perspective-lab
        panel="rotation"
        angles="45,30,18"
        onstatechange={(e) => setAngle(e.detail.angles[0].toFixed(1))}
      />
      <output id="seen">{angle}</output>
      <button id="reverse" onClick={() => setOrder([...order].reverse())}>reverse</button>
      <ul id="list">
        {order.map((k) => (
          <li key={k}>
            <perspective-lab id={'item-' + k} panel="q8" group={'list-' + k} />
          </li>
        ))}
      </ul>
    </main>
  );
}

createRoot(document.getElementById('root')!).render(<App />);
`;

export const VUE_TYPES = `<script setup lang="ts">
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

const VUE_APP = `<script setup lang="ts">
import { ref } from 'vue';
import type {} from 'perspective-lab/vue';
const seen = ref('');
const show = (e: CustomEvent<{ angles: readonly number[] }>) => {
  seen.value = e.detail.angles[0]!.toFixed(1);
};
</script>
<template>
  <perspective-lab panel="rotation" angles="45,30,18" @statechange="show" />
  <output id="seen">{{ seen }}</output>
</template>
`;

const SVELTE_APP = `<script lang="ts">
  import type {} from 'perspective-lab/svelte';
  import 'perspective-lab';
  let seen = $state('');
</script>
<perspective-lab panel="rotation" angles="45,30,18" onstatechange={(e) => (seen = e.detail.angles[0].toFixed(1))}></perspective-lab>
<output id="seen">{seen}</output>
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

/** An Astro component of the author's: the element, and the script that defines it in the browser. */
const ASTRO_LAB = `---
// Runs on the server at build time: importing the element there defines nothing, throws nothing.
import 'perspective-lab';
const { panel, preset } = Astro.props;
---
<perspective-lab panel={panel} preset={preset}></perspective-lab>
<script>
  import 'perspective-lab';
</script>
`;
const ASTRO_INDEX = `---
import 'perspective-lab';
import Lab from '../components/Lab.astro';
---
<html lang="en"><head><meta charset="utf-8"><title>Astro</title></head>
<body><h1>Astro</h1><Lab panel="rotation" preset="eq9" /></body></html>
`;
const ASTRO_MDX = `import 'perspective-lab';
import Lab from '../components/Lab.astro';

# Notes

The gimbal, in an MDX page:

<Lab panel="gimbal" />
`;

/** A Vite config with the framework's plugin, its output in dist/ with relative paths. */
const VITE_CONFIG = (plugin: string, call: string) =>
  `import ${plugin};\nexport default { base: './', plugins: [${call}], logLevel: 'error' };\n`;

export const PROJECTS = {
  react: {
    deps: [
      'react@19',
      'react-dom@19',
      '@types/react@19',
      '@types/react-dom@19',
      'vite@8',
      '@vitejs/plugin-react@6',
    ],
    files: {
      'main.tsx': REACT_TYPES,
      'src/app.tsx': REACT_APP,
      'index.html': INDEX('root', '/src/app.tsx'),
      'vite.config.js': VITE_CONFIG("react from '@vitejs/plugin-react'", 'react()'),
      'tsconfig.json': TSCONFIG({ jsx: 'react-jsx' }, { files: ['main.tsx', 'src/app.tsx'] }),
    },
  },
  vue: {
    deps: ['vue@3.5', 'vue-tsc@2', 'typescript@5', 'vite@8', '@vitejs/plugin-vue@6'],
    files: {
      'src/App.vue': VUE_TYPES,
      'src/Run.vue': VUE_APP,
      'src/main.js': `import { createApp } from 'vue';\nimport 'perspective-lab';\nimport Run from './Run.vue';\ncreateApp(Run).mount('#app');\n`,
      'src/env.d.ts': 'export {};\n',
      'index.html': INDEX('app', '/src/main.js'),
      // The element is the browser's, not a Vue component: the docs' one line of config.
      'vite.config.js': VITE_CONFIG(
        "vue from '@vitejs/plugin-vue'",
        "vue({ template: { compilerOptions: { isCustomElement: (tag) => tag === 'perspective-lab' } } })",
      ),
      'tsconfig.json': TSCONFIG(
        { jsx: 'preserve' },
        {
          vueCompilerOptions: { strictTemplates: true },
          include: ['src/**/*.ts', 'src/**/*.vue'],
        },
      ),
    },
  },
  svelte: {
    deps: [
      'svelte@5',
      'svelte-check@4',
      'typescript@5',
      'vite@8',
      '@sveltejs/vite-plugin-svelte@7',
    ],
    files: {
      'src/Run.svelte': SVELTE_APP,
      'src/main.js': `import { mount } from 'svelte';\nimport Run from './Run.svelte';\nmount(Run, { target: document.getElementById('app') });\n`,
      'index.html': INDEX('app', '/src/main.js'),
      'vite.config.js': VITE_CONFIG("{ svelte } from '@sveltejs/vite-plugin-svelte'", 'svelte()'),
      // The app and a file that must fail, checked in one run: one error, that file's.
      'tsconfig.json': TSCONFIG(
        {},
        { include: ['src/**/*.svelte', 'src/**/*.ts', 'bad/**/*.svelte'] },
      ),
      'bad/Bad.svelte': SVELTE_BAD,
    },
  },
  // The host's own three.js, KaTeX and d3, at the versions the package is built with.
  esbuild: {
    deps: [
      'esbuild@0.25',
      'three@0.187',
      'katex@0.19',
      'd3-axis@3',
      'd3-scale@4',
      'd3-selection@3',
      'd3-shape@3',
    ],
    files: {
      'main.js': ESBUILD_MAIN,
      'module.js': ESBUILD_MODULE,
      'both.js': ESBUILD_BOTH,
      'build.mjs': ESBUILD_BUILD,
    },
  },
  // Astro 5 (the last to run on Node 20) with its MDX integration of the same time.
  astro: {
    deps: ['astro@5', '@astrojs/mdx@4'],
    files: {
      'astro.config.mjs': `import { defineConfig } from 'astro/config';\nimport mdx from '@astrojs/mdx';\nexport default defineConfig({ base: '/astro-site', integrations: [mdx()], logLevel: 'error' });\n`,
      'src/components/Lab.astro': ASTRO_LAB,
      'src/pages/index.astro': ASTRO_INDEX,
      'src/pages/notes.mdx': ASTRO_MDX,
    },
  },
} as const satisfies Record<string, { deps: readonly string[]; files: Record<string, string> }>;

export type ProjectName = keyof typeof PROJECTS;

/** The file, in the folder given to `installProjects`, that says how the installs went. */
export const READY = 'ready.json';

/**
 * Packs the package (dist/ must be built) and installs every project beside the tarball, all at
 * once: the slowest sets the time. Writes `READY` in `dir` ({ ok } or { error }) when done.
 */
export async function installProjects(dir: string): Promise<void> {
  try {
    const packed = JSON.parse(
      execFileSync('npm', ['pack', '--json', '--pack-destination', dir], { encoding: 'utf8' }),
    ) as { filename: string }[];
    const tarball = join(dir, packed[0]!.filename);
    await Promise.all(
      Object.entries(PROJECTS).map(async ([name, { deps, files }]) => {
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
      }),
    );
    writeFileSync(join(dir, READY), JSON.stringify({ ok: true }));
  } catch (e) {
    writeFileSync(join(dir, READY), JSON.stringify({ error: String(e) }));
  }
}

/**
 * The npm package (issue 11): `npm pack` of the built project installs into a scratch project
 * with nothing else; there `import 'perspective-lab'` registers the element with its types,
 * Vite builds a page that uses it, and `perspective-lab/core` runs in Node, without a DOM.
 */
import { describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { Browser } from 'playwright-core';
import { eulerToMatrix } from '../../src/core';
import { PANEL_NAMES } from '../../src/state';
import { serveFolder, useBrowser } from './browser';

let browser: Browser;
useBrowser((b) => (browser = b));

const bin = (name: string) => resolve('node_modules/.bin', name);
const run = (cmd: string, args: string[], cwd: string): string =>
  execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

const MAIN = `import 'perspective-lab';
import type { LabState, PerspectiveLabAttributes } from 'perspective-lab';
import { eulerToMatrix } from 'perspective-lab/core';

// HTMLElementTagNameMap knows the element: its state, setState and derived are typed.
const el = document.querySelector('perspective-lab')!;
el.setState({ angles: [45, 30, 18] });
const state: LabState = el.state;
const angle: number = el.derived.axisAngle.angle;
const attributes: PerspectiveLabAttributes = { panel: 'rotation', theme: 'dark', order: 'ZYX' };
// @ts-expect-error: no such panel
const wrong: PerspectiveLabAttributes = { panel: 'nonsense' };
const m = eulerToMatrix([Math.PI / 4, Math.PI / 6, Math.PI / 10], 'ZYX', 'extrinsic');
// statechange is a CustomEvent whose detail is the state (HTMLElementEventMap).
el.addEventListener('statechange', (e) => {
  const order: string = e.detail.order;
  void order;
});
el.addEventListener('statechange', () => {
  document.body.dataset.checked = [m[0][0].toFixed(3), state.order, attributes.panel, angle > 0, !!wrong].join(' ');
});
el.setState({ angles: [45, 30, 18.5] });
`;

/** Imported where there is no DOM (a server build): defines nothing, throws nothing. */
const SERVER = `const lab = await import('perspective-lab');
console.log(JSON.stringify({ exports: Object.keys(lab).sort(), elements: typeof customElements }));
`;

/** A Node project under module nodenext, checking the core's declarations without skipLibCheck. */
const NODENEXT = `import { eulerToMatrix, projectionRadius } from 'perspective-lab/core';
import type { Mat3 } from 'perspective-lab/core';
const m: Mat3 = eulerToMatrix([0.1, 0.2, 0.3], 'ZYX', 'extrinsic');
const r: number = projectionRadius('stereographic', 1);
// @ts-expect-error: not a map of the family
projectionRadius('mercator', 1);
console.log(m[0][0], r);
`;

const CORE = `import { eulerToMatrix, quatFromAxisAngle } from 'perspective-lab/core';
console.log(JSON.stringify({
  m: eulerToMatrix([Math.PI / 4, Math.PI / 6, Math.PI / 10], 'ZYX', 'extrinsic'),
  q: quatFromAxisAngle([0, 0, 1], Math.PI / 2),
  dom: typeof document,
}));
`;

describe('the npm package', () => {
  it('packs, installs alone, type-checks, builds a page with Vite and runs the core in Node', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'perspective-lab-pack-'));
    try {
      const packed = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', dir], '.')) as {
        filename: string;
        files: { path: string }[];
      }[];
      const files = packed[0]!.files.map((f) => f.path);
      expect(files).toContain('dist/perspective-lab.js');
      expect(files).toContain('dist/custom-elements.json');
      expect(files).toContain('dist/types/embed/index.d.ts');
      expect(files.some((f) => /^dist\/perspective-lab\/three-.*\.js$/.test(f))).toBe(true);
      // Editors' data, from the manifest: the tag, its attributes with their choices (issue 27).
      expect(files).toContain('dist/web-types.json');
      expect(files).toContain('dist/vscode.html-custom-data.json');
      // Source maps of its own code, not of the libraries it bundles (issue 27).
      expect(files).toContain('dist/perspective-lab.js.map');
      expect(files.some((f) => /^dist\/perspective-lab\/cameraPanel-.*\.js\.map$/.test(f))).toBe(
        true,
      );
      expect(files.some((f) => /^dist\/perspective-lab\/(three|katex|d3)-.*\.map$/.test(f))).toBe(
        false,
      );
      // Nothing of the app, the tests or the sources.
      expect(files.some((f) => /^(src|tests|bench)\//.test(f) || f === 'dist/index.html')).toBe(
        false,
      );

      const site = join(dir, 'site');
      mkdirSync(site);
      writeFileSync(
        join(site, 'package.json'),
        JSON.stringify({ name: 'scratch', private: true, type: 'module' }),
      );
      // No dependencies to fetch: the package bundles what it uses.
      run(
        'npm',
        [
          'install',
          '--offline',
          '--no-audit',
          '--no-fund',
          '--ignore-scripts',
          join(dir, packed[0]!.filename),
        ],
        site,
      );

      const installed = join(site, 'node_modules/perspective-lab');
      const webTypes = JSON.parse(readFileSync(join(installed, 'dist/web-types.json'), 'utf8')) as {
        contributions: {
          html: {
            elements: {
              name: string;
              attributes: { name: string; values?: { name: string }[] }[];
            }[];
          };
        };
      };
      const tag = webTypes.contributions.html.elements[0]!;
      expect(tag.name).toBe('perspective-lab');
      expect(tag.attributes.find((a) => a.name === 'panel')!.values!.map((v) => v.name)).toEqual([
        ...PANEL_NAMES,
      ]);
      expect(
        tag.attributes.find((a) => a.name === 'projection')!.values!.map((v) => v.name),
      ).toContain('pannini');
      const pkg = JSON.parse(readFileSync(join(installed, 'package.json'), 'utf8')) as Record<
        string,
        unknown
      >;
      expect(pkg['web-types']).toBe('./dist/web-types.json');
      const customData = JSON.parse(
        readFileSync(join(installed, 'dist/vscode.html-custom-data.json'), 'utf8'),
      ) as { tags: { name: string; attributes: { name: string }[] }[] };
      expect(customData.tags[0]!.attributes.map((a) => a.name)).toContain('lens');

      // The core in Node: the same numbers as the source, and no DOM anywhere.
      writeFileSync(join(site, 'core.mjs'), CORE);
      const core = JSON.parse(run('node', ['core.mjs'], site)) as {
        m: number[][];
        q: number[];
        dom: string;
      };
      expect(core.m).toEqual(
        eulerToMatrix([Math.PI / 4, Math.PI / 6, Math.PI / 10], 'ZYX', 'extrinsic'),
      );
      expect(core.q[0]).toBeCloseTo(Math.SQRT1_2, 15);
      expect(core.dom).toBe('undefined');

      // The element's module in Node, as a server build imports it (issue 27).
      writeFileSync(join(site, 'server.mjs'), SERVER);
      expect(JSON.parse(run('node', ['server.mjs'], site))).toEqual({
        exports: ['PerspectiveLabElement', 'definePerspectiveLab', 'setAssetPath'],
        elements: 'undefined',
      });

      // The core's declarations under module nodenext, without skipLibCheck (issue 27).
      const nodenext = join(site, 'nodenext');
      mkdirSync(nodenext);
      writeFileSync(join(nodenext, 'main.ts'), NODENEXT);
      writeFileSync(
        join(nodenext, 'tsconfig.json'),
        JSON.stringify({
          compilerOptions: {
            target: 'ES2022',
            module: 'nodenext',
            moduleResolution: 'nodenext',
            strict: true,
            noEmit: true,
            skipLibCheck: false,
            types: [],
            typeRoots: [],
          },
          files: ['main.ts'],
        }),
      );
      writeFileSync(join(nodenext, 'package.json'), JSON.stringify({ type: 'module' }));
      try {
        run(bin('tsc'), ['-p', 'tsconfig.json'], nodenext);
      } catch (e) {
        throw new Error(`nodenext: ${(e as { stdout?: string }).stdout ?? String(e)}`, {
          cause: e,
        });
      }

      // The declarations: a strict TypeScript project type-checks against them.
      writeFileSync(join(site, 'main.ts'), MAIN);
      writeFileSync(
        join(site, 'tsconfig.json'),
        JSON.stringify({
          compilerOptions: {
            target: 'ES2022',
            module: 'ESNext',
            moduleResolution: 'Bundler',
            lib: ['ES2022', 'DOM'],
            strict: true,
            noEmit: true,
            types: [],
          },
          files: ['main.ts'],
        }),
      );
      run(bin('tsc'), ['-p', 'tsconfig.json'], site);

      // Vite builds a page that uses the element.
      writeFileSync(
        join(site, 'index.html'),
        `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Scratch</title>
<script type="module" src="./main.ts"></script></head>
<body><perspective-lab panel="rotation" preset="eq9"></perspective-lab></body></html>`,
      );
      run(bin('vite'), ['build', '--base', './', '--logLevel', 'error'], site);
      const out = join(site, 'dist');
      const built = readdirSync(join(out, 'assets'));
      expect(built.some((f) => f.endsWith('.woff2'))).toBe(true);

      // …and that page works in the browser.
      const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
      const page = await context.newPage();
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      const root = await serveFolder(page, 'scratch-site', out);
      await page.goto(`${root}index.html`);
      await page.waitForFunction(() => document.body.dataset.checked);
      expect(await page.evaluate(() => document.body.dataset.checked)).toBe(
        '0.612 ZYX rotation true true',
      );
      await page.waitForFunction(
        () =>
          !!document
            .querySelector('perspective-lab')
            ?.shadowRoot?.querySelector('[data-readout="matrix"] .katex'),
      );
      // The formulas draw with the element's own font families (a host's KaTeX keeps its own).
      const families = await page.evaluate(async () => {
        await document.fonts.ready;
        return [...new Set([...document.fonts].map((f) => f.family.replace(/["']/g, '')))];
      });
      expect(families).toContain('PerspectiveLab-KaTeX_Main');
      expect(families.filter((f) => f.startsWith('KaTeX_'))).toEqual([]);
      expect(errors).toEqual([]);
      await context.close();
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    // npm pack, npm install, tsc and a Vite build: slow on a busy 2-core machine.
  }, 240_000);
});

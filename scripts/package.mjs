#!/usr/bin/env node
// The last step of `npm run build`: what the npm package adds to the built files — TypeScript
// declarations (dist/types) and the Custom Elements Manifest (dist/custom-elements.json).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { runnerImport } from 'vite';

rmSync('dist/types', { recursive: true, force: true });
execFileSync('node_modules/.bin/tsc', ['-p', 'tsconfig.types.json'], { stdio: 'inherit' });

// Declarations that resolve under `module: nodenext` too: every relative import names its file
// (`./quat.js`, `./state/index.js`), as Node's ESM resolution requires.
function withExtensions(file) {
  const text = readFileSync(file, 'utf8');
  const fixed = text.replace(
    /(from\s+|import\(\s*)(['"])(\.{1,2}\/[^'"]+?)\2/g,
    (whole, lead, quote, spec) => {
      if (/\.(js|mjs|cjs|json)$/.test(spec)) return whole;
      const base = join(dirname(file), spec);
      if (existsSync(`${base}.d.ts`)) return `${lead}${quote}${spec}.js${quote}`;
      if (existsSync(join(base, 'index.d.ts'))) return `${lead}${quote}${spec}/index.js${quote}`;
      return whole;
    },
  );
  if (fixed !== text) writeFileSync(file, fixed);
}
const walk = (dir) => {
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) walk(path);
    else if (entry.name.endsWith('.d.ts')) withExtensions(path);
  }
};
walk('dist/types');
// The frameworks' template types (frameworks/*.d.ts, written against dist/types' layout): each
// augments its framework's module, so each is its own entry, read only by those who opt in.
mkdirSync('dist/types/frameworks', { recursive: true });
for (const name of readdirSync('frameworks'))
  if (name.endsWith('.d.ts'))
    writeFileSync(join('dist/types/frameworks', name), readFileSync(join('frameworks', name)));
// Source maps for the package's own chunks only: three.js, KaTeX, d3 and exifr are the
// libraries' own code (a host debugs them from their packages), and their maps would be most of
// the tarball.
for (const name of readdirSync('dist/perspective-lab')) {
  if (!/^(three|katex|d3|mini\.esm)-.*\.js$/.test(name)) continue;
  const file = join('dist/perspective-lab', name);
  rmSync(`${file}.map`, { force: true });
  writeFileSync(file, readFileSync(file, 'utf8').replace(/\n\/\/# sourceMappingURL=\S+\s*$/, '\n'));
}
const { module } = await runnerImport('/scripts/manifest.ts');
mkdirSync('dist', { recursive: true });
const manifest = module.buildManifest();
writeFileSync('dist/custom-elements.json', `${JSON.stringify(manifest, null, 2)}\n`);
// The same, for editors: JetBrains web-types and VS Code's HTML custom data.
const { version } = JSON.parse(readFileSync('package.json', 'utf8'));
writeFileSync(
  'dist/web-types.json',
  `${JSON.stringify(module.webTypes(manifest, version), null, 2)}\n`,
);
writeFileSync(
  'dist/vscode.html-custom-data.json',
  `${JSON.stringify(module.htmlCustomData(manifest), null, 2)}\n`,
);

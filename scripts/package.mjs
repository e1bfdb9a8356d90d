#!/usr/bin/env node
// The last step of `npm run build`: what the npm package adds to the built files — TypeScript
// declarations (dist/types) and the Custom Elements Manifest (dist/custom-elements.json).
import { execFileSync } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { runnerImport } from 'vite';

rmSync('dist/types', { recursive: true, force: true });
execFileSync('node_modules/.bin/tsc', ['-p', 'tsconfig.types.json'], { stdio: 'inherit' });
const { module } = await runnerImport('/scripts/manifest.ts');
mkdirSync('dist', { recursive: true });
writeFileSync('dist/custom-elements.json', `${JSON.stringify(module.buildManifest(), null, 2)}\n`);

#!/usr/bin/env node
// `npm run bench`: runs bench/run.ts through Vite's module runner (TypeScript, no build step).
// The code it measures is always a production build: the app in dist/, the core in
// dist/bench/node (see bench/run.ts).
import { runnerImport } from 'vite';

const { module } = await runnerImport('/bench/run.ts');
await module.main(process.argv.slice(2));

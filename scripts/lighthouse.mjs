#!/usr/bin/env node
// `npm run lighthouse`: runs scripts/lighthouse.ts through Vite's module runner.
import { runnerImport } from 'vite';

const { module } = await runnerImport('/scripts/lighthouse.ts');
await module.main();

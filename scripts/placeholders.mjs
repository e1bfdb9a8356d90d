#!/usr/bin/env node
// `npm run placeholders`: runs scripts/placeholders.ts through Vite's module runner.
import { runnerImport } from 'vite';

const { module } = await runnerImport('/scripts/placeholders.ts');
await module.main();

#!/usr/bin/env node
// `npm run first-pictures`: runs scripts/drawFirstPictures.ts through Vite's module runner.
import { runnerImport } from 'vite';

const { module } = await runnerImport('/scripts/drawFirstPictures.ts');
module.main();

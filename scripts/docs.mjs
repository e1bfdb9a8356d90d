#!/usr/bin/env node
// `npm run docs`: writes the generated references in docs/ (see scripts/generatedDocs.ts).
import { writeFileSync } from 'node:fs';
import { runnerImport } from 'vite';

const { module } = await runnerImport('/scripts/generatedDocs.ts');
for (const [path, text] of Object.entries(await module.generatedDocs())) writeFileSync(path, text);

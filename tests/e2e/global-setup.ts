/**
 * Builds the app once, serves it with `vite preview` on a free local port, and stops the
 * server after the run. Set E2E_SKIP_BUILD=1 to reuse an existing dist/.
 */
import { spawnSync } from 'node:child_process';
import type { TestProject } from 'vitest/node';
import { startPreview } from '../../scripts/preview';

export default async function setup(project: TestProject): Promise<() => void> {
  if (!process.env.E2E_SKIP_BUILD) {
    // The project's whole build: the app, dist/perspective-lab.js and the offline file.
    const build = spawnSync('npm', ['run', 'build', '--silent'], { stdio: 'inherit' });
    if (build.status !== 0) throw new Error('npm run build failed');
  }
  const { base, stop } = await startPreview();
  project.provide('baseUrl', base);
  return stop;
}

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}

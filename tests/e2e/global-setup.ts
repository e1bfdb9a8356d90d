/**
 * Builds the app once, serves it with `vite preview` on a free local port, and stops the
 * server after the run. Set E2E_SKIP_BUILD=1 to reuse an existing dist/. When the run includes
 * tests/e2e/frameworks.test.ts, its scratch projects are installed from the registry in the
 * background meanwhile (frameworkProjects.ts).
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { TestProject } from 'vitest/node';
import { startPreview } from '../../scripts/preview';
import { installProjects } from './frameworkProjects';

/** Whether this run's files include the frameworks test: all of them, or it by name. */
function runsFrameworks(): boolean {
  const named = process.argv.slice(2).filter((a) => /\.test\.ts$|^tests[\\/]/.test(a));
  return !named.length || named.some((a) => a.includes('frameworks'));
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  if (!process.env.E2E_SKIP_BUILD) {
    // The project's whole build: the app, dist/perspective-lab.js and the offline file.
    const build = spawnSync('npm', ['run', 'build', '--silent'], { stdio: 'inherit' });
    if (build.status !== 0) throw new Error('npm run build failed');
  }
  const { base, stop } = await startPreview();
  project.provide('baseUrl', base);
  let installs: Promise<void> = Promise.resolve();
  let dir = '';
  if (runsFrameworks()) {
    dir = mkdtempSync(join(tmpdir(), 'perspective-lab-frameworks-'));
    installs = installProjects(dir);
  }
  project.provide('frameworksDir', dir);
  return async () => {
    stop();
    await installs;
    if (dir) rmSync(dir, { recursive: true, force: true });
  };
}

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
    /** Where the frameworks test's projects are being installed ('' when it does not run). */
    frameworksDir: string;
  }
}

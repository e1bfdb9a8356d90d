/**
 * Builds the app once, serves it with `vite preview` on a fixed local port, and stops the
 * server after the run. Set E2E_SKIP_BUILD=1 to reuse an existing dist/.
 */
import { spawn, spawnSync } from 'node:child_process';
import type { TestProject } from 'vitest/node';

/** A port nobody is listening on (asked of the OS), so that parallel runs never collide. */
async function freePort(): Promise<number> {
  const { createServer } = await import('node:net');
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const address = server.address();
      server.close(() => resolve(typeof address === 'object' && address ? address.port : 4179));
    });
  });
}

async function waitFor(url: string, ms: number): Promise<void> {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    try {
      const r = await fetch(url);
      if (r.ok) return;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`preview server did not answer at ${url}`);
}

export default async function setup(project: TestProject): Promise<() => void> {
  if (!process.env.E2E_SKIP_BUILD) {
    // The project's whole build: the app, dist/perspective-lab.js and the offline file.
    const build = spawnSync('npm', ['run', 'build', '--silent'], { stdio: 'inherit' });
    if (build.status !== 0) throw new Error('npm run build failed');
  }
  const port = await freePort();
  const server = spawn(
    'node_modules/.bin/vite',
    // --bypass-lock: a developer's own preview server of this project may be running.
    ['preview', '--port', String(port), '--strictPort', '--host', '127.0.0.1', '--bypass-lock'],
    { stdio: ['ignore', 'ignore', 'pipe'] },
  );
  let stderr = '';
  server.stderr?.on('data', (chunk: Buffer) => (stderr += chunk.toString()));
  const base = `http://127.0.0.1:${port}/`;
  try {
    await waitFor(base, 30_000);
  } catch (e) {
    server.kill('SIGTERM');
    throw new Error(`${(e as Error).message}\n${stderr}`, { cause: e });
  }
  project.provide('baseUrl', base);
  return () => {
    server.kill('SIGTERM');
  };
}

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}

/**
 * `vite preview` of the built app on a free local port, for the end-to-end tests and the
 * benchmark. Resolves once the server answers; `stop` ends it.
 */
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';

/** A port nobody is listening on (asked of the OS), so that parallel runs never collide. */
export async function freePort(): Promise<number> {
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

export async function startPreview(): Promise<{ base: string; stop: () => void }> {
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
  const stop = (): void => {
    server.kill('SIGTERM');
  };
  try {
    await waitFor(base, 30_000);
  } catch (e) {
    stop();
    throw new Error(`${(e as Error).message}\n${stderr}`, { cause: e });
  }
  return { base, stop };
}

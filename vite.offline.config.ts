import { renameSync, rmSync } from 'node:fs';
import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { katexWoff2Only } from './vite.shared.ts';

/**
 * dist/perspective-lab-offline.html: the whole app in one file — scripts, styles and KaTeX's
 * fonts inlined — that works opened from disk (a teacher's USB stick).
 */
export default defineConfig({
  base: './',
  plugins: [
    katexWoff2Only(),
    viteSingleFile(),
    {
      name: 'perspective-lab-offline-name',
      closeBundle() {
        renameSync('dist/offline-tmp/index.html', 'dist/perspective-lab-offline.html');
        rmSync('dist/offline-tmp', { recursive: true, force: true });
      },
    },
  ],
  build: {
    target: 'es2022',
    outDir: 'dist/offline-tmp',
    emptyOutDir: true,
    copyPublicDir: false,
  },
});

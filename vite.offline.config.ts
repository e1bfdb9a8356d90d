import { readFileSync, renameSync, rmSync } from 'node:fs';
import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { katexWoff2Only, CSS_TARGET } from './vite.shared.ts';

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
      // One file that asks for nothing else: the icon goes inline too.
      name: 'perspective-lab-offline-icon',
      transformIndexHtml: {
        order: 'post',
        handler(html) {
          const svg = readFileSync('public/favicon.svg', 'utf8');
          const uri = `data:image/svg+xml,${encodeURIComponent(svg)}`;
          return html.replace(/href="(?:\.?\/)?favicon\.svg"/, `href="${uri}"`);
        },
      },
    },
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
    cssTarget: CSS_TARGET,
    outDir: 'dist/offline-tmp',
    emptyOutDir: true,
    copyPublicDir: false,
  },
});

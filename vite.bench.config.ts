import { defineConfig } from 'vite';
import { katexWoff2Only } from './vite.shared.ts';

/**
 * The benchmark's own pages (`npm run bench`): the baselines it compares the app with, built
 * by the same Vite in the same run, into dist/bench. With `--ssr bench/coreRotate.ts`, the
 * Node part of the benchmark instead.
 */
export default defineConfig({
  root: 'bench/pages',
  base: './',
  plugins: [katexWoff2Only()],
  build: {
    target: 'es2022',
    outDir: '../../dist/bench',
    emptyOutDir: false,
    rollupOptions: {
      input: {
        cube: 'bench/pages/cube.html',
        minimal: 'bench/pages/minimal.html',
        libraries: 'bench/pages/libraries.html',
      },
    },
  },
});

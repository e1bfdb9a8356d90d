import { defineConfig } from 'vite';

/**
 * dist/core/index.js: the pure math core as an ES module for Node and bundlers
 * (`import { eulerToMatrix } from 'perspective-lab/core'`). It touches no DOM.
 */
export default defineConfig({
  build: {
    target: 'es2022',
    outDir: 'dist/core',
    emptyOutDir: true,
    copyPublicDir: false,
    minify: false,
    sourcemap: true,
    lib: { entry: 'src/core/index.ts', formats: ['es'], fileName: () => 'index.js' },
  },
});

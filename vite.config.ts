import { defineConfig } from 'vite';
import type { Plugin } from 'vite';
import { katexWoff2Only, libraryChunks, CHUNK_WARNING_KB, CSS_TARGET } from './vite.shared.ts';

/**
 * In development the embed demo (public/embed-demo.html) loads `perspective-lab.js`, which only
 * the build writes: serve the element's source entry under that name instead.
 */
function embedInDev(): Plugin {
  return {
    name: 'perspective-lab-embed-in-dev',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        if (req.url?.split('?')[0] === '/perspective-lab.js') req.url = '/src/embed/index.ts';
        next();
      });
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [katexWoff2Only(), embedInDev()],
  // Pre-bundle from the app's own page only: public/ holds pages for the built embed.
  optimizeDeps: {
    entries: ['index.html'],
    include: [
      'katex',
      'three',
      'three/examples/jsm/controls/OrbitControls.js',
      'd3-axis',
      'd3-scale',
      'd3-selection',
      'd3-shape',
    ],
  },
  build: {
    target: 'es2022',
    cssTarget: CSS_TARGET,
    chunkSizeWarningLimit: CHUNK_WARNING_KB,
    sourcemap: true,
    rolldownOptions: { output: { codeSplitting: libraryChunks } },
  },
});

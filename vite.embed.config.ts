import { defineConfig } from 'vite';
import { katexWoff2Only } from './vite.shared.ts';

/**
 * dist/perspective-lab.js: one self-contained ES module that defines <perspective-lab>, with
 * KaTeX's fonts inlined, for article pages (one script tag, any number of elements).
 */
export default defineConfig({
  plugins: [katexWoff2Only()],
  build: {
    target: 'es2022',
    outDir: 'dist',
    emptyOutDir: false,
    copyPublicDir: false,
    assetsInlineLimit: Number.MAX_SAFE_INTEGER,
    lib: {
      entry: 'src/embed/index.ts',
      formats: ['es'],
      fileName: () => 'perspective-lab.js',
    },
  },
});

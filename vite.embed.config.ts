import { defineConfig } from 'vite';
import { katexWoff2Only, libraryChunks, CHUNK_WARNING_KB, CSS_TARGET } from './vite.shared.ts';

/**
 * dist/perspective-lab.js: a small ES module that defines <perspective-lab> and, on first use,
 * imports each panel's code from dist/perspective-lab/ beside it (resolved against
 * import.meta.url, so both can live in any folder or on a CDN path). three.js loads only for
 * panels with a 3-D view, d3 only for the airy panel's plots, and KaTeX's woff2 fonts only for
 * the glyphs a page draws.
 */
export default defineConfig({
  base: './',
  plugins: [katexWoff2Only()],
  build: {
    target: 'es2022',
    cssTarget: CSS_TARGET,
    chunkSizeWarningLimit: CHUNK_WARNING_KB,
    outDir: 'dist',
    emptyOutDir: false,
    copyPublicDir: false,
    // No <link rel=modulepreload> added to the host's document: the chunks import each other.
    modulePreload: false,
    assetsInlineLimit: 0,
    // Source maps of the package's own code (scripts/package.mjs drops the libraries' maps).
    sourcemap: true,
    rolldownOptions: {
      input: { 'perspective-lab': 'src/embed/index.ts' },
      preserveEntrySignatures: 'strict',
      output: {
        entryFileNames: '[name].js',
        chunkFileNames: 'perspective-lab/[name]-[hash].js',
        assetFileNames: 'perspective-lab/[name]-[hash][extname]',
        codeSplitting: libraryChunks,
      },
    },
  },
});

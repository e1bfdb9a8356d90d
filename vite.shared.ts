import type { Plugin } from 'vite';

/**
 * KaTeX declares each font in woff2, woff and ttf. Every browser this app runs in reads woff2, so
 * the older formats are dropped from the stylesheet: a much smaller embed and offline file.
 */
export function katexWoff2Only(): Plugin {
  return {
    name: 'katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css/.test(id)) return null;
      const css = code.replace(
        /,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\(["'](?:woff|truetype)["']\)/g,
        '',
      );
      // Stylesheet text, no mappings worth keeping.
      return { code: css, map: null };
    },
  };
}

/**
 * Chunks named for what they hold, so the network panel of a page that embeds one panel reads
 * plainly: three.js, KaTeX and d3 each in a file of their own, shared by the panels that use them.
 */
export const libraryChunks = {
  groups: [
    { name: 'three', test: /node_modules[\\/]three[\\/]/ },
    { name: 'katex', test: /node_modules[\\/]katex[\\/].*\.m?js$/ },
    { name: 'd3', test: /node_modules[\\/]d3-/ },
  ],
};

/** three.js alone is ~600 kB minified (150 kB gzipped): warn only for chunks beyond it. */
export const CHUNK_WARNING_KB = 650;

/**
 * The browsers the panels' styles are written for: light-dark() (the theme), container queries
 * and :has() are kept as written. (For older targets the CSS minifier rewrites light-dark() into
 * variables that only work where it also controls the color-scheme declarations: it broke the
 * palette's fallbacks.)
 */
export const CSS_TARGET = ['chrome123', 'edge123', 'firefox120', 'safari17.5'];

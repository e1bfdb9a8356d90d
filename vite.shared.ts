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
      return code.replace(
        /,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\(["'](?:woff|truetype)["']\)/g,
        '',
      );
    },
  };
}

/**
 * Where the loader finds the files it does not import as modules (KaTeX's fonts): by default the
 * folder the build put beside the loader (`dist/perspective-lab/`, found from the loader's own
 * URL). A bundler that moves the loader without that folder (esbuild, Rollup without plugins)
 * copies the folder where it likes and says where with `setAssetPath` (docs/frameworks.md).
 */

let assetPath: string | null = null;
const listeners = new Set<() => void>();

/**
 * Sets the folder the fonts are fetched from: an absolute URL or a path from the page
 * ('/static/perspective-lab/'); a trailing slash is added. Call it before the first element is
 * on the page, or at any time: fonts already registered follow. Anything but a non-empty string
 * or a URL is a TypeError.
 */
export function setAssetPath(url: string | URL): void {
  const text = url instanceof URL ? url.href : url;
  if (typeof text !== 'string' || text.trim() === '')
    throw new TypeError('setAssetPath: expected a URL or a path to a folder');
  assetPath = text.trim().endsWith('/') ? text.trim() : `${text.trim()}/`;
  for (const fn of listeners) fn();
}

/** The folder set by `setAssetPath`, or null for the default (beside the loader). */
export function getAssetPath(): string | null {
  return assetPath;
}

/** Calls `fn` whenever the asset path changes; returns the function that stops it. */
export function onAssetPath(fn: () => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

/**
 * `css` with each url() that names a file moved to the asset path (its file name kept); as it
 * is where no asset path is set.
 */
export function withAssetPath(css: string, path: string | null = assetPath): string {
  if (path === null) return css;
  return css.replace(/url\(\s*(["']?)([^"')]+)\1\s*\)/g, (_m, _q: string, href: string) => {
    if (href.startsWith('data:')) return `url(${href})`;
    const name = href.split(/[?#]/)[0]!.split('/').pop()!;
    return `url("${path}${name}")`;
  });
}

/**
 * KaTeX's stylesheet for panels inside shadow roots, without KaTeX's code: the element adopts it
 * before any panel has loaded. Browsers ignore @font-face rules declared inside a shadow root, so
 * the font faces are registered once at document level. Their woff2 files lie beside the script,
 * and the browser fetches only those of glyphs it draws.
 */
import katexCss from 'katex/dist/katex.min.css?inline';
import { onAssetPath, withAssetPath } from './assetPath';

const FONT_FACE = /@font-face\s*{[^}]*}/g;

/**
 * The element's own names for KaTeX's font families: its @font-face rules are the document's, and
 * a page with its own KaTeX (another version, other files) must keep drawing with its own faces.
 */
export const FONT_PREFIX = 'PerspectiveLab-';

/** `css` with every KaTeX font family renamed (`KaTeX_Main` → `PerspectiveLab-KaTeX_Main`). */
export function renameFontFamilies(css: string): string {
  // Only in font and font-family values: the font files' own names (in url()) stay as they are.
  return css.replace(/font(?:-family)?\s*:\s*([^;}]*)/g, (rule: string, names: string) =>
    rule.replace(names, names.replace(/(["']?)KaTeX_/g, `$1${FONT_PREFIX}KaTeX_`)),
  );
}

/** KaTeX's rules, less its @font-face rules (those go to the document), its families renamed. */
export const katexRules = renameFontFamilies(withoutFontFaces(katexCss));

/** The font faces' stylesheet once registered: a constructed sheet, or a <style>. */
let registered: CSSStyleSheet | HTMLStyleElement | null = null;

/** KaTeX's font faces, under the element's own family names, from the asset path if one is set. */
function fontFaceCss(): string {
  return fontFaces(katexCss)
    .map((face) => withAssetPath(renameFontFamilies(face)))
    .join('\n');
}

/** Registers KaTeX's font faces in the host document (once per page). */
export function registerKatexFonts(doc: Document = document): void {
  if (registered) return;
  const css = fontFaceCss();
  // A constructed stylesheet: allowed under a strict Content-Security-Policy (no 'unsafe-inline').
  const sheet = constructSheet(css);
  if (sheet) {
    doc.adoptedStyleSheets = [...doc.adoptedStyleSheets, sheet];
    registered = sheet;
  } else {
    const style = doc.createElement('style');
    style.dataset.perspectiveLab = 'katex-fonts';
    style.textContent = css;
    doc.head.append(style);
    registered = style;
  }
  // setAssetPath after the first element: the faces follow.
  onAssetPath(() => {
    if (registered instanceof HTMLStyleElement) registered.textContent = fontFaceCss();
    else registered?.replaceSync(fontFaceCss());
  });
}

/** A constructed stylesheet of `css`, or null where the browser cannot make one. */
export function constructSheet(css: string): CSSStyleSheet | null {
  try {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(css);
    return sheet;
  } catch {
    return null; // no constructable stylesheets (an old browser, jsdom): a <style> instead
  }
}

/**
 * The @font-face rules of a stylesheet. (A function of its argument on purpose: Vite 8's
 * bundler inlines the imported CSS — a concatenation of strings and asset URLs — into a
 * method call on it without parentheses, so `katexCss.match(…)` would bind to the last piece.)
 */
export function fontFaces(css: string): string[] {
  return css.match(FONT_FACE) ?? [];
}

/** The stylesheet less its @font-face rules (a function of its argument, as above). */
export function withoutFontFaces(css: string): string {
  return css.replace(FONT_FACE, '');
}

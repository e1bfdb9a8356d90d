/**
 * KaTeX's stylesheet for panels inside shadow roots, without KaTeX's code: the element adopts it
 * before any panel has loaded. Browsers ignore @font-face rules declared inside a shadow root, so
 * the font faces are registered once at document level. Their woff2 files lie beside the script,
 * and the browser fetches only those of glyphs it draws.
 */
import katexCss from 'katex/dist/katex.min.css?inline';

/** KaTeX's rules, less its @font-face rules (those go to the document). */
export const katexRules = withoutFontFaces(katexCss);

let fontsRegistered = false;

/** Registers KaTeX's font faces in the host document (once per page). */
export function registerKatexFonts(doc: Document = document): void {
  if (fontsRegistered) return;
  fontsRegistered = true;
  const css = fontFaces(katexCss).join('\n');
  // A constructed stylesheet: allowed under a strict Content-Security-Policy (no 'unsafe-inline').
  const sheet = constructSheet(css);
  if (sheet) doc.adoptedStyleSheets = [...doc.adoptedStyleSheets, sheet];
  else {
    const style = doc.createElement('style');
    style.dataset.perspectiveLab = 'katex-fonts';
    style.textContent = css;
    doc.head.append(style);
  }
}

/** A constructed stylesheet of `css`, or null where the browser cannot make one. */
export function constructSheet(css: string): CSSStyleSheet | null {
  try {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(css);
    return sheet;
  } catch {
    return null;
  }
}

const FONT_FACE = /@font-face\s*{[^}]*}/g;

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

/**
 * KaTeX for panels inside shadow roots. Browsers ignore @font-face rules declared inside a
 * shadow root, so the font faces are registered once at document level; the rest of KaTeX's
 * stylesheet is adopted by each shadow root.
 */
import katex from 'katex';
import katexCss from 'katex/dist/katex.min.css?inline';

export { katexCss };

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

/**
 * The @font-face rules of a stylesheet. (A function of its argument on purpose: Vite 8's
 * bundler inlines the imported CSS — a concatenation of strings and asset URLs — into a
 * method call on it without parentheses, so `katexCss.match(…)` would bind to the last piece.)
 */
export function fontFaces(css: string): string[] {
  return css.match(/@font-face\s*{[^}]*}/g) ?? [];
}

const lastTex = new WeakMap<Element, string>();

/**
 * Typesets `tex` into `element`, only when it differs from what is already there. Errors show
 * as KaTeX's red source text rather than throwing (throwOnError: false); no \href or \url.
 */
export function renderMath(
  element: HTMLElement,
  tex: string,
  options: { display?: boolean } = {},
): void {
  if (lastTex.get(element) === tex) return;
  lastTex.set(element, tex);
  katex.render(tex, element, {
    displayMode: options.display ?? false,
    throwOnError: false,
    trust: false,
    strict: 'ignore',
    output: 'htmlAndMathml',
  });
}

/** The same, strict: throws on any TeX error (for tests of authored formulas). */
export function renderMathStrict(tex: string): string {
  return katex.renderToString(tex, { throwOnError: true, strict: 'error', trust: false });
}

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

interface Typeset {
  tex: string;
  /** When it was last typeset (performance.now()). */
  at: number;
}

const typeset = new WeakMap<Element, Typeset>();
const pending = new Map<HTMLElement, { tex: string; display: boolean }>();
let flushFrame = 0;

/**
 * The shortest time between two typesettings of one readout while its value keeps changing
 * (a drag, an animation): about seven a second, which the eye can still read. The 3-D view
 * beside it follows every frame.
 */
const MATH_INTERVAL_MS = 150;
/** Time per animation frame spent on typesetting readouts that are waiting. */
const FRAME_BUDGET_MS = 4;

function typesetNow(element: HTMLElement, tex: string, display: boolean): void {
  typeset.set(element, { tex, at: performance.now() });
  delete element.dataset.pending;
  katex.render(tex, element, {
    displayMode: display,
    throwOnError: false,
    trust: false,
    strict: 'ignore',
    output: 'htmlAndMathml',
  });
}

/** Typesets waiting readouts, oldest first, within a budget per frame (at least one). */
function flush(): void {
  flushFrame = 0;
  const start = performance.now();
  let done = 0;
  for (const [element, job] of [...pending]) {
    if (!element.isConnected) {
      pending.delete(element);
      continue;
    }
    const last = typeset.get(element)?.at ?? -Infinity;
    if (start - last < MATH_INTERVAL_MS) continue;
    if (done > 0 && performance.now() - start > FRAME_BUDGET_MS) break;
    pending.delete(element);
    typesetNow(element, job.tex, job.display);
    done++;
  }
  if (pending.size) flushFrame = requestAnimationFrame(flush);
}

/**
 * Typesets `tex` into `element`, only when it differs from what is already there. A readout
 * that changes again within `MATH_INTERVAL_MS` of its last typesetting waits (marked
 * `data-pending`) and is typeset with its latest value a moment later, within a time budget per
 * frame, so a drag stays fluid; the first change after a pause is typeset at once. Errors show
 * as KaTeX's red source text rather than throwing (throwOnError: false); no \href or \url.
 */
export function renderMath(
  element: HTMLElement,
  tex: string,
  options: { display?: boolean } = {},
): void {
  const display = options.display ?? false;
  const last = typeset.get(element);
  if (last?.tex === tex) {
    if (pending.delete(element)) delete element.dataset.pending;
    return;
  }
  if (!last || performance.now() - last.at >= MATH_INTERVAL_MS) {
    pending.delete(element);
    typesetNow(element, tex, display);
    return;
  }
  pending.set(element, { tex, display });
  element.dataset.pending = '';
  if (!flushFrame) flushFrame = requestAnimationFrame(flush);
}

/** Typesets every waiting readout now (for printing, and for tests that read them). */
export function flushMath(): void {
  for (const [element, job] of [...pending]) {
    pending.delete(element);
    if (element.isConnected) typesetNow(element, job.tex, job.display);
  }
}

/** The same, strict: throws on any TeX error (for tests of authored formulas). */
export function renderMathStrict(tex: string): string {
  return katex.renderToString(tex, { throwOnError: true, strict: 'error', trust: false });
}

// A printed page shows every readout with its latest value.
if (typeof window !== 'undefined') window.addEventListener('beforeprint', flushMath);

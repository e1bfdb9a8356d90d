/**
 * The numbers in a formula's TeX, found so that a readout can be patched in place: where each
 * is, its sign where that may change in place, the formula's structure without them, and the
 * TeX that marks each for KaTeX. Pure string functions, no DOM.
 */

/**
 * The formula's numbers, as KaTeX prints them: runs of digits with an optional decimal part,
 * not part of a name (A1.2) or a length (6pt, 0.5em).
 */
const NUMBER = /(?<![A-Za-z\d.])\d+(?:\.\d+)?(?![\d.]|pt|em|ex|mu|px|cm|mm)/g;

/**
 * TeX after which a minus is unary (KaTeX sets it as an ordinary symbol, with no space around
 * it): the start, an opening bracket or brace, the start of an environment, a column or row
 * break, a comma, = or :, and any spacing commands after them. A number there may change sign in place: its minus is part of
 * its slot. Anything else (after a letter, a closing bracket) keeps its sign in the skeleton.
 */
const UNARY_BEFORE =
  /(?:^|(?<!\\)[([{&,=:]|\\\\|\\begin\{[A-Za-z*]+\}(?:\{[^{}]*\})?)(?:\s|\\[ ,;:!]|\\q?quad(?![A-Za-z]))*$/;

export interface NumberAt {
  /** Where the number starts in the TeX (at its minus, if that is part of it) and ends. */
  readonly start: number;
  readonly end: number;
  /** As written: "-0.326" (a unary minus with it), "0.326". */
  readonly token: string;
  /** Its sign may change in place (it stands where a minus is unary). */
  readonly signed: boolean;
}

export function numbersOf(tex: string): NumberAt[] {
  const out: NumberAt[] = [];
  for (const m of tex.matchAll(NUMBER)) {
    const at = m.index;
    const end = at + m[0].length;
    if (tex[at - 1] === '-' && UNARY_BEFORE.test(tex.slice(0, at - 1)))
      out.push({ start: at - 1, end, token: tex.slice(at - 1, end), signed: true });
    else out.push({ start: at, end, token: m[0], signed: UNARY_BEFORE.test(tex.slice(0, at)) });
  }
  return out;
}

/** Replaces each number of `tex` (with its unary minus) by what `f` makes of it. */
function mapNumbers(tex: string, f: (n: NumberAt, i: number) => string): string {
  let out = '';
  let from = 0;
  numbersOf(tex).forEach((n, i) => {
    out += tex.slice(from, n.start) + f(n, i);
    from = n.end;
  });
  return out + tex.slice(from);
}

export const skeletonOf = (tex: string): string => mapNumbers(tex, (n) => (n.signed ? '±#' : '#'));
export const tokensOf = (tex: string): string[] => numbersOf(tex).map((n) => n.token);
export const digitsOf = (token: string): string => (token.startsWith('-') ? token.slice(1) : token);

/**
 * The TeX given to KaTeX: each number (with a unary minus) in a group that marks it
 * (`\htmlData{n=i}`). A unary minus inside the group is set as it is outside it.
 */
export function withSlots(tex: string): string {
  return mapNumbers(tex, (n, i) => `{\\htmlData{n=${i}}{${n.token}}}`);
}

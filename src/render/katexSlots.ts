/**
 * A formula typeset with its numbers as slots: KaTeX's typesetting of the TeX with each number
 * marked (`\htmlData`), and where those numbers are in the HTML and MathML it made, so that a
 * change of numbers alone can be patched in place (see katex.ts).
 */
import katex from 'katex';
import { counters } from './counters';
import { parkedHtml } from './katexParking';
import { digitsOf, numbersOf, skeletonOf, tokensOf, withSlots } from './texNumbers';

/**
 * The numbers of a typeset formula, found in KaTeX's HTML and MathML, so that a change of
 * numbers alone is patched in place: no typesetting, no measuring, no layout read.
 */
export interface Slots {
  readonly element: HTMLElement;
  /** The formula with every number a # (±# where its sign can change): equal for two formulas that differ only in numbers. */
  readonly skeleton: string;
  /** Each number's digits, and its minus sign where it has one (a unary minus, in its group). */
  readonly html: readonly Text[];
  readonly signs: (HTMLElement | null)[];
  readonly mathml: readonly Element[];
  readonly annotation: Element | null;
  tokens: readonly string[];
  /** A sign changed since the MathML was made: it is made again (the formula typeset) once still. */
  resigned: boolean;
}

/**
 * Finds the formula's numbers in what KaTeX made of it: number i is the text in the HTML's
 * group marked n = i (after a minus sign of its own, when it has one), and the i-th <mn> of the
 * MathML; or there are no slots.
 */
export function findSlots(element: HTMLElement, tex: string): Slots | null {
  const numbers = numbersOf(tex);
  const html: Text[] = [];
  const signs: (HTMLElement | null)[] = [];
  for (const group of element.querySelectorAll('.katex-html [data-n]')) {
    const texts: Text[] = [];
    const walker = document.createTreeWalker(group, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode())
      if (n.nodeValue && n.nodeValue.trim()) texts.push(n as Text);
    const i = Number(group.getAttribute('data-n'));
    const number = numbers[i];
    if (!number || html[i]) return null;
    const negative = number.signed && number.token.startsWith('-');
    const digits = texts[negative ? 1 : 0];
    if (texts.length !== (negative ? 2 : 1) || digits?.nodeValue !== digitsOf(number.token))
      return null;
    if (number.signed) {
      // The minus (when there is one) and the digits side by side in the group: a sign is put
      // in, or taken out, just before the digits.
      if (digits.parentElement?.parentElement !== group) return null;
      const sign = negative ? texts[0]!.parentElement : null;
      if (negative && (texts[0]!.nodeValue !== '−' || sign?.parentElement !== group)) return null;
      signs[i] = sign;
    } else signs[i] = null;
    html[i] = digits;
  }
  const mathml = [...element.querySelectorAll('.katex-mathml mn')];
  if (html.length !== numbers.length || mathml.length !== numbers.length) return null;
  for (let i = 0; i < numbers.length; i++)
    if (!html[i] || mathml[i]!.textContent !== digitsOf(numbers[i]!.token)) return null;
  return {
    element,
    skeleton: skeletonOf(tex),
    html,
    signs,
    mathml,
    annotation: element.querySelector('.katex-mathml annotation'),
    tokens: numbers.map((n) => n.token),
    resigned: false,
  };
}

/**
 * KaTeX's typesetting of `tex` into `element`, its numbers marked as slots (the MathML's TeX
 * source is the formula as given); unmarked if marking them made it an error.
 */
export function render(element: HTMLElement, tex: string, display: boolean): void {
  counters.typeset.full++;
  const options = {
    displayMode: display,
    throwOnError: false,
    strict: 'ignore' as const,
    output: 'htmlAndMathml' as const,
  };
  katex.render(withSlots(tex), element, {
    ...options,
    trust: (context: { command: string }) => context.command === '\\htmlData',
  });
  if (element.querySelector('.katex-error'))
    katex.render(tex, element, { ...options, trust: false });
  trimMathml(element);
  const annotation = element.querySelector('.katex-mathml annotation');
  if (annotation) annotation.textContent = tex;
}

/**
 * Whether the slots' HTML is the formula's own still (on the page, or parked off it while the
 * formula is far from the screen: katexParking.ts), not that of an earlier typesetting.
 */
function holdsSlots(slots: Slots): boolean {
  const first = slots.html[0];
  if (!first) return false;
  if (first.isConnected) return true;
  return slots.element.isConnected && !!parkedHtml(slots.element)?.contains(first);
}

/** MathML elements whose children are their arguments, so many and in order (never changed). */
const FIXED_ARITY = new Set([
  'mfrac',
  'mroot',
  'msub',
  'msup',
  'msubsup',
  'munder',
  'mover',
  'munderover',
  'mmultiscripts',
  'semantics',
]);

/**
 * Takes out of KaTeX's MathML what only its look needs: an \`mstyle\` that sets nothing but
 * \`scriptlevel\` or \`displaystyle\` (one in every cell of a matrix) gives its place to its
 * children, and an empty \`mrow\` (before each \`&=\` of an aligned formula) goes. The MathML is
 * read by screen readers and found by a search in the page, never seen (KaTeX clips it to a
 * pixel), and every element of it the page must style and lay out: a quarter fewer for a matrix.
 * Where a parent takes its children as arguments (a fraction, a subscript), the count is kept.
 */
function trimMathml(element: HTMLElement): void {
  const mathml = element.querySelector('.katex-mathml');
  if (!mathml) return;
  for (const style of [...mathml.querySelectorAll('mstyle')]) {
    const plain = [...style.attributes].every(
      (a) => a.name === 'scriptlevel' || a.name === 'displaystyle',
    );
    const parent = style.parentElement?.localName ?? '';
    if (plain && (!FIXED_ARITY.has(parent) || style.children.length === 1))
      style.replaceWith(...style.childNodes);
  }
  for (const row of [...mathml.querySelectorAll('mrow')])
    if (!row.firstChild && !FIXED_ARITY.has(row.parentElement?.localName ?? '')) row.remove();
}

/**
 * Puts the numbers of `tex` into the formula's HTML, if it differs from what the slots show in
 * numbers alone (the same structure, and signs that may change only where a number's group has
 * its own minus): numbers are laid out in the flow of KaTeX's HTML, so other digits, or more or
 * fewer of them, move what follows as a fresh typesetting would. The TeX annotation follows at
 * once, the MathML with `writeSlotsMathml`. Returns null when it must be typeset in full, else
 * whether a number got longer (the formula may no longer fit its box).
 */
export function patchSlots(slots: Slots, tex: string): { grew: boolean } | null {
  if (skeletonOf(tex) !== slots.skeleton || !holdsSlots(slots)) return null;
  const tokens = tokensOf(tex);
  if (tokens.length !== slots.tokens.length) return null;
  const grew = tokens.some((t, i) => t.length > slots.tokens[i]!.length);
  for (let i = 0; i < tokens.length; i++) {
    const token = tokens[i]!;
    if (token === slots.tokens[i]) continue;
    const digits = digitsOf(token);
    const text = slots.html[i]!;
    if (text.nodeValue !== digits) text.nodeValue = digits;
    const negative = token.startsWith('-');
    if (negative === slots.tokens[i]!.startsWith('-')) continue;
    // A unary minus: the ordinary symbol KaTeX makes of it, just before the digits.
    const sign = slots.signs[i];
    if (sign) {
      sign.remove();
      slots.signs[i] = null;
    } else {
      const minus = document.createElement('span');
      minus.className = 'mord';
      minus.textContent = '−';
      text.parentElement!.before(minus);
      slots.signs[i] = minus;
    }
    slots.resigned = true;
  }
  if (slots.annotation) slots.annotation.textContent = tex;
  slots.tokens = tokens;
  return { grew };
}

/**
 * Puts the slots' latest numbers into the formula's MathML (text nodes kept: only their text).
 * Not for a formula whose signs changed (`resigned`): a sign there is a structure of its own.
 */
export function writeSlotsMathml(slots: Slots): void {
  for (let i = 0; i < slots.tokens.length; i++) {
    const mn = slots.mathml[i]!;
    const digits = digitsOf(slots.tokens[i]!);
    const text = mn.firstChild;
    if (mn.textContent === digits) continue;
    if (text?.nodeType === Node.TEXT_NODE && mn.childNodes.length === 1) text.nodeValue = digits;
    else mn.textContent = digits;
  }
}

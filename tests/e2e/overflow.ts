/**
 * "Nothing cut off": what of a panel sticks out of its box or is clipped inside it. Runs in the
 * page (pass it to page.evaluate). Every visible text run and every replaced element (canvas,
 * svg, input, select, button, img) must lie inside the host's box and inside each ancestor that
 * clips (overflow other than visible) — except inside a scroller the keyboard can reach
 * (overflow auto or scroll with a tab stop), which is the one sanctioned last resort.
 */
export interface Overflow {
  readonly host: string;
  readonly what: string;
  readonly by: number;
}

export function findOverflow(selector = 'perspective-lab'): Overflow[] {
  const found: Overflow[] = [];
  const SLACK = 1;
  const REPLACED = /^(CANVAS|svg|INPUT|SELECT|BUTTON|IMG|TEXTAREA)$/;
  const describe = (n: Node): string => {
    const el = n instanceof Element ? n : n.parentElement;
    const text = (n.textContent ?? '').trim().slice(0, 30);
    const where =
      el?.closest('[data-readout]')?.getAttribute('data-readout') ??
      el?.closest('[class]:not(span)')?.className ??
      '?';
    return `${where}: ${el?.tagName.toLowerCase()} "${text}"`;
  };
  const hidden = (el: Element): boolean => {
    if (
      el.classList.contains('katex-mathml') ||
      el.classList.contains('sr-only') ||
      el.classList.contains('visually-hidden')
    )
      return true;
    const cs = getComputedStyle(el);
    return cs.display === 'none' || cs.visibility === 'hidden';
  };
  for (const host of document.querySelectorAll<HTMLElement>(selector)) {
    const root = host.shadowRoot;
    if (!root || host.getBoundingClientRect().width === 0) continue;
    const hostRect = host.getBoundingClientRect();
    const name = host.id || host.getAttribute('panel') || 'panel';
    const check = (node: Node, rects: DOMRect[]): void => {
      for (const r of rects) {
        if (r.width === 0 && r.height === 0) continue;
        // Each ancestor that clips must hold it, up to the host; a keyboard scroller may hold
        // more than it shows.
        let inScroller = false;
        for (let e: Element | null = node.parentElement; e; e = e.parentElement) {
          const cs = getComputedStyle(e);
          if (cs.overflowX === 'visible') continue;
          if (
            (cs.overflowX === 'auto' || cs.overflowX === 'scroll') &&
            (e as HTMLElement).tabIndex >= 0
          ) {
            inScroller = true;
            break;
          }
          const b = e.getBoundingClientRect();
          const by = Math.max(b.left - r.left, r.right - b.right);
          if (by > SLACK) {
            found.push({ host: name, what: describe(node), by: Math.round(by) });
            return;
          }
        }
        if (inScroller) continue;
        const by = Math.max(hostRect.left - r.left, r.right - hostRect.right);
        if (by > SLACK) {
          found.push({ host: name, what: describe(node), by: Math.round(by) });
          return;
        }
      }
    };
    const visit = (parent: Node): void => {
      for (const n of parent.childNodes) {
        if (n.nodeType === Node.TEXT_NODE) {
          if (!(n.textContent ?? '').trim()) continue;
          const range = document.createRange();
          range.selectNodeContents(n);
          check(n, [...range.getClientRects()]);
        } else if (n instanceof Element) {
          if (hidden(n)) continue;
          if (REPLACED.test(n.tagName)) {
            check(n, [n.getBoundingClientRect()]);
            if (n.tagName !== 'BUTTON') continue;
          }
          visit(n);
        }
      }
    };
    visit(root);
  }
  // One line per place: the worst overflow of each part of each panel.
  const worst = new Map<string, Overflow>();
  for (const f of found) {
    const key = `${f.host}|${f.what.split(':')[0]}`;
    const seen = worst.get(key);
    if (!seen || seen.by < f.by) worst.set(key, f);
  }
  return [...worst.values()];
}

/**
 * "A slide never scrolls": what of the shown panel lies outside the window (a formula, a control,
 * a picture, a table), what inside it scrolls sideways, and whether the page itself is taller
 * than the window. Runs in the page (pass it to page.evaluate).
 */
export function offSlide(selector = 'perspective-lab'): string[] {
  const found: string[] = [];
  const host = document.querySelector(selector);
  const root = host?.shadowRoot;
  if (!root) return ['no panel'];
  if (document.documentElement.scrollHeight > innerHeight + 1)
    found.push(`the page scrolls: ${document.documentElement.scrollHeight} px in ${innerHeight}`);
  const name = (el: Element): string =>
    `${el.closest('[data-readout]')?.getAttribute('data-readout') ?? el.tagName.toLowerCase()} "${(el.textContent || el.getAttribute('aria-label') || '').trim().slice(0, 24)}"`;
  for (const el of root.querySelectorAll('.katex, button, input, select, svg, canvas, table')) {
    if (el.parentElement?.closest('svg')) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0 || getComputedStyle(el).visibility === 'hidden') continue;
    if (r.bottom > innerHeight + 1 || r.right > innerWidth + 1 || r.top < -1 || r.left < -1)
      found.push(`outside the screen: ${name(el)} at ${Math.round(r.top)}–${Math.round(r.bottom)}`);
  }
  for (const el of root.querySelectorAll<HTMLElement>('.math, .table-scroll'))
    if (el.getBoundingClientRect().height > 0 && el.scrollWidth > el.clientWidth + 1)
      found.push(`scrolls sideways: ${name(el)}`);
  return found;
}

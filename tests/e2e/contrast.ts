/**
 * Text contrast inside a panel's shadow root (WCAG 2.1, 1.4.3): every element that shows text of
 * its own, against the first solid background behind it. Runs in the page (page.evaluate).
 * Returns the elements below `minimum`, worst first.
 */
export interface LowContrast {
  readonly host: string;
  readonly text: string;
  readonly ratio: number;
  readonly colour: string;
  readonly background: string;
}

export function findLowContrast(args: { selector: string; minimum: number }): LowContrast[] {
  const parse = (c: string): [number, number, number, number] | null => {
    const m = /rgba?\(([^)]+)\)/.exec(c);
    if (!m) return null;
    const parts = m[1]!
      .split(/[\s,/]+/)
      .filter(Boolean)
      .map(Number);
    return [parts[0]!, parts[1]!, parts[2]!, parts[3] ?? 1];
  };
  const luminance = ([r, g, b]: readonly number[]): number => {
    const lin = (v: number) => {
      const s = v / 255;
      return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    };
    return 0.2126 * lin(r!) + 0.7152 * lin(g!) + 0.0722 * lin(b!);
  };
  /** The solid colour behind `el`, or null behind an image or a gradient (not judged here). */
  const backdrop = (el: Element): [number, number, number] | null => {
    for (let e: Element | null = el; e;) {
      const cs = getComputedStyle(e);
      if (cs.backgroundImage !== 'none') return null;
      const c = parse(cs.backgroundColor);
      if (c && c[3] > 0.95) return [c[0], c[1], c[2]];
      const parent: Element | null =
        e.parentElement ?? ((e.getRootNode() as ShadowRoot).host as Element | undefined) ?? null;
      e = parent;
    }
    const page = parse(getComputedStyle(document.documentElement).backgroundColor);
    return page && page[3] > 0 ? [page[0], page[1], page[2]] : [255, 255, 255];
  };
  const found: LowContrast[] = [];
  for (const host of document.querySelectorAll(args.selector)) {
    const root = host.shadowRoot;
    if (!root) continue;
    for (const el of root.querySelectorAll('*')) {
      if (el.closest('.katex-mathml, svg, [hidden], .sr-only')) continue;
      const own = [...el.childNodes].some(
        (n) => n.nodeType === Node.TEXT_NODE && (n.textContent ?? '').trim(),
      );
      const field = el instanceof HTMLInputElement && el.type === 'text';
      if (!own && !field) continue;
      const cs = getComputedStyle(el);
      if (cs.visibility === 'hidden' || cs.display === 'none') continue;
      const fg = parse(cs.color);
      const bg = backdrop(el);
      // Invisible on purpose (KaTeX phantoms) is not text to read.
      if (!fg || !bg || fg[3] === 0) continue;
      // Blend a translucent text colour onto its background.
      const a = fg[3];
      const ink = [0, 1, 2].map((i) => fg[i]! * a + bg[i]! * (1 - a));
      const l1 = luminance(ink);
      const l2 = luminance(bg);
      const ratio = (Math.max(l1, l2) + 0.05) / (Math.min(l1, l2) + 0.05);
      if (ratio < args.minimum)
        found.push({
          host: host.getAttribute('panel') ?? '?',
          text: (field ? (el as HTMLInputElement).value : (el.textContent ?? ''))
            .trim()
            .slice(0, 40),
          ratio: Math.round(ratio * 100) / 100,
          colour: cs.color,
          background: `rgb(${bg.join(', ')})`,
        });
    }
  }
  return found.sort((x, y) => x.ratio - y.ratio);
}

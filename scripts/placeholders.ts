/**
 * `npm run placeholders`: measures every panel kind of the built embed (dist/perspective-lab.js)
 * in headless Chromium at container widths from `FIRST` to `LAST` px, every `STEP` px, and writes
 * src/panels/placeholderTable.ts: the height each panel will have at each width and its
 * headings, so that a panel still loading holds its final size and its outline (the page never
 * moves when its code arrives; find-in-page and a screen reader's heading list find its parts).
 *
 * Run it after a change to a panel's layout (tests/e2e/placeholders.test.ts fails until then).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import type { Page } from 'playwright-core';
import { PANEL_NAMES } from '../src/state';
import { launch } from './chromium';
import { startPreview } from './preview';
import {
  FIRST_WIDTH as FIRST,
  LAST_WIDTH as LAST,
  WIDTH_STEP as STEP,
  measuredWidths as widths,
} from '../src/panels/placeholder';

/** Every panel kind a part can be (the lab is made of them). */
const KINDS = PANEL_NAMES.filter((n) => n !== 'lab');

/** A change of height between two neighbouring widths that is looked for to the pixel. */
const JUMP_PX = 24;

/** The widest part measured on a touch screen (phones and tablets). */
const LAST_COARSE = 1100;

/** How many panels one page holds at once (a batch of widths). */
const BATCH = 12;

/** The page the panels are measured in: each in a box of its width, one above the other. */
const PAGE = `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><meta name="viewport" content="width=device-width"><title>Panel sizes</title>
<style>body { margin: 0; font: 16px system-ui, sans-serif; } .box { margin: 0 0 40px; }</style>
<script type="module" src="../perspective-lab.js"></script></head>
<body></body>
</html>
`;

async function measure(
  page: Page,
  kind: string,
  batch: readonly number[],
): Promise<{ heights: number[]; headings: string[]; title: string }> {
  return page.evaluate(
    async ([panel, ws]) => {
      document.body.textContent = '';
      const els = ws.map((w) => {
        const box = document.createElement('div');
        box.className = 'box';
        // The part is the element's width less its 1 px border.
        box.style.width = `${w + 2}px`;
        const el = document.createElement('perspective-lab');
        el.setAttribute('panel', panel);
        box.append(el);
        document.body.append(box);
        return el as unknown as HTMLElement & { whenLoaded(): Promise<void> };
      });
      await Promise.all(els.map((el) => el.whenLoaded()));
      await document.fonts.ready;
      const frames = (n: number): Promise<void> =>
        new Promise((r) => {
          const step = (k: number): void => {
            if (k === 0) r();
            else requestAnimationFrame(() => step(k - 1));
          };
          step(n);
        });
      // Every part that lays itself out after a frame (forms chosen by width, letters placed).
      await frames(4);
      await new Promise((r) => setTimeout(r, 600));
      await frames(2);
      const root = els[0]!.shadowRoot!;
      // A heading's words, a formula in it by its MathML alone (not KaTeX's HTML of the same
      // glyphs, nor its TeX), without the invisible function-application signs.
      const text = (e: Element): string => {
        const copy = e.cloneNode(true) as Element;
        copy.querySelectorAll('.katex-html, annotation').forEach((x) => x.remove());
        return (copy.textContent ?? '')
          .replace(/[\u2061\u200b]/g, '')
          .replace(/\s+/g, ' ')
          .trim();
      };
      const parts = els.map((el) => el.shadowRoot!.querySelector('.part')!.getBoundingClientRect());
      const off = parts.findIndex((r, k) => Math.abs(r.width - ws[k]!) > 0.5);
      if (off >= 0)
        throw new Error(`a part is ${parts[off]!.width} px wide in a ${ws[off]} px box`);
      return {
        heights: parts.map((r) => Math.round(r.height)),
        title: text(root.querySelector('h2')!),
        headings: [...root.querySelectorAll('h3')].map(text),
      };
    },
    [kind, batch] as const,
  );
}

export async function main(): Promise<void> {
  if (!process.env.PLACEHOLDERS_SKIP_BUILD) {
    const r = spawnSync('npm', ['run', 'build', '--silent'], { stdio: 'inherit' });
    if (r.status !== 0) throw new Error('npm run build failed');
  }
  mkdirSync('dist/bench', { recursive: true });
  writeFileSync('dist/bench/sizes.html', PAGE);
  const { base, stop } = await startPreview();
  const browser = await launch();
  type Measured = { widths: number[]; heights: number[]; title: string; headings: string[] };
  const table: Record<string, Measured & { coarse?: { widths: number[]; heights: number[] } }> = {};
  try {
    // With a mouse, then on a touch screen (whose controls are taller: styles.css).
    for (const touch of [false, true]) {
      const context = await browser.newContext({
        viewport: { width: LAST + 40, height: 900 },
        deviceScaleFactor: 1,
        hasTouch: touch,
        isMobile: touch,
      });
      const page = await context.newPage();
      page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
      await page.goto(`${base}bench/sizes.html`);
      if (touch !== (await page.evaluate(() => matchMedia('(any-pointer: coarse)').matches)))
        throw new Error('the touch screen was not emulated');
      const all = widths().filter((w) => !touch || w <= LAST_COARSE);
      const heightsAt = async (kind: string, ws: readonly number[]): Promise<number[]> => {
        const out: number[] = [];
        for (let i = 0; i < ws.length; i += BATCH) {
          const got = await measure(page, kind, ws.slice(i, i + BATCH));
          out.push(...got.heights);
        }
        return out;
      };
      for (const kind of KINDS) {
        const outline = await measure(page, kind, [all[0]!]);
        const points = new Map<number, number>();
        (await heightsAt(kind, all)).forEach((h, k) => points.set(all[k]!, h));
        // Where the height jumps between two widths (a grid takes another column, a container
        // query switches), find the jump to the pixel, so that no width between is misjudged.
        for (let round = 0; round < 4; round++) {
          const sorted = [...points].sort((a, b) => a[0] - b[0]);
          const mids: number[] = [];
          for (let k = 0; k + 1 < sorted.length; k++) {
            const [w0, h0] = sorted[k]!;
            const [w1, h1] = sorted[k + 1]!;
            if (w1 - w0 > 1 && Math.abs(h1 - h0) > JUMP_PX) mids.push(Math.round((w0 + w1) / 2));
          }
          if (!mids.length) break;
          (await heightsAt(kind, mids)).forEach((h, k) => points.set(mids[k]!, h));
        }
        const sorted = [...points].sort((a, b) => a[0] - b[0]);
        const measured = { widths: sorted.map((p) => p[0]), heights: sorted.map((p) => p[1]) };
        if (touch) table[kind]!.coarse = measured;
        else table[kind] = { ...measured, title: outline.title, headings: outline.headings };
        console.log(
          `${kind}${touch ? ' (touch)' : ''}: ${sorted.length} widths, ${Math.min(...points.values())}–${Math.max(...points.values())} px`,
        );
      }
      await context.close();
    }
  } finally {
    await browser.close();
    stop();
  }
  writeTable(table);
  console.log('wrote src/panels/placeholderTable.ts');
}

/**
 * The fewest widths that give every measured height back within `TOLERANCE_PX` by linear
 * interpolation (the loader carries the table: each point costs the reader's first download).
 * Greedy: from each kept width, the farthest one whose straight line passes within the
 * tolerance of every point between.
 */
export function simplify(
  widths: readonly number[],
  heights: readonly number[],
): { widths: number[]; heights: number[] } {
  const keep = [0];
  let i = 0;
  while (i < widths.length - 1) {
    let j = i + 1;
    for (let k = i + 2; k < widths.length; k++) {
      const fits = widths.slice(i + 1, k).every((w, m) => {
        const f = (w - widths[i]!) / (widths[k]! - widths[i]!);
        const h = heights[i]! * (1 - f) + heights[k]! * f;
        return Math.abs(h - heights[i + 1 + m]!) <= TOLERANCE_PX;
      });
      if (!fits) break;
      j = k;
    }
    keep.push(j);
    i = j;
  }
  return { widths: keep.map((k) => widths[k]!), heights: keep.map((k) => heights[k]!) };
}

/** How far the table's interpolated height may be from a measured one, px. */
const TOLERANCE_PX = 3;

/** Writes src/panels/placeholderTable.ts from what was measured (each kind simplified). */
export function writeTable(
  table: Readonly<
    Record<
      string,
      {
        widths: readonly number[];
        heights: readonly number[];
        title: string;
        headings: readonly string[];
        coarse?: { widths: readonly number[]; heights: readonly number[] };
      }
    >
  >,
): void {
  const body = Object.entries(table)
    .map(([k, t]) => {
      const { widths, heights } = simplify(t.widths, t.heights);
      const coarse = t.coarse ? simplify(t.coarse.widths, t.coarse.heights) : null;
      const touch = coarse
        ? `\n    coarse: { widths: [${coarse.widths.join(', ')}], heights: [${coarse.heights.join(', ')}] },`
        : '';
      return `  ${k}: {\n    title: ${JSON.stringify(t.title)},\n    headings: ${JSON.stringify(t.headings)},\n    widths: [${widths.join(', ')}],\n    heights: [${heights.join(', ')}],${touch}\n  },`;
    })
    .join('\n');
  writeFileSync(
    'src/panels/placeholderTable.ts',
    `/**
 * Generated by \`npm run placeholders\` (scripts/placeholders.ts) from the built panels: do not
 * edit by hand. Each panel kind's title, its section headings, and its height in px at part
 * widths from ${FIRST} to ${LAST} px (measured every ${STEP} px, and to the pixel where the
 * height jumps; kept where linear interpolation between them would miss by more than
 * ${TOLERANCE_PX} px), in its first state with the default styling; \`coarse\`: the same on a
 * touch screen, whose controls are taller (part widths up to ${LAST_COARSE} px).
 */
import type { PanelOutline } from './placeholder';

export const PLACEHOLDERS: Readonly<Record<string, PanelOutline>> = {
${body}
};
`,
  );
  spawnSync(
    'node_modules/.bin/prettier',
    ['--write', '--log-level', 'warn', 'src/panels/placeholderTable.ts'],
    {
      stdio: 'inherit',
    },
  );
}

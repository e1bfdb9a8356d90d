/**
 * The reader's page (`npm run bench`, step `reader`): what a page that hosts the panels costs
 * the person reading it. Each page is loaded in a fresh context and read top to bottom at a
 * reader's pace (a screen at a time, a pause on each), while a PerformanceObserver added before
 * the page's first script collects layout shifts, long tasks and the largest contentful paint.
 *
 * These are absolute figures, good only for the machine that measured them (its CPU is printed
 * beside the table); the goals are issue 24's: CLS ≤ 0.05 on every page, the demo's blocked
 * time (TBT) ≤ 1,000 ms with no task over 250 ms, `index.html`'s ≤ 600 ms, the five-panel
 * article's ≤ 500 ms at phone width on a slow network, and at most 800 elements a panel on the
 * demo.
 */
import { writeFileSync } from 'node:fs';
import type { Browser, Page } from 'playwright-core';
import type { Metric } from './run';

/** A slow network (300 ms, 400 KB/s down), as CDP's Network.emulateNetworkConditions takes it. */
export const SLOW_NETWORK = {
  offline: false,
  latency: 300,
  downloadThroughput: 400 * 1024,
  uploadThroughput: 200 * 1024,
} as const;

const mean = (xs: readonly number[]): number =>
  xs.length ? xs.reduce((a, b) => a + b, 0) / xs.length : 0;

/** What one read of a page found. */
export interface Reading {
  /** Σ layout-shift values not caused by input. */
  readonly cls: number;
  /** Σ max(0, task − 50 ms) over the page's long tasks. */
  readonly tbt: number;
  readonly longestTask: number;
  /** The largest contentful paint, ms after navigation. */
  readonly lcp: number;
  /** Elements in each panel's shadow root, after the whole page was read. */
  readonly elements: readonly number[];
  /**
   * The most elements one panel's shadow root held on any screen of the read, and of them how
   * many were formulas' MathML and KaTeX's HTML (the rest: controls, figures, text).
   */
  readonly peak: { readonly elements: number; readonly mathml: number; readonly html: number };
  /**
   * The most elements a panel on any screen of the read, as issue 24 counted them: every
   * panel's shadow root together, over the number of panels.
   */
  readonly perPanel: number;
  /** The panels that loaded: each one's `whenLoaded` settled. */
  readonly panels: number;
}

const PARAGRAPH =
  'The reader has scrolled to here at a steady pace, reading as they go. What this page measures is whether the text under their eyes stays where it is while the figures around it load, and whether the page answers the wheel at once while they do.';

/**
 * The five-panel article of the reader rows: paragraphs of text with a panel between every few,
 * as an author's page would hold them.
 */
export function articlePage(script: string): string {
  const text = (n: number): string =>
    Array.from({ length: n }, () => `<p>${PARAGRAPH}</p>`).join('\n');
  const panels = ['rotation', 'gimbal', 'picture', 'camera', 'airy'];
  return `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>An article with five figures</title>
<style>body { margin: 0 auto; max-width: 720px; padding: 0 16px; font: 18px/1.6 Georgia, serif; }</style>
<script type="module" blocking="render" src="${script}"></script></head>
<body>
<h1>An article with five figures</h1>
${panels.map((p, i) => `${text(3)}\n<h2>Figure ${i + 1}</h2>\n<perspective-lab panel="${p}"${i === 0 ? ' preset="eq9"' : ''}></perspective-lab>`).join('\n')}
${text(3)}
</body>
</html>
`;
}

export function writeReaderPages(dir: string): void {
  writeFileSync(`${dir}/article.html`, articlePage('../perspective-lab.js'));
}

/**
 * Scrolls `page` to its end a screen at a time, as a reader does, pausing `pauseMs` on each
 * (programmatic scrolls: layout shifts meanwhile count as not caused by input). The page may
 * grow, or shrink if a panel misjudged its size, as it goes: its height is read at every step.
 */
export async function readToEnd(
  page: Page,
  pauseMs: number,
  onScreen: () => Promise<void> = async () => {},
): Promise<void> {
  for (let y = 0; ;) {
    const { bottom, step } = await page.evaluate(() => ({
      bottom: document.documentElement.scrollHeight - innerHeight,
      step: Math.round(innerHeight * 0.8),
    }));
    if (y >= bottom) break;
    y = Math.min(bottom, y + step);
    await page.evaluate((top) => window.scrollTo(0, top), y);
    await page.waitForTimeout(pauseMs);
    await onScreen();
  }
}

/**
 * Loads `url` at `width` × `height` and reads it to the end: scrolls a screen at a time, with
 * `pauseMs` on each screen (counting each panel's elements there), then waits for every panel
 * to have loaded and for `settleMs` more.
 */
export async function readPage(
  browser: Browser,
  url: string,
  {
    width,
    height,
    slow = false,
    mobile = false,
    pauseMs = 500,
    settleMs = 2000,
  }: {
    width: number;
    height: number;
    slow?: boolean;
    mobile?: boolean;
    pauseMs?: number;
    settleMs?: number;
  },
): Promise<Reading> {
  const context = await browser.newContext({
    viewport: { width, height },
    deviceScaleFactor: 1,
    isMobile: mobile,
    hasTouch: mobile,
  });
  try {
    const page = await context.newPage();
    page.on('pageerror', (e) => console.error(`  page error on ${url}: ${e.message}`));
    await page.addInitScript(() => {
      const seen = { cls: 0, tbt: 0, longest: 0, lcp: 0 };
      (window as unknown as { __reader: typeof seen }).__reader = seen;
      new PerformanceObserver((list) => {
        for (const e of list.getEntries() as (PerformanceEntry & {
          value: number;
          hadRecentInput: boolean;
        })[])
          if (!e.hadRecentInput) seen.cls += e.value;
      }).observe({ type: 'layout-shift', buffered: true });
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          seen.tbt += Math.max(0, e.duration - 50);
          seen.longest = Math.max(seen.longest, e.duration);
        }
      }).observe({ type: 'longtask', buffered: true });
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) seen.lcp = Math.max(seen.lcp, e.startTime);
      }).observe({ type: 'largest-contentful-paint', buffered: true });
    });
    if (slow) {
      const cdp = await context.newCDPSession(page);
      await cdp.send('Network.enable');
      await cdp.send('Network.emulateNetworkConditions', SLOW_NETWORK);
    }
    await page.goto(url, { waitUntil: 'load', timeout: 120_000 });
    await page.waitForTimeout(pauseMs);
    let peak = { elements: 0, mathml: 0, html: 0 };
    let perPanel = 0;
    await readToEnd(page, pauseMs, async () => {
      const counts = await page.evaluate(() =>
        [...document.querySelectorAll('perspective-lab')].map((el) => {
          const root = el.shadowRoot;
          return {
            elements: root?.querySelectorAll('*').length ?? 0,
            mathml: root?.querySelectorAll('.katex-mathml *').length ?? 0,
            html: root?.querySelectorAll('.katex-html *').length ?? 0,
          };
        }),
      );
      for (const c of counts) if (c.elements > peak.elements) peak = c;
      perPanel = Math.max(perPanel, mean(counts.map((c) => c.elements)));
    });
    const panels = await page.evaluate(() =>
      Promise.all(
        [...document.querySelectorAll('perspective-lab')].map((el) =>
          (el as unknown as { whenLoaded(): Promise<void> }).whenLoaded(),
        ),
      ).then((all) => all.length),
    );
    await page.waitForTimeout(settleMs);
    const seen = await page.evaluate(
      () =>
        (
          window as unknown as {
            __reader: { cls: number; tbt: number; longest: number; lcp: number };
          }
        ).__reader,
    );
    const elements = await page.evaluate(() =>
      [...document.querySelectorAll('perspective-lab')].map(
        (el) => el.shadowRoot?.querySelectorAll('*').length ?? 0,
      ),
    );
    return {
      cls: seen.cls,
      tbt: seen.tbt,
      longestTask: seen.longest,
      lcp: seen.lcp,
      elements,
      peak,
      perPanel: Math.max(perPanel, mean(elements)),
      panels,
    };
  } finally {
    await context.close();
  }
}

/** A row of the bench's table whose figure is absolute: no baseline, the goal on the value. */
const row = (name: string, value: number, unit: string, goal: number, note: string): Metric => ({
  name,
  value,
  unit,
  baseline: Number.NaN,
  ratio: value,
  goal,
  note,
});

/** The reader rows of the bench: `reader-cls`, `reader-tbt`, `reader-longest-task`, `elements-per-panel`. */
export async function readerRows(browser: Browser, base: string): Promise<Metric[]> {
  const demoWide = await readPage(browser, `${base}embed-demo.html`, { width: 1280, height: 800 });
  const demoPhone = await readPage(browser, `${base}embed-demo.html`, {
    width: 390,
    height: 844,
    mobile: true,
  });
  const articleWide = await readPage(browser, `${base}bench/article.html`, {
    width: 1280,
    height: 800,
    slow: true,
  });
  const articlePhone = await readPage(browser, `${base}bench/article.html`, {
    width: 375,
    height: 812,
    slow: true,
    mobile: true,
  });
  const lab = await readPage(browser, `${base}index.html`, { width: 1280, height: 800 });
  const max = (xs: readonly number[]): number => Math.max(0, ...xs);
  const ms = (x: number): string => `${Math.round(x)} ms`;
  const lcp = (r: Reading): string => `LCP ${(r.lcp / 1000).toFixed(2)} s`;
  return [
    row(
      'reader-cls-demo-1280',
      demoWide.cls,
      '',
      0.05,
      `embed-demo.html at 1280 × 800, read top to bottom (${demoWide.panels} panels; ${lcp(demoWide)})`,
    ),
    row(
      'reader-cls-demo-390',
      demoPhone.cls,
      '',
      0.05,
      `the same at 390 × 844, a phone (${lcp(demoPhone)})`,
    ),
    row(
      'reader-cls-article-1280',
      articleWide.cls,
      '',
      0.05,
      `a five-panel article on a slow network (300 ms, 400 KB/s) at 1280 × 800 (${lcp(articleWide)})`,
    ),
    row(
      'reader-cls-article-375',
      articlePhone.cls,
      '',
      0.05,
      `the same at 375 × 812 (${lcp(articlePhone)})`,
    ),
    row('reader-cls-lab-1280', lab.cls, '', 0.05, `index.html at 1280 × 800 (${lcp(lab)})`),
    row(
      'reader-tbt-demo',
      demoWide.tbt,
      'ms',
      1000,
      `embed-demo.html at 1280, load and a full read: Σ(task − 50 ms); at 390: ${ms(demoPhone.tbt)}`,
    ),
    row(
      'reader-longest-task-demo',
      max([demoWide.longestTask, demoPhone.longestTask]),
      'ms',
      250,
      `the longest task on the demo, at 1280 (${ms(demoWide.longestTask)}) and 390 (${ms(demoPhone.longestTask)})`,
    ),
    row('reader-tbt-lab', lab.tbt, 'ms', 600, `index.html at 1280, load and a full read`),
    row('reader-longest-task-lab', lab.longestTask, 'ms', 250, `index.html's longest task`),
    row(
      'reader-tbt-article-375',
      articlePhone.tbt,
      'ms',
      500,
      `the five-panel article at 375 on the slow network (at 1280: ${ms(articleWide.tbt)}; longest task ${ms(articlePhone.longestTask)})`,
    ),
    row(
      'elements-per-panel',
      demoWide.perPanel,
      '',
      800,
      `the demo's elements a panel (every panel's shadow root together, over its ${demoWide.panels} panels, as issue 24 counted), the most on any screen of the read. One panel alone held at most ${demoWide.peak.elements} while it was read (${demoWide.peak.mathml} of its formulas' MathML, ${demoWide.peak.html} of KaTeX's HTML, ${demoWide.peak.elements - demoWide.peak.mathml - demoWide.peak.html} else) and ${max(demoWide.elements)} once the page was read; the whole lab on index.html: ${max(lab.elements)}`,
    ),
  ];
}

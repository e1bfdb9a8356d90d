/**
 * Panels at home in someone else's page (issue 11): laid out from their own width, themed,
 * isolated from the host's text styles. Each panel is embedded, as an article would, in columns
 * of 320, 374, 720 and 1100 px on a wide window (so only a container query can tell the column
 * is narrow) and nothing may stick out of its box or be clipped inside it.
 */
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { baseUrl, shot, useBrowser } from './browser';
import { findOverflow } from './overflow';

let browser: Browser;
useBrowser((b) => (browser = b));

const PANELS: readonly (readonly [string, string])[] = [
  ['rotation', 'preset="eq9"'],
  ['rotation', 'mode="axis" angle="180" axis="1,1,0"'],
  ['gimbal', 'angles="45,90,18"'],
  ['compose', 'preset="app2"'],
  ['scene', 'preset="table1"'],
  ['picture', 'preset="table1"'],
  ['picture', 'preset="fig23" fov="200"'],
  ['picture', 'scene="wheels"'],
  ['airy', 'preset="table2"'],
];

/** An article page of the built embed, served at the app's origin (so its CSP-free). */
async function column(
  width: number,
  body: string,
  options: { scheme?: 'light' | 'dark'; head?: string; viewport?: number } = {},
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const context = await browser.newContext({
    viewport: { width: options.viewport ?? 1280, height: 900 },
    colorScheme: options.scheme ?? 'light',
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  const url = new URL(`layout-${width}.html`, baseUrl()).href;
  await page.route(url, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
${options.head ?? ''}
<script type="module" src="perspective-lab.js"></script>
<style>body{margin:0;padding:20px} .col{width:${width}px;margin:0 auto}
perspective-lab{margin:16px 0}</style></head>
<body><div class="col">${body}</div></body></html>`,
    }),
  );
  await page.goto(url);
  await settle(page);
  return { page, errors, close: () => context.close() };
}

/** Every panel loaded, typeset and laid out (all scrolled past once, so all have drawn). */
async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() =>
    [...document.querySelectorAll('perspective-lab')].every(
      (el) => el.shadowRoot?.querySelector('.panel') && !el.shadowRoot.querySelector('[aria-busy]'),
    ),
  );
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  for (let y = 0; y <= height; y += 700) {
    await page.evaluate((top) => window.scrollTo(0, top), y);
    await page.waitForTimeout(30);
  }
  await page.evaluate(async () => {
    await document.fonts.ready;
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  });
  await page.waitForTimeout(200);
}

const elements = (attrs = ''): string =>
  PANELS.map(
    ([panel, a]) => `<perspective-lab panel="${panel}" ${a} ${attrs}></perspective-lab>`,
  ).join('\n');

describe('panels in an article column', () => {
  for (const width of [320, 374, 720, 1100]) {
    it(`nothing sticks out of or is clipped inside any panel in a ${width} px column`, async () => {
      const { page, errors, close } = await column(width, elements());
      const found = await page.evaluate(findOverflow, 'perspective-lab');
      await page.screenshot({ path: shot(`column-${width}`), fullPage: true });
      expect(found, JSON.stringify(found, null, 1)).toEqual([]);
      // The panels fill their column exactly: a host's width is the panel's whole width.
      const widths = await page.evaluate(() =>
        [...document.querySelectorAll('perspective-lab')].map(
          (el) => el.getBoundingClientRect().width,
        ),
      );
      for (const w of widths) expect(w).toBeCloseTo(width, 0);
      expect(errors).toEqual([]);
      await close();
    });
  }
});

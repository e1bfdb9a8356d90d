/**
 * Browser helpers for the end-to-end tests: pages that fail a test on any error, screenshots,
 * readouts. Chromium itself is launched by scripts/chromium.ts.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { extname, join } from 'node:path';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { afterAll, afterEach, beforeAll, inject } from 'vitest';
import { launch } from '../../scripts/chromium';
import { waitForDraw } from './helpers';

export { CHROMIUM, FLAGS, launch } from '../../scripts/chromium';

export function baseUrl(): string {
  return inject('baseUrl');
}

/**
 * The page's uncaught exceptions and console errors, as they come (software WebGL's notes about
 * read-backs aside): a test expects none.
 */
export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error' && !/GPU stall|ReadPixels/.test(m.text()))
      errors.push(`console: ${m.text()}`);
  });
  return errors;
}

/** A page that fails the test on any uncaught exception or console error. */
export async function openPage(
  browser: Browser,
  path: string,
  viewport = { width: 1200, height: 900 },
  /** Load every part of the lab (false: only what is near the screen, as a reader's page does). */
  loadAll = true,
): Promise<{ page: Page; context: BrowserContext; errors: string[] }> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = collectErrors(page);
  await page.goto(new URL(path, baseUrl()).href);
  if (loadAll) await whenLoaded(page);
  return { page, context, errors };
}

/**
 * `openPage`, then waits until KaTeX's fonts are in and the page has settled (`waitForDraw`):
 * every view on the screen drawn, every formula typeset, as most tests want before they read.
 */
export async function openSettled(
  browser: Browser,
  path: string,
  viewport?: { width: number; height: number },
): Promise<{ page: Page; context: BrowserContext; errors: string[] }> {
  const o = await openPage(browser, path, viewport);
  await o.page.evaluate(() => document.fonts.ready.then(() => undefined));
  await waitForDraw(o.page);
  return o;
}

/**
 * Waits until the page's panels have loaded their code and drawn; in the lab, whose parts load
 * as they near the screen, every part (the tests read all of them).
 */
export async function whenLoaded(page: Page): Promise<void> {
  await page.evaluate(async () => {
    await customElements.whenDefined('perspective-lab');
    await Promise.all(
      [...document.querySelectorAll('perspective-lab')].map((el) =>
        (el as unknown as { whenLoaded(): Promise<void> }).whenLoaded(),
      ),
    );
  });
}

export const SHOTS = 'test-results/screenshots';
mkdirSync(SHOTS, { recursive: true });
export const shot = (name: string): string => join(SHOTS, `${name}.png`);

/**
 * The TeX source of a KaTeX readout inside the element's shadow root, once it is there and up to
 * date (readouts that change quickly wait a moment, marked data-pending, before they are
 * typeset). A list of labelled formulas reads as one line a row: `label: tex`.
 */
export async function readoutTex(page: Page, name: string): Promise<string> {
  await page.waitForFunction((n) => {
    const root = document.querySelector('perspective-lab')?.shadowRoot;
    const readout = root?.querySelector(`[data-readout="${n}"]`);
    return (
      !!readout &&
      !readout.matches('[data-pending]') &&
      !readout.querySelector('[data-pending]') &&
      (!!readout.querySelector('annotation') || !!readout.closest('section')?.textContent)
    );
  }, name);
  return page.evaluate((n) => {
    const readout = document
      .querySelector('perspective-lab')!
      .shadowRoot!.querySelector(`[data-readout="${n}"]`)!;
    const rows = [...readout.querySelectorAll(':scope > li')];
    if (!rows.length) return readout.querySelector('annotation')?.textContent ?? '';
    return rows
      .map(
        (li) =>
          `${li.querySelector('.formula-label')?.textContent ?? ''}: ${li.querySelector('annotation')?.textContent ?? ''}`,
      )
      .join('\n');
  }, name);
}

/** One Chromium for a test file: launched before its tests, closed after them. */
export function useBrowser(receive: (browser: Browser) => void, extraArgs: string[] = []): void {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await launch(extraArgs);
    receive(browser);
  });
  // Every context a test opened is closed after it, even one whose test failed before its own
  // close(): a context left open keeps its pages drawing beside the next test's.
  afterEach(async () => {
    await Promise.all(browser?.contexts().map((c) => c.close()) ?? []);
  });
  afterAll(async () => {
    await browser?.close();
  });
}

/**
 * Serves a folder of built files at `<origin>/<prefix>/` to this page (a scratch project's
 * output, say), with their content types; a missing file is a 404. Returns the folder's URL.
 */
export async function serveFolder(
  page: Page,
  prefix: string,
  folder: string,
  /** Any origin will do: the page's requests to it never leave the browser. */
  origin: string = baseUrl(),
): Promise<string> {
  const root = new URL(`${prefix}/`, origin).href;
  const types: Record<string, string> = {
    '.html': 'text/html',
    '.js': 'text/javascript',
    '.css': 'text/css',
    '.woff2': 'font/woff2',
  };
  await page.route(`${root}**`, (route) => {
    const path = new URL(route.request().url()).pathname.slice(prefix.length + 2);
    try {
      const body = readFileSync(join(folder, path || 'index.html'));
      return route.fulfill({
        body,
        contentType: types[extname(path)] ?? 'application/octet-stream',
      });
    } catch {
      return route.fulfill({ status: 404, body: '' });
    }
  });
  return root;
}

/** The font families the page has loaded (quotes removed), once its fonts are ready. */
export function loadedFonts(page: Page): Promise<string[]> {
  return page.evaluate(async () => {
    await document.fonts.ready;
    return [...document.fonts]
      .filter((f) => f.status === 'loaded')
      .map((f) => f.family.replace(/["']/g, ''));
  });
}

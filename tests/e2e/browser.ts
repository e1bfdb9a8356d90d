/**
 * Headless Debian Chromium through playwright-core, with the flags these machines need
 * (../shared/browser-testing.md). No browser is ever downloaded.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { chromium } from 'playwright-core';
import { afterAll, beforeAll, inject } from 'vitest';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
export const FLAGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export function baseUrl(): string {
  return inject('baseUrl');
}

export async function launch(extraArgs: string[] = []): Promise<Browser> {
  // Playwright gives every launch a fresh, empty profile of its own.
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [...FLAGS, ...extraArgs],
  });
}

/** A page that fails the test on any uncaught exception or console error. */
export async function openPage(
  browser: Browser,
  path: string,
  viewport = { width: 1200, height: 900 },
): Promise<{ page: Page; context: BrowserContext; errors: string[] }> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error' && !/GPU stall|ReadPixels/.test(m.text()))
      errors.push(`console: ${m.text()}`);
  });
  await page.goto(new URL(path, baseUrl()).href);
  return { page, context, errors };
}

export const SHOTS = 'test-results/screenshots';
mkdirSync(SHOTS, { recursive: true });
export const shot = (name: string): string => join(SHOTS, `${name}.png`);

/** The TeX source of a KaTeX readout inside the element's shadow root. */
export async function readoutTex(page: Page, name: string): Promise<string> {
  return page.evaluate((n) => {
    const el = document.querySelector('perspective-lab');
    const node = el?.shadowRoot?.querySelector(`[data-readout="${n}"] annotation`);
    return node?.textContent ?? '';
  }, name);
}

/** One Chromium for a test file: launched before its tests, closed after them. */
export function useBrowser(receive: (browser: Browser) => void, extraArgs: string[] = []): void {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await launch(extraArgs);
    receive(browser);
  });
  afterAll(async () => {
    await browser?.close();
  });
}

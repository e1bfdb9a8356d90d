/**
 * A host page of the built embed, as an article author would write it, served at the app's
 * origin under any path: `body` inside `<body>`, `head` inside `<head>` (its own styles), and a
 * script tag for perspective-lab.js written relative to the page's folder.
 */
import type { Browser, Page, Request } from 'playwright-core';
import { baseUrl, collectErrors } from './browser';
import { scrollThrough, settled } from './helpers';

export interface Article {
  readonly page: Page;
  readonly errors: string[];
  /** Every request the page made, in order. */
  readonly requests: Request[];
  close(): Promise<void>;
}

export async function article(
  browser: Browser,
  options: {
    body: string;
    head?: string;
    scheme?: 'light' | 'dark';
    viewport?: { width: number; height: number };
    /** Where the page lives, relative to the site's root (default `article.html`). */
    path?: string;
    /** Wait for every panel to load and settle (default true). */
    settle?: boolean;
    /** The loader's script tag with `blocking="render"`, as docs/embed-api.md advises. */
    renderBlocking?: boolean;
    /** A touch screen (a coarse pointer, as on a phone or a tablet). */
    touch?: boolean;
    /** Before the page loads (an observer's init script, a throttled network). */
    before?: (page: Page) => Promise<unknown>;
  },
): Promise<Article> {
  const context = await browser.newContext({
    viewport: options.viewport ?? { width: 1280, height: 900 },
    colorScheme: options.scheme ?? 'light',
    deviceScaleFactor: 1,
    hasTouch: options.touch ?? false,
    isMobile: options.touch ?? false,
  });
  const page = await context.newPage();
  const errors = collectErrors(page);
  const requests: Request[] = [];
  page.on('request', (r) => requests.push(r));
  const path = options.path ?? 'article.html';
  const depth = path.split('/').length - 1;
  const url = new URL(path, baseUrl()).href;
  await page.route(url, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>An article</title>
${options.head ?? ''}
<script type="module"${options.renderBlocking ? ' blocking="render"' : ''} src="${'../'.repeat(depth)}perspective-lab.js"></script>
</head><body>${options.body}</body></html>`,
    }),
  );
  await options.before?.(page);
  await page.goto(url);
  if (options.settle ?? true) await settle(page);
  return { page, errors, requests, close: () => context.close() };
}

/** Every panel loaded, typeset and laid out (all scrolled past once, so all have drawn). */
export async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() =>
    [...document.querySelectorAll('perspective-lab')].every(
      (el) => el.shadowRoot?.querySelector('.panel') && !el.shadowRoot.querySelector('[aria-busy]'),
    ),
  );
  await scrollThrough(page, 700, false); // left at the bottom, as the tests expect
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  await settled(page);
}

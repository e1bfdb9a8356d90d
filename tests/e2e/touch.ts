/**
 * Real touch input for the end-to-end tests: fingers through the browser's own input pipeline
 * (CDP `Input.dispatchTouchEvent`), so the page's scrolling, `touch-action` and pointer events
 * behave as on a phone. Coordinates are the viewport's CSS pixels.
 */
import type { Browser, BrowserContext, CDPSession, Locator, Page } from 'playwright-core';
import { expect } from 'vitest';
import { baseUrl, collectErrors } from './browser';

export type Point = readonly [number, number];

/** A phone: Pixel 7's viewport (412 × 915 CSS px), touch and a coarse pointer. */
export const PHONE = { width: 412, height: 915 } as const;

export interface Phone {
  readonly page: Page;
  readonly context: BrowserContext;
  readonly cdp: CDPSession;
  readonly errors: string[];
  close(): Promise<void>;
}

/** A page opened on a phone-sized touch screen. */
export async function openPhone(
  browser: Browser,
  path: string,
  viewport: { width: number; height: number } = PHONE,
): Promise<Phone> {
  const context = await browser.newContext({
    viewport,
    deviceScaleFactor: 1,
    hasTouch: true,
    isMobile: true,
  });
  const page = await context.newPage();
  const errors = collectErrors(page);
  await page.goto(new URL(path, baseUrl()).href);
  const cdp = await context.newCDPSession(page);
  return { page, context, cdp, errors, close: () => context.close() };
}

type TouchType = 'touchStart' | 'touchMove' | 'touchEnd' | 'touchCancel';

/**
 * Runs `use` on a page opened on a phone (`viewport` as `openPhone`), then checks that the page
 * threw nothing and logged no error, and closes it.
 */
export async function onPhone(
  browser: Browser,
  path: string,
  use: (phone: Phone) => Promise<void>,
  viewport?: { width: number; height: number },
): Promise<void> {
  const phone = await openPhone(browser, path, viewport);
  try {
    await use(phone);
    expect(phone.errors).toEqual([]);
  } finally {
    await phone.close();
  }
}

const touch = (cdp: CDPSession, type: TouchType, points: readonly Point[]): Promise<unknown> =>
  cdp.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: points.map(([x, y], id) => ({ x, y, id, radiusX: 4, radiusY: 4, force: 1 })),
  });

const between = (a: Point, b: Point, t: number): Point => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
];

/** The next animation frame of the page: a touch screen reports a finger's moves once a frame. */
const frame = (page: Page): Promise<unknown> =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(r)));

/**
 * One finger from `from` to `to` in `steps` moves, a frame apart, then lifted: a swipe or a
 * drag, as the page decides.
 */
export async function swipe(phone: Phone, from: Point, to: Point, steps = 12): Promise<void> {
  await touch(phone.cdp, 'touchStart', [from]);
  for (let i = 1; i <= steps; i++) {
    await touch(phone.cdp, 'touchMove', [between(from, to, i / steps)]);
    await frame(phone.page);
  }
  await touch(phone.cdp, 'touchEnd', []);
  // The page's scroll and the panel's last update settle.
  await phone.page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
}

/** Two fingers about `centre`, from `d0` apart to `d1` apart (sideways): a pinch. */
export async function pinch(
  phone: Phone,
  centre: Point,
  d0: number,
  d1: number,
  steps = 10,
): Promise<void> {
  const at = (d: number): Point[] => [
    [centre[0] - d / 2, centre[1]],
    [centre[0] + d / 2, centre[1]],
  ];
  // One finger lands, then the second, as a hand does.
  await touch(phone.cdp, 'touchStart', [at(d0)[0]!]);
  await touch(phone.cdp, 'touchStart', at(d0));
  for (let i = 1; i <= steps; i++) {
    await touch(phone.cdp, 'touchMove', at(d0 + ((d1 - d0) * i) / steps));
    await frame(phone.page);
  }
  await touch(phone.cdp, 'touchEnd', []);
  await phone.page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
}

/** A tap: down and up in place. */
export async function tap(phone: Phone, at: Point): Promise<void> {
  await touch(phone.cdp, 'touchStart', [at]);
  await touch(phone.cdp, 'touchEnd', []);
}

/** The centre of an element in viewport coordinates, after scrolling it to the screen's middle. */
export async function onScreen(locator: Locator): Promise<Point> {
  await locator.evaluate((el) => el.scrollIntoView({ block: 'center' }));
  const box = (await locator.boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}

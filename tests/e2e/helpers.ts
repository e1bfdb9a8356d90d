import type { Frame, Locator, Page } from 'playwright-core';
import { PNG } from 'pngjs';
import type { LabState } from '../../src/state';

/** The state of the first <perspective-lab> on the page (or the one matching `selector`). */
export async function labState(page: Page, selector = 'perspective-lab'): Promise<LabState> {
  return page.evaluate(
    (sel) => (document.querySelector(sel) as unknown as { state: LabState }).state,
    selector,
  );
}

export async function setLabState(
  page: Page,
  partial: Record<string, unknown>,
  selector = 'perspective-lab',
): Promise<void> {
  await page.evaluate(
    ([sel, p]) =>
      (document.querySelector(sel as string) as unknown as { setState(x: unknown): void }).setState(
        p,
      ),
    [selector, partial] as const,
  );
}

/**
 * Waits until nothing on the page is due (`el.whenSettled()`: no draw asked for, no readout or
 * field waiting for its beat, no formula waiting to be typeset or measured, no spoken summary
 * waiting while focus is in a panel), two frames in a row. Fails if the page is still busy after
 * `timeout` ms, rather than going on as though it had settled.
 */
export async function settled(page: Page | Frame, timeout = 20_000): Promise<void> {
  const quiet = await page.evaluate(async (ms) => {
    await customElements.whenDefined('perspective-lab');
    const el = document.querySelector('perspective-lab') as unknown as {
      whenSettled(): Promise<void>;
    };
    const busy = (): boolean =>
      (
        customElements.get('perspective-lab') as unknown as { debug(): { working: boolean } }
      ).debug().working;
    const end = performance.now() + ms;
    // whenSettled gives up after a few seconds; a busy machine may need longer.
    do await el.whenSettled();
    while (busy() && performance.now() < end);
    return !busy();
  }, timeout);
  if (!quiet) throw new Error(`the page was still busy after ${timeout} ms`);
}

/**
 * Waits until every 3-D view on the screen has drawn at least once (its canvas marked
 * `data-drawn` by view3d.ts), and then until the page has settled (`settled`): a change just
 * made has been drawn too.
 */
export async function waitForDraw(page: Page): Promise<void> {
  await page.waitForFunction(
    () =>
      [...document.querySelectorAll('perspective-lab')]
        .flatMap((el) => [
          ...(el.shadowRoot?.querySelectorAll<HTMLCanvasElement>('.view3d canvas:not(.copy)') ??
            []),
        ])
        .every((c) => {
          const r = c.getBoundingClientRect();
          const shown = r.width > 0 && r.height > 0 && r.bottom > 0 && r.top < innerHeight;
          return !shown || c.dataset.drawn !== undefined;
        }),
    undefined,
    { timeout: 20_000 },
  );
  await settled(page);
}

/** The centre of an element in page coordinates. */
export async function centre(locator: Locator): Promise<[number, number]> {
  const box = (await locator.boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}

/** A mouse drag in small steps, as a person would. */
export async function drag(
  page: Page,
  from: [number, number],
  to: [number, number],
  steps = 12,
): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps });
  await page.mouse.up();
}

/** A PNG of an element, as bytes, for "did the picture change" checks. */
export async function pixels(locator: Locator): Promise<Buffer> {
  return locator.screenshot();
}

/** Fraction of bytes that differ between two equal-sized PNG screenshots (0 when identical). */
export function differs(a: Buffer, b: Buffer): boolean {
  return a.length !== b.length || !a.equals(b);
}

/**
 * An init script (page.addInitScript) that keeps every WebGL context the page creates in
 * `window.__gl`, before any of the page's scripts run: to count them, or to lose and restore one.
 */
export const keepWebglContexts = (): void => {
  const w = window as unknown as { __gl: WebGLRenderingContext[] };
  w.__gl = [];
  const original = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (
    this: HTMLCanvasElement,
    type: string,
    ...rest: unknown[]
  ) {
    const ctx = (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    if (ctx && /webgl/.test(type) && !w.__gl.includes(ctx as WebGLRenderingContext))
      w.__gl.push(ctx as WebGLRenderingContext);
    return ctx;
  } as typeof original;
};

/**
 * How many WebGL contexts the page has made (with `keepWebglContexts`) are live: not lost, by
 * the browser or by the page's giving them back.
 */
export async function liveWebglContexts(page: Page): Promise<number> {
  return page.evaluate(
    () =>
      (window as unknown as { __gl: WebGLRenderingContext[] }).__gl.filter(
        (g) => !g.isContextLost(),
      ).length,
  );
}

/** A PNG screenshot's pixels: RGBA, row by row. */
export function decodePng(png: Buffer): { width: number; height: number; data: Uint8Array } {
  const { width, height, data } = PNG.sync.read(png);
  return { width, height, data };
}

/**
 * Counts of an element's screenshot's pixels: `ink` (anything darker than the views' pale
 * backgrounds), strongly `red` only and `cyan` only (an anaglyph's two eyes).
 */
export async function pixelCounts(
  target: Locator,
): Promise<{ ink: number; red: number; cyan: number }> {
  const { data: d } = decodePng(await target.screenshot());
  const counts = { ink: 0, red: 0, cyan: 0 };
  for (let i = 0; i < d.length; i += 4) {
    const [r, g, b] = [d[i]!, d[i + 1]!, d[i + 2]!];
    if (Math.min(r, g, b) < 180) counts.ink++;
    if (r > 170 && g < 90 && b < 90) counts.red++;
    if (r < 90 && g > 150 && b > 150) counts.cyan++;
  }
  return counts;
}

/** The colour [r, g, b] of the page's pixel at (x, y), from a screenshot of that pixel alone. */
export async function colourAt(
  page: Page,
  x: number,
  y: number,
): Promise<[number, number, number]> {
  const { data } = decodePng(
    await page.screenshot({ clip: { x: Math.floor(x), y: Math.floor(y), width: 1, height: 1 } }),
  );
  return [data[0]!, data[1]!, data[2]!];
}

/**
 * How two screenshots of the same size differ: the number of pixels with any channel more than
 * `tolerance` apart (antialiased edges over a gradient may differ by a level or two between
 * pages), and the largest difference.
 */
export function imageDifference(
  a: Buffer,
  b: Buffer,
  tolerance = 0,
): { pixels: number; max: number } {
  const [x, y] = [decodePng(a), decodePng(b)];
  if (x.width !== y.width || x.height !== y.height) return { pixels: Infinity, max: 255 };
  let pixels = 0;
  let max = 0;
  for (let i = 0; i < x.data.length; i += 4) {
    let d = 0;
    for (let k = 0; k < 4; k++) d = Math.max(d, Math.abs(x.data[i + k]! - y.data[i + k]!));
    if (d > tolerance) pixels++;
    max = Math.max(max, d);
  }
  return { pixels, max };
}

/**
 * Waits until the page has not scrolled or zoomed for three frames in a row: a swipe's fling, a
 * smooth scroll into view or a pinch has come to rest (there is no event for "did not scroll").
 */
export async function scrollStill(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        const at = (): string =>
          `${scrollX},${scrollY},${visualViewport?.scale ?? 1},${visualViewport?.offsetTop ?? 0}`;
        let last = at();
        let still = 0;
        const look = (): void => {
          const now = at();
          still = now === last ? still + 1 : 0;
          last = now;
          if (still >= 3) resolve();
          else requestAnimationFrame(look);
        };
        requestAnimationFrame(look);
      }),
  );
}

/**
 * Scrolls the page from top to bottom a `step` at a time, two frames at each place (the
 * observers' reports for it delivered, what nears the screen starting to load), then back to
 * the top, or left at the bottom (`back` false).
 */
export async function scrollThrough(page: Page, step = 600, back = true): Promise<void> {
  await page.evaluate(
    async ([by, toTop]) => {
      const frames = (): Promise<unknown> =>
        new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      for (let y = 0; y <= document.documentElement.scrollHeight; y += by) {
        window.scrollTo(0, y);
        await frames();
      }
      if (toTop) window.scrollTo(0, 0);
    },
    [step, back] as const,
  );
}

/**
 * The touch rows of the bench (issue 25): a finger dragging on a phone whose CPU is four times
 * slower than this machine's (CDP `Emulation.setCPUThrottlingRate`), through the browser's own
 * touch pipeline (`Input.dispatchTouchEvent`). Each row is the median time from a pointer move
 * to the end of the frame that shows it, over a sideways drag of 40 moves a frame apart: the
 * gimbal's first ring, the airy panel's h plot, and the t.
 */
import type { Browser, CDPSession, Page } from 'playwright-core';
import type { Metric } from './run';

const PHONE = { width: 412, height: 915 };
const THROTTLE = 4;
const MOVES = 40;
/** The first moves, while the panel warms up (its first readouts), are not counted. */
const WARM = 8;

const median = (xs: readonly number[]): number => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)]! : Number.NaN;
};

type Where = (page: Page) => Promise<[number, number]>;

async function touchDrag(
  browser: Browser,
  url: string,
  where: Where,
): Promise<{ median: number; moves: number }> {
  const context = await browser.newContext({
    viewport: PHONE,
    deviceScaleFactor: 1,
    hasTouch: true,
    isMobile: true,
  });
  const page = await context.newPage();
  await page.goto(url);
  await page.evaluate(async () => {
    await customElements.whenDefined('perspective-lab');
    await Promise.all(
      [...document.querySelectorAll('perspective-lab')].map((el) =>
        (el as unknown as { whenLoaded(): Promise<void> }).whenLoaded(),
      ),
    );
  });
  const [x, y] = await where(page);
  await page.waitForTimeout(500);
  const cdp: CDPSession = await context.newCDPSession(page);
  await page.evaluate(() => {
    const w = window as unknown as { __lat: number[] };
    w.__lat = [];
    window.addEventListener(
      'pointermove',
      (e) => {
        if (e.pointerType !== 'touch') return;
        const t0 = performance.now();
        // The frame that handles the move, then the end of that frame (a task after it).
        requestAnimationFrame(() => {
          const channel = new MessageChannel();
          channel.port1.onmessage = () => w.__lat.push(performance.now() - t0);
          channel.port2.postMessage(0);
        });
      },
      { capture: true },
    );
  });
  const state = (): Promise<string> =>
    page.evaluate(() =>
      JSON.stringify(
        (document.querySelector('perspective-lab') as unknown as { state: unknown }).state,
      ),
    );
  const before = await state();
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: THROTTLE });
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', at?: [number, number]) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: at ? [{ x: at[0], y: at[1], id: 0, radiusX: 4, radiusY: 4, force: 1 }] : [],
    });
  await touch('touchStart', [x, y]);
  for (let i = 1; i <= MOVES; i++) {
    await touch('touchMove', [x + 3 * i, y + 2 * Math.sin(i / 4)]);
    await page.waitForTimeout(16);
  }
  await touch('touchEnd');
  await page.waitForTimeout(400);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
  const lat = await page.evaluate(() => (window as unknown as { __lat: number[] }).__lat);
  // A drag that changed nothing measured nothing.
  if ((await state()) === before) lat.length = 0;
  await context.close();
  return { median: median(lat.slice(WARM)), moves: lat.length };
}

/** A point of an element inside the first panel, in viewport px, after scrolling it to the top. */
const inPanel =
  (
    selector: string,
    at: (box: { x: number; y: number; width: number; height: number }) => [number, number],
  ): Where =>
  async (page) => {
    const target = page.locator('perspective-lab').locator(selector).first();
    await target.evaluate((el) => el.scrollIntoView({ block: 'start' }));
    return at((await target.boundingBox())!);
  };

const row = (name: string, value: number, note: string): Metric => ({
  name,
  value,
  unit: 'ms',
  baseline: Number.NaN,
  ratio: value,
  goal: 50,
  note,
});

export async function touchRows(browser: Browser, base: string): Promise<Metric[]> {
  // The gimbal's outer ring: a point of the canvas where it is the nearest thing (its anchors).
  const ring: Where = async (page) => {
    const canvas = page.locator('perspective-lab').locator('.view3d canvas:not(.copy)').first();
    await canvas.evaluate((el) => el.scrollIntoView({ block: 'start' }));
    await canvas.evaluate((c) => ((c as HTMLCanvasElement).dataset.wantAnchors = ''));
    await page.evaluate(() => {
      const el = document.querySelector('perspective-lab') as unknown as {
        state: { angles: number[] };
        setState(p: unknown): void;
      };
      const a = el.state.angles;
      el.setState({ angles: [a[0]! + 0.5, a[1], a[2]] });
      el.setState({ angles: a });
    });
    await page.waitForFunction(() =>
      document
        .querySelector('perspective-lab')!
        .shadowRoot!.querySelector('.view3d canvas:not(.copy)')!
        .getAttribute('data-ring-anchors'),
    );
    const anchors = JSON.parse((await canvas.getAttribute('data-ring-anchors'))!) as Record<
      string,
      [number, number] | null
    >;
    const box = (await canvas.boundingBox())!;
    const a = anchors['0'] ?? anchors['1'] ?? [box.width / 2, box.height / 2];
    return [box.x + a[0], box.y + a[1]];
  };
  const gimbal = await touchDrag(browser, `${base}index.html?panel=gimbal`, ring);
  const airy = await touchDrag(
    browser,
    `${base}index.html?panel=airy`,
    inPanel('svg[aria-label^="The perturbation"]', (b) => [
      b.x + b.width * 0.3,
      b.y + b.height * 0.3,
    ]),
  );
  const t = await touchDrag(
    browser,
    `${base}index.html?panel=rotation&preset=eq9`,
    inPanel('.view3d canvas:not(.copy)', (b) => [b.x + b.width * 0.45, b.y + b.height * 0.5]),
  );
  const note = (what: string, r: { moves: number }): string =>
    `${what} by a finger on a ${PHONE.width} × ${PHONE.height} phone, CPU throttled ${THROTTLE}×: from a touch move to the end of the frame that shows it, median of ${r.moves - WARM} moves`;
  return [
    row('touch-gimbal-ring', gimbal.median, note('turning the gimbal’s outer ring', gimbal)),
    row('touch-airy-plot', airy.median, note('shaping h on the airy plot', airy)),
    row('touch-turn-t', t.median, note('turning the t', t)),
  ];
}

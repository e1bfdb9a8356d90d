/**
 * Trying to break it (issue 7, robustness): seeded fuzzing of every state key through setState,
 * attributes and the URL; markup and script payloads; WebGL switched off. Nothing may throw into
 * the page, every panel keeps a valid state, and what was wrong is said.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Browser, Page } from 'playwright-core';
import { STATE_KEYS } from '../../src/state';
import type { LabState } from '../../src/state';
import { rotationError } from '../state/support';
import { baseUrl, whenLoaded, openPage, useBrowser } from './browser';
import {
  imageDifference,
  keepWebglContexts,
  labState,
  liveWebglContexts,
  settled,
} from './helpers';

let browser: Browser;
useBrowser((b) => (browser = b));

/** Values that have broken software before. */
const BAD = [
  'NaN',
  'Infinity',
  '-Infinity',
  '',
  ' ',
  'ten',
  '1e308',
  '-0',
  '1e999',
  '1,',
  ',',
  '1,2,',
  '1,,3',
  '0x10',
  '1.2.3',
  '٣',
  '1e-400',
  'x'.repeat(5000),
  '0,0,0',
  '0,0,0,0',
  '  45 , 30 ',
  '360,360,360,360,360',
];
const PAYLOADS = [
  '<img src=x onerror="window.__pwned=1">',
  '"><script>window.__pwned=2</script>',
  'javascript:window.__pwned=3',
  '{{constructor.constructor("window.__pwned=4")()}}',
  '</style><style>*{display:none}</style>',
];

function valid(s: LabState): void {
  expect(rotationError(s)).toBeLessThan(1e-6);
  for (const k of STATE_KEYS) {
    const v = s[k] as unknown;
    for (const x of Array.isArray(v) ? v : [v])
      if (typeof x === 'number') expect(Number.isFinite(x), `${k}`).toBe(true);
  }
  expect(s.d).toBeGreaterThan(0);
}

async function open(
  path: string,
  loadAll = true,
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const { page, context, errors } = await openPage(browser, path, undefined, loadAll);
  await page.waitForFunction(
    () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.panel'),
  );
  return { page, errors, close: () => context.close() };
}

describe('a seeded fuzzer', () => {
  it('setState with bad values throws a RangeError naming the key and changes nothing', async () => {
    const { page, errors, close } = await open('index.html?preset=table1');
    const cases = fc.sample(
      fc.tuple(fc.constantFrom(...STATE_KEYS, 'preset'), fc.constantFrom(...BAD, ...PAYLOADS)),
      { numRuns: 150, seed: 20261213 },
    );
    for (const [key, value] of cases) {
      const result = await page.evaluate(
        ([k, v]) => {
          const el = document.querySelector('perspective-lab') as unknown as {
            state: unknown;
            setState(x: unknown): void;
          };
          const before = JSON.stringify(el.state);
          try {
            el.setState({ [k]: v });
            return { threw: null, same: JSON.stringify(el.state) === before };
          } catch (e) {
            return {
              threw: `${(e as Error).name}: ${(e as Error).message}`,
              same: JSON.stringify(el.state) === before,
            };
          }
        },
        [key, value] as const,
      );
      if (result.threw) {
        expect(result.threw, `${key}=${value.slice(0, 30)}`).toMatch(
          new RegExp(`^RangeError: (${key}|"${key}")`),
        );
        expect(result.same).toBe(true);
      }
      valid(await labState(page));
    }
    expect(
      await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned),
    ).toBeUndefined();
    expect(errors).toEqual([]);
    await close();
  });

  it('bad attributes never throw into the page; the panel says what was wrong', async () => {
    const { page, errors, close } = await open('index.html?panel=picture');
    const cases = fc.sample(
      fc.tuple(
        fc.constantFrom(...STATE_KEYS, 'preset', 'aspect', 'panel'),
        fc.constantFrom(...BAD, ...PAYLOADS),
      ),
      { numRuns: 120, seed: 7 },
    );
    for (const [key, value] of cases) {
      await page.evaluate(
        ([k, v]) => document.querySelector('perspective-lab')!.setAttribute(k, v),
        [key, value] as const,
      );
      valid(await labState(page));
    }
    const status = await page.evaluate(
      () =>
        document.querySelector('perspective-lab')!.shadowRoot!.querySelector('.status')
          ?.textContent ?? '',
    );
    expect(status.length).toBeGreaterThan(0);
    expect(
      await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned),
    ).toBeUndefined();
    expect(errors).toEqual([]);
    await close();
  });

  it('an attribute’s refusal keeps its own place on the status line: a later click does not erase it', async () => {
    const { page, errors, close } = await open('index.html?panel=rotation');
    const el = page.locator('perspective-lab');
    const status = () => el.locator('.status').textContent();
    await page.evaluate(() =>
      document.querySelector('perspective-lab')!.setAttribute('order', 'XYZW'),
    );
    await expect.poll(status).toMatch(/^order: expected one of/);
    // A valid change from the panel's own controls (which clears the panel's message) leaves
    // the attribute's refusal where it is.
    await el.locator('select[data-field="frame"]').first().selectOption('intrinsic');
    expect((await labState(page)).frame).toBe('intrinsic');
    expect(await status()).toMatch(/^order: expected one of/);
    // The attribute made good: the line is clear.
    await page.evaluate(() =>
      document.querySelector('perspective-lab')!.setAttribute('order', 'XYZ'),
    );
    await expect.poll(status).toBe('');
    expect(errors).toEqual([]);
    await close();
  });

  // Each sampled case is a page load of its own, with its own time budget: a reader's page
  // (the parts near the screen), not the whole lab.
  const cases = fc.sample(
    fc.tuple(fc.constantFrom(...STATE_KEYS), fc.constantFrom(...BAD.slice(0, 17), ...PAYLOADS)),
    { numRuns: 12, seed: 99 },
  );
  cases.forEach(([key, value], n) => {
    it(`bad URL value ${n + 1}/12 (${key}): the page loads, the state is valid, the payloads are text`, async () => {
      const { page, errors, close } = await open(
        `index.html?${key}=${encodeURIComponent(value)}&preset=${encodeURIComponent(value)}`,
        false,
      );
      valid(await labState(page));
      expect(
        await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned),
      ).toBeUndefined();
      expect(await page.evaluate(() => document.querySelectorAll('img').length)).toBe(0);
      expect(errors, `${key}=${value.slice(0, 30)}`).toEqual([]);
      await close();
    });
  });
});

describe('WebGL unavailable', () => {
  it('the vector picture, every number and formula still work; the 3-D views say why they are blank', async () => {
    const noGl = await browser
      .browserType()
      .launch({
        executablePath: browser.browserType().executablePath() || '/usr/bin/chromium',
        args: [
          '--no-sandbox',
          '--disable-gpu',
          '--disable-webgl',
          '--disable-webgl2',
          '--disable-background-networking',
        ],
      })
      .catch(() => null);
    const b = noGl ?? browser;
    const context = await b.newContext({ viewport: { width: 1100, height: 900 } });
    const page = await context.newPage();
    await page.addInitScript(() => {
      const original = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (
        this: HTMLCanvasElement,
        type: string,
        ...rest: unknown[]
      ) {
        if (/webgl/.test(type)) return null;
        return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
      } as typeof original;
    });
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(new URL('index.html?preset=table1', baseUrl()).href);
    await whenLoaded(page);
    const lab = page.locator('perspective-lab');
    await lab.locator('.rotation-panel .rotation-view canvas').scrollIntoViewIfNeeded();
    await expect
      .poll(() => lab.locator('.rotation-panel .rotation-view .view-message').textContent())
      .toMatch(/WebGL could not start/);
    expect(await lab.locator('[data-readout="matrix"] .katex').count()).toBe(1);
    expect(await lab.locator('.picture-svg .scene-lines path').count()).toBeGreaterThan(10);
    expect(await lab.locator('[data-readout="solid-note"]').textContent()).toMatch(/need WebGL/);
    expect(errors).toEqual([]);
    await context.close();
    await noGl?.close();
  });
});

describe('exact singular cases through the UI', () => {
  it('gimbal lock, 180° turns, θ → 0 and 180° in Airy, a point at the eye, lines parallel to the picture: no NaN or Infinity on screen', async () => {
    const { page, errors, close } = await open('index.html?preset=table1');
    const cases: Record<string, unknown>[] = [
      { order: 'ZYX', angles: [30, 90, 20] },
      { order: 'ZXZ', frame: 'intrinsic', angles: [30, 0, 20] },
      { axis: [1, 1, 0], angle: 180 },
      { quat: [0, 0, 0, 1] },
      { axis: [0, 0, 1], angle: 0 },
      { projection: 'airy', fov: 359, balance: 179.5 },
      { projection: 'airy', fov: 0.001 },
      { eye: [1, -1, 4], projection: 'linear' }, // the eye on a corner of Table 1
      { eye: [1.866, -1, 4.5], projection: 'airy' },
      { pitch: 90, eye: [0, 0, 0], projection: 'linear' }, // the verticals parallel to the picture
      { thetaMax: 179.9, balance: 0, perturb: [1, 50] },
      { thetaMax: 0.0001 },
      { scene: 'wheels', wheel: [0, 0, 0.3, 0, 90] }, // the wheel around the eye
      { scene: 't', d: 0.0001 },
    ];
    for (const c of cases) {
      await page.evaluate(
        (x) =>
          (
            document.querySelector('perspective-lab') as unknown as { setState(s: unknown): void }
          ).setState(x),
        c,
      );
      await settled(page);
      valid(await labState(page));
      const text = await page.evaluate(() => {
        const root = document.querySelector('perspective-lab')!.shadowRoot!;
        const visible = [...root.querySelectorAll('*')]
          .filter((e) => e.children.length === 0)
          .map((e) => e.textContent ?? '');
        const inputs = [...root.querySelectorAll('input')].map((i) => i.value);
        const numbers = [...root.querySelectorAll('svg [cx], svg [d]')].map(
          (e) => `${e.getAttribute('cx') ?? ''}${e.getAttribute('d') ?? ''}`,
        );
        return [...visible, ...inputs, ...numbers].join(' ');
      });
      expect(text, JSON.stringify(c)).not.toMatch(/NaN|Infinity/);
    }
    expect(errors).toEqual([]);
    await close();
  });
});

describe('WebGL context lost and restored', () => {
  /**
   * WEBGL_lose_context, taken while the context is alive (a lost context hands out none): of a
   * view's own context (its canvas on the page), or of the shared renderer's (off the page).
   * Resolves once the canvas's `webglcontextlost` or `webglcontextrestored` event has reached
   * the page's own listeners (registered before this one, so run before it).
   */
  const loseContext = (
    page: Page,
    how: 'loseContext' | 'restoreContext',
    whose: 'view' | 'shared' = 'view',
  ) =>
    page.evaluate(
      ([h, which]) => {
        const w = window as unknown as {
          __gl: WebGLRenderingContext[];
          __lose?: { gl: WebGLRenderingContext; ext: WEBGL_lose_context };
        };
        if (!w.__lose) {
          const gl = w.__gl.find(
            (g) =>
              !g.isContextLost() &&
              (g.canvas as HTMLCanvasElement).isConnected === (which === 'view'),
          )!;
          w.__lose = { gl, ext: gl.getExtension('WEBGL_lose_context')! };
        }
        const { gl, ext } = w.__lose;
        const event = h === 'loseContext' ? 'webglcontextlost' : 'webglcontextrestored';
        const arrived = new Promise<void>((resolve) =>
          gl.canvas.addEventListener(event, () => resolve(), { once: true }),
        );
        ext[h]();
        return arrived;
      },
      [how, whose] as const,
    );

  it('the views pause with a message, the state is kept and changes still apply, and drawing resumes', async () => {
    const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    const page = await context.newPage();
    await page.addInitScript(keepWebglContexts);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(new URL('index.html?panel=rotation&preset=eq9', baseUrl()).href);
    const canvas = page.locator('perspective-lab .rotation-view canvas');
    const message = page.locator('perspective-lab .rotation-view .view-message');
    // The panel's code loads, then the view starts WebGL as it draws.
    await expect.poll(() => liveWebglContexts(page), { timeout: 15_000 }).toBe(1);
    // Views at rest are drawn once more at twice the resolution (software rendering, no MSAA).
    const fine = (p: Page) =>
      p.locator('perspective-lab .rotation-view canvas[data-detail="fine"]').waitFor();
    await fine(page);
    const before = await canvas.screenshot();

    await loseContext(page, 'loseContext');
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(p: unknown): void }
      ).setState({ angles: '10,20,30' }),
    );
    await settled(page);
    await expect.poll(() => message.textContent()).toMatch(/paused: the graphics context was lost/);
    // The last picture stays; the numbers follow the new state.
    const s = await labState(page);
    expect(s.angles).toEqual([10, 20, 30]);
    expect(rotationError(s)).toBeLessThan(1e-9);

    await loseContext(page, 'restoreContext');
    await expect.poll(() => message.textContent(), { timeout: 5000 }).toBe('');
    // A new picture first (drawn at once, then finely a moment later).
    await expect
      .poll(async () => (await canvas.screenshot()).equals(before), { timeout: 5000 })
      .toBe(false);
    await fine(page);
    const after = await canvas.screenshot();
    expect(after.equals(before)).toBe(false);

    // What it draws after the restore is what a fresh page draws for the same state.
    await expect.poll(() => new URL(page.url()).searchParams.get('angles')).toBe('10,20,30');
    const fresh = await context.newPage();
    await fresh.goto(page.url());
    await fine(fresh);
    const expected = await fresh.locator('perspective-lab .rotation-view canvas').screenshot();
    // The same picture: only the rounded corners' few antialiased pixels over the box's
    // gradient may differ, by a level or two.
    const difference = imageDifference(after, expected, 3);
    expect(difference.pixels).toBe(0);
    expect(difference.max).toBeLessThanOrEqual(3);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('the solid pictures capture their cube map again after a restore', async () => {
    const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    const page = await context.newPage();
    await page.addInitScript(keepWebglContexts);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const address = new URL('index.html?panel=picture&preset=table1&fov=150', baseUrl()).href;
    const shoot = async (p: Page): Promise<Buffer> => {
      const solid = p.locator('perspective-lab canvas[data-solid="airy"]');
      await solid.scrollIntoViewIfNeeded();
      await settled(p);
      return solid.screenshot();
    };
    // What a fresh page draws, turned 5° to the left.
    const reference = await context.newPage();
    await reference.goto(`${address}&yaw=5`);
    const expected = await shoot(reference);

    await page.goto(address);
    const before = await shoot(page);
    await loseContext(page, 'loseContext', 'shared');
    await loseContext(page, 'restoreContext', 'shared');
    await settled(page);
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(p: unknown): void }
      ).setState({ yaw: 5 }),
    );
    // Drawn again after the restore, from a cube map captured again: the fresh page's picture.
    const after = await shoot(page);
    expect(after.equals(before)).toBe(false);
    expect(after.equals(expected)).toBe(true);
    expect(errors).toEqual([]);
    await context.close();
  });
});

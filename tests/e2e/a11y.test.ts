/**
 * Everyone can use it (issue 12): no WCAG 2.1 A/AA violations found by axe-core inside the real
 * shadow roots, on every page; a visible focus ring on a focused 3-D view; views that take keys
 * are applications with their keys described, the others pictures; every draggable thing moves
 * from the keyboard alone; one live summary per panel, spoken once the state is still; the
 * tour's keys leave a focused button or view alone; forced colours keep what is selected
 * visible; sliders say their unit; errors are tied to their fields.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { baseUrl, openPage, useBrowser, whenLoaded } from './browser';
import { labState, settled } from './helpers';

let browser: Browser;
useBrowser((b) => (browser = b));

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** axe-core's WCAG 2.1 A and AA rules over the page, shadow roots included: the violations. */
async function axeViolations(page: Page): Promise<string[]> {
  await page.evaluate(AXE);
  return page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run: (...a: unknown[]) => Promise<unknown> } }).axe;
    const result = (await axe.run(document, {
      runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] },
    })) as {
      violations: { id: string; nodes: { target: unknown[] }[] }[];
      passes: { id: string; nodes: unknown[] }[];
    };
    // axe must have looked inside the panels: the colour-contrast rule saw their text.
    const contrast = result.passes.find((p) => p.id === 'color-contrast')?.nodes.length ?? 0;
    if (contrast < 20) return [`axe saw only ${contrast} text nodes: not inside the shadow roots?`];
    return result.violations.flatMap((v) =>
      v.nodes.slice(0, 5).map((n) => `${v.id}: ${JSON.stringify(n.target)}`),
    );
  });
}

/** Records which live regions (aria-live, status, alert) change, in the page and its shadow roots. */
async function watchLiveRegions(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { __live: Map<Element, number> };
    w.__live = new Map();
    const regions: Element[] = [];
    const collect = (root: Document | ShadowRoot): void => {
      regions.push(...root.querySelectorAll('[aria-live], [role="status"], [role="alert"]'));
      for (const el of root.querySelectorAll('*')) if (el.shadowRoot) collect(el.shadowRoot);
    };
    collect(document);
    for (const r of regions) {
      if (r.getAttribute('aria-live') === 'off') continue;
      new MutationObserver(() => w.__live.set(r, (w.__live.get(r) ?? 0) + 1)).observe(r, {
        childList: true,
        subtree: true,
        characterData: true,
      });
    }
  });
}
const changedRegions = (page: Page) =>
  page.evaluate(() =>
    [...(window as unknown as { __live: Map<Element, number> }).__live.entries()].map(
      ([el, n]) => ({ text: el.textContent ?? '', n, cls: el.className }),
    ),
  );
const inLab = (page: Page, selector: string) => page.locator('perspective-lab').locator(selector);

describe('axe-core finds no WCAG 2.1 A/AA violations', () => {
  const pages = [
    'index.html',
    ...[
      'rotation',
      'gimbal',
      'compose',
      'q8',
      'scene',
      'picture',
      'camera',
      'airy',
      'projective',
    ].map((p) => `index.html?panel=${p}`),
    'index.html?panel=projective&figure=riemann',
    'index.html?panel=projective&figure=desargues&eye=0,0,2.5&pitch=-35',
    'index.html?panel=camera&yaw=25&pitch=-15&lines=x:0,0,1,0.1;x:0,1,1,0.9;z:0,0,-1,0.1',
    'embed-demo.html',
  ];
  // Each page loaded once, in light, then turned dark as a reader's system would turn it (the
  // panels follow prefers-color-scheme live), and looked over again.
  for (const path of pages)
    it(`on ${path} (light, then dark)`, async () => {
      const context = await browser.newContext({
        viewport: { width: 1200, height: 900 },
        colorScheme: 'light',
      });
      const page = await context.newPage();
      await page.goto(new URL(path, baseUrl()).href);
      await page.evaluate(async () => {
        await customElements.whenDefined('perspective-lab');
        await Promise.all(
          [...document.querySelectorAll('perspective-lab')].map((el) =>
            (el as unknown as { whenLoaded(): Promise<void> }).whenLoaded(),
          ),
        );
      });
      expect(await axeViolations(page), 'light').toEqual([]);
      await page.emulateMedia({ colorScheme: 'dark' });
      await page.evaluate(
        () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
      );
      expect(await page.evaluate(() => matchMedia('(prefers-color-scheme: dark)').matches)).toBe(
        true,
      );
      expect(await axeViolations(page), 'dark').toEqual([]);
      await context.close();
    });
});

describe('3-D views for the keyboard and screen readers', () => {
  it('a focused view shows its focus ring', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html?panel=rotation');
    const view = inLab(page, '.rotation-panel .view3d').first();
    const ring = () =>
      view.evaluate((el) => {
        const cs = getComputedStyle(el);
        return `${cs.outlineStyle} ${cs.outlineWidth}`;
      });
    expect(await ring()).not.toMatch(/solid/);
    const box = (await view.boundingBox())!;
    const clip = { x: box.x - 6, y: box.y - 6, width: box.width + 12, height: box.height + 12 };
    const before = await page.screenshot({ clip });
    // From the keyboard: the control before the view, then Tab.
    await inLab(page, '[data-field="digits"]').focus();
    await page.keyboard.press('Tab');
    expect(
      await page.evaluate(
        () => document.querySelector('perspective-lab')!.shadowRoot!.activeElement?.tagName,
      ),
    ).toBe('CANVAS');
    expect(await ring()).toBe('solid 3px');
    const after = await page.screenshot({ clip });
    expect(after.equals(before)).toBe(false);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('views with keys are applications with their keys described; the others are pictures, not tab stops', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html');
    const read = () =>
      page.evaluate(() => {
        const root = document.querySelector('perspective-lab')!.shadowRoot!;
        return [...root.querySelectorAll('.view3d canvas')].map((c) => ({
          panel: c.closest('.panel')?.className ?? '',
          role: c.getAttribute('role'),
          name: c.getAttribute('aria-label'),
          tab: (c as HTMLCanvasElement).tabIndex,
          described: (c.getAttribute('aria-describedby') ?? '')
            .split(' ')
            .map((id) => root.getElementById(id)?.textContent ?? '')
            .join(' | '),
        }));
      });
    // A view says what it shows once it has been still for a moment (on a busy machine, a
    // while after the page has loaded).
    await expect
      .poll(async () => (await read()).find((v) => v.panel.includes('rotation-panel'))?.described)
      .toMatch(/the t is turned [\d.]+ degrees about/);
    const views = await read();
    const apps = views.filter((v) => v.role === 'application');
    const pictures = views.filter((v) => v.role === 'img');
    expect(apps.length + pictures.length).toBe(views.length);
    for (const panel of [
      'rotation-panel',
      'gimbal-panel',
      'compose-panel',
      'q8-panel',
      'scene-panel',
    ])
      expect(
        apps.some((v) => v.panel.includes(panel)),
        `${panel} has a view that takes keys`,
      ).toBe(true);
    for (const v of apps) {
      expect(v.tab, v.name!).toBe(0);
      expect(v.described, v.name!).toMatch(/key/i);
      expect(v.name!.length).toBeGreaterThan(10);
    }
    // The interpolation race and the figure tiles take no keys: no tab stop.
    expect(pictures.length).toBeGreaterThanOrEqual(2);
    for (const v of pictures) expect(v.tab, v.name!).toBe(-1);
    // Each view says what it now shows.
    const rotation = apps.find((v) => v.panel.includes('rotation-panel'))!;
    expect(rotation.described).toMatch(/the t is turned [\d.]+ degrees about/);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('moves every draggable thing from the keyboard alone, and says so in words', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html');
    const press = async (selector: string, ...keys: string[]) => {
      await inLab(page, selector).first().focus();
      for (const k of keys) await page.keyboard.press(k);
    };
    // The t.
    const q0 = (await labState(page)).quat;
    await press('.rotation-panel .rotation-view canvas', 'ArrowRight');
    const s1 = await labState(page);
    expect(s1.quat).not.toEqual(q0);
    // Its axis handle: the axis turns, the angle stays.
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
      ).setState({
        axis: [0, 0, 1],
        angle: 40,
      }),
    );
    await press('.rotation-panel .rotation-view canvas', 'Alt+ArrowRight');
    const s2 = await labState(page);
    expect(s2.angle).toBeCloseTo(40, 9);
    expect(s2.axis[2]).toBeLessThan(0.999);
    expect(Math.hypot(...s2.axis)).toBeCloseTo(1, 9);
    // Each gimbal ring.
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
      ).setState({
        order: 'ZYX',
        frame: 'extrinsic',
        angles: [45, 30, 18],
      }),
    );
    await press('.gimbal-panel .view3d canvas', '1', '2', '3', 'Shift+3');
    expect((await labState(page)).angles).toEqual([50, 35, 18]);
    await expect
      .poll(() => inLab(page, '.gimbal-panel .live-summary').textContent(), { timeout: 3000 })
      .toMatch(/^Ring 3, about x, 18 degrees\. Lock measure/);
    await press('.gimbal-panel .view3d canvas', '2');
    await expect
      .poll(() => inLab(page, '.gimbal-panel .live-summary').textContent(), { timeout: 3000 })
      .toMatch(/^Ring 2, about y, 40 degrees\./);
    // P and Q on the compose sphere.
    const { p, q } = await labState(page);
    await press('.compose-panel .view3d canvas', 'ArrowDown', 'Alt+ArrowRight');
    const s3 = await labState(page);
    expect(s3.p).toEqual([p[0] + 5, p[1], p[2]]);
    expect(s3.q).toEqual([q[0], q[1] + 5, q[2]]);
    await expect
      .poll(() => inLab(page, '.compose-panel .live-summary').textContent(), { timeout: 3000 })
      .toMatch(/^Q at polar [\d.]+ degrees, azimuth [\d.]+ degrees/);
    // The eye, the aim and the pane.
    const v0 = await labState(page);
    await press('.scene-panel .view3d canvas', 'w', 'ArrowRight', ']');
    const v1 = await labState(page);
    expect(v1.eye).not.toEqual(v0.eye);
    expect(v1.yaw).toBe(v0.yaw + 5);
    expect(v1.d).toBeCloseTo(v0.d + 0.1, 9);
    await expect
      .poll(() => inLab(page, '.scene-panel .live-summary').textContent(), { timeout: 3000 })
      .toMatch(
        /^The eye at .*, turned 5 degrees right, looking level, the picture plane at 1\.1\.$/,
      );
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('live regions', () => {
  it('one arrow key on the t changes at most two live regions, once, in words', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html');
    await watchLiveRegions(page);
    await inLab(page, '.rotation-panel .rotation-view canvas').focus();
    await page.keyboard.press('ArrowRight');
    await settled(page); // the panel's summary is spoken after half a second of quiet
    const changed = await changedRegions(page);
    expect(changed.length).toBeGreaterThanOrEqual(1);
    expect(changed.length).toBeLessThanOrEqual(2);
    const summary = changed.find((c) => String(c.cls).includes('live-summary'))!;
    expect(summary.text).toMatch(/^The t is turned [\d.]+ degrees about -?[\d.]+/);
    expect(summary.text).not.toMatch(/∘|\\circ|°/);
    expect(summary.n).toBe(1);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('ten quick slider steps are spoken once; pointer moves over the picture say nothing', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html');
    await watchLiveRegions(page);
    await inLab(page, '.rotation-panel [data-slider="angles-0"]').focus();
    for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
    await settled(page);
    const after = await changedRegions(page);
    expect(after.reduce((n, c) => n + c.n, 0)).toBeLessThanOrEqual(2);
    // The slider says its value with its unit.
    expect(
      await inLab(page, '.rotation-panel [data-slider="angles-0"]').getAttribute('aria-valuetext'),
    ).toMatch(/^-?[\d.]+ degrees$/);
    await watchLiveRegions(page);
    const svg = inLab(page, '.picture-panel .picture-svg').first();
    await svg.scrollIntoViewIfNeeded();
    const box = (await svg.boundingBox())!;
    for (let i = 0; i < 20; i++)
      await page.mouse.move(box.x + (box.width * (i + 1)) / 22, box.y + box.height / 2);
    await settled(page);
    expect(await changedRegions(page)).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('shortcuts', () => {
  it('the tour’s keys leave a focused button or view alone; Space presses the button; P can be turned off', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html#tour=W6');
    const step = () => page.locator('#tour').getAttribute('data-step');
    expect(await step()).toBe('W6');
    // A focused panel button: → does nothing to the tour, Space presses the button.
    const axisButton = inLab(page, '.rotation-panel [data-field="mode:axis"]');
    await axisButton.focus();
    await page.keyboard.press('ArrowRight');
    expect(await step()).toBe('W6');
    await page.keyboard.press(' ');
    expect((await labState(page)).mode).toBe('axis');
    expect(await step()).toBe('W6');
    // A focused view: → turns the t, the tour stays, and P does not present.
    const q = (await labState(page)).quat;
    await inLab(page, '.rotation-panel .rotation-view canvas').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('p');
    expect((await labState(page)).quat).not.toEqual(q);
    expect(await step()).toBe('W6');
    expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(false);
    // On the page itself the keys are the tour's; the P key can be turned off.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('ArrowRight');
    expect(await step()).toBe('W7');
    await page.locator('#tour [data-tour="letters"]').uncheck();
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('p');
    expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(false);
    // The tour card stays in view at every step.
    for (let i = 0; i < 3; i++) {
      await page.locator('#tour [data-tour="next"]').click();
      const box = (await page.locator('#tour').boundingBox())!;
      expect(box.y + box.height).toBeLessThanOrEqual(900 + 1);
      expect(box.y).toBeGreaterThanOrEqual(0);
    }
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('forced colours, errors and headings', () => {
  it('keeps the selected button, the active fieldset and the lock meter visible in forced colours', async () => {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await context.newPage();
    await page.emulateMedia({ forcedColors: 'active' });
    await page.goto(new URL('index.html?panel=rotation', baseUrl()).href);
    await whenLoaded(page);
    const styles = await page.evaluate(() => {
      const root = document.querySelector('perspective-lab')!.shadowRoot!;
      const cs = (sel: string) => getComputedStyle(root.querySelector(sel)!);
      return {
        pressed: cs('[data-field="mode:euler"]').backgroundColor,
        other: cs('[data-field="mode:axis"]').backgroundColor,
        editing: cs('fieldset.rep.editing').borderTopWidth,
        idle: cs('fieldset.rep:not(.editing)').borderTopWidth,
      };
    });
    expect(styles.pressed).not.toBe(styles.other);
    expect(styles.editing).toBe('3px');
    expect(styles.idle).not.toBe('3px');
    await page.goto(new URL('index.html?panel=gimbal&angles=45,60,18', baseUrl()).href);
    await whenLoaded(page);
    const meter = await page.evaluate(() => {
      const root = document.querySelector('perspective-lab')!.shadowRoot!;
      const fill = getComputedStyle(root.querySelector('.meter-fill')!);
      const track = getComputedStyle(root.querySelector('.meter-track')!);
      return { fill: fill.backgroundColor, track: track.backgroundColor, width: fill.width };
    });
    expect(meter.fill).not.toBe(meter.track);
    expect(meter.fill).not.toBe('rgba(0, 0, 0, 0)');
    expect(parseFloat(meter.width)).toBeGreaterThan(0);
    await context.close();
  });

  it('ties an error to its field, and gives a single panel an h1 and tables captions', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html?panel=rotation');
    const field = inLab(page, '[data-field="angles-0"]');
    await field.fill('forty');
    expect(await field.getAttribute('aria-invalid')).toBe('true');
    const described = await field.evaluate((el) => {
      const root = el.getRootNode() as ShadowRoot;
      return root.getElementById(el.getAttribute('aria-describedby')!)?.textContent ?? '';
    });
    expect(described).toMatch(/expected a number/);
    expect(await page.locator('h1').textContent()).toBe('Perspective Lab: the rotation panel');
    expect(await page.title()).toBe('Perspective Lab: the rotation panel');
    await context.close();
    expect(errors).toEqual([]);
    const airy = await openPage(browser, 'index.html?panel=airy');
    expect(await inLab(airy.page, 'table.table2 caption').textContent()).toMatch(/^Table 2/);
    await airy.context.close();
  });

  it('with reduced motion, the gimbal still jumps to lock and the race still ends', async () => {
    const context = await browser.newContext({
      viewport: { width: 1200, height: 900 },
      reducedMotion: 'reduce',
    });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(new URL('index.html?panel=gimbal', baseUrl()).href);
    await whenLoaded(page);
    await inLab(page, '[data-action="lock-pose"]').click();
    await expect.poll(async () => (await labState(page)).angles[1], { timeout: 3000 }).toBe(90);
    expect(errors).toEqual([]);
    await context.close();
  });
});

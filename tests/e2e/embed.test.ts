/**
 * Embedding (issue 6) on dist/embed-demo.html: a mock article with a dozen panels of every kind,
 * two linked groups, aggressive host styles and a strict Content-Security-Policy.
 */
import { describe, expect, it } from 'vitest';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { article } from './article';
import { baseUrl, shot, useBrowser } from './browser';
import {
  colourAt,
  keepWebglContexts,
  liveWebglContexts,
  pixelCounts,
  scrollStill,
  scrollThrough,
  settled,
  waitForDraw,
} from './helpers';
import { findOverflow } from './overflow';
import { findLowContrast } from './contrast';

let browser: Browser;
useBrowser((b) => (browser = b));

async function demo(
  viewport = { width: 1100, height: 900 },
  colorScheme: 'light' | 'dark' = 'light',
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const context = await browser.newContext({ viewport, colorScheme });
  const page = await context.newPage();
  await page.addInitScript(keepWebglContexts);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error' && !/GPU stall|ReadPixels/.test(m.text()))
      errors.push(`console: ${m.text()}`);
  });
  await page.goto(new URL('embed-demo.html', baseUrl()).href);
  await page.waitForFunction(() =>
    [...document.querySelectorAll('perspective-lab')].every((el) =>
      el.shadowRoot?.querySelector('.panel'),
    ),
  );
  return { page, errors, close: () => context.close() };
}

const debug = (page: Page) =>
  page.evaluate(() =>
    (
      customElements.get('perspective-lab') as unknown as {
        debug(): Record<string, number> & { software: boolean };
      }
    ).debug(),
  );

describe('the embed demo page', () => {
  it('renders every panel under a strict CSP, with at most 8 WebGL contexts of the views’ own', async () => {
    const { page, errors, close } = await demo();
    const panels = await page.evaluate(() =>
      [...document.querySelectorAll('perspective-lab')].map((el) => ({
        id: el.id,
        kind: el.getAttribute('panel'),
        status: el.shadowRoot!.querySelector('.status')?.textContent ?? '',
        height: el.getBoundingClientRect().height,
      })),
    );
    expect(panels.length).toBeGreaterThanOrEqual(12);
    expect(new Set(panels.map((p) => p.kind))).toEqual(
      new Set(['rotation', 'gimbal', 'compose', 'q8', 'scene', 'picture', 'camera', 'airy']),
    );
    for (const p of panels) {
      expect(p.status, p.id).toBe('');
      expect(p.height, p.id).toBeGreaterThan(200);
    }
    await scrollThrough(page);
    // Each view on or near the screen draws through a context of its own, never more than 8 at
    // once (the solid pictures' shared renderer besides); here, on a software rasteriser,
    // without multisampling.
    const counts = await debug(page);
    expect(counts.maxOwnContexts).toBeGreaterThan(1);
    expect(counts.maxOwnContexts).toBeLessThanOrEqual(8);
    expect(counts.contexts).toBeLessThanOrEqual(9);
    expect(counts.software).toBe(true);
    // KaTeX typeset inside shadow roots, with its fonts registered at document level.
    const fonts = await page.evaluate(async () => {
      await document.fonts.ready;
      return [...document.fonts].filter((f) => f.family.includes('KaTeX') && f.status === 'loaded')
        .length;
    });
    expect(fonts).toBeGreaterThan(0);
    expect(errors, 'no CSP violations or errors').toEqual([]);
    await page.screenshot({ path: shot('embed-demo'), fullPage: true });
    await close();
  });

  it('linked groups stay linked and the others stay separate', async () => {
    const { page, close } = await demo();
    const state = (id: string) =>
      page.evaluate(
        (i) => (document.getElementById(i) as unknown as { state: Record<string, unknown> }).state,
        id,
      );
    await page.evaluate(() =>
      (document.getElementById('r1') as unknown as { setState(x: unknown): void }).setState({
        angles: [10, 20, 30],
      }),
    );
    expect((await state('g1')).angles).toEqual([10, 20, 30]);
    expect((await state('r2')).angles).not.toEqual([10, 20, 30]);
    await page.evaluate(() =>
      (document.getElementById('p1') as unknown as { setState(x: unknown): void }).setState({
        yaw: 12,
      }),
    );
    expect((await state('s1')).yaw).toBe(12);
    expect((await state('p2')).yaw).toBe(0);
    expect((await state('r1')).yaw).toBe(0);
    // statechange bubbles out of the shadow root to the host page.
    const detail = await page.evaluate(
      () =>
        new Promise((resolve) => {
          document.addEventListener(
            'statechange',
            (e) => resolve((e as CustomEvent).detail.pitch),
            { once: true },
          );
          (document.getElementById('s1') as unknown as { setState(x: unknown): void }).setState({
            pitch: 7,
          });
        }),
    );
    expect(detail).toBe(7);
    // A host that keeps its own copy hears the initial state once, its attributes applied.
    const initial = await page.evaluate(
      () =>
        new Promise<unknown[]>((resolve) => {
          const heard: unknown[] = [];
          const el = document.createElement('perspective-lab');
          el.setAttribute('panel', 'q8');
          el.setAttribute('element', '-k');
          el.addEventListener('statechange', (e) => heard.push((e as CustomEvent).detail.element));
          document.body.append(el);
          // Loaded, drawn and typeset: a second statechange would have come by then.
          void (el as unknown as { whenSettled(): Promise<void> })
            .whenSettled()
            .then(() => resolve(heard));
        }),
    );
    expect(initial).toEqual(['-k']);
    await close();
  });

  it('the host’s styles reach neither into the panels nor get changed by them', async () => {
    const { page, close } = await demo();
    const inside = await page.evaluate(() => {
      const b = document.getElementById('r1')!.shadowRoot!.querySelector('button')!;
      const cs = getComputedStyle(b);
      return { border: cs.borderStyle, size: cs.fontSize };
    });
    expect(inside.border).not.toBe('dotted');
    expect(inside.size).not.toBe('30px');
    const outside = await page.evaluate(() => ({
      p: getComputedStyle(document.querySelector('article p')!).textAlign,
      body: getComputedStyle(document.body).fontFamily,
      sheets: document.styleSheets.length,
      adopted: document.adoptedStyleSheets.map((s) =>
        [...s.cssRules].every((r) => r.constructor.name === 'CSSFontFaceRule'),
      ),
    }));
    expect(outside.p).toBe('justify');
    expect(outside.body).toMatch(/Georgia/);
    expect(outside.sheets).toBe(1); // only the host's own stylesheet
    expect(outside.adopted).toEqual([true]); // we add font faces at document level, nothing else
    await close();
  });

  it('the wheel scrolls the page; Ctrl + wheel zooms the view', async () => {
    const { page, close } = await demo();
    const canvas = page.locator('#r1').locator('.rotation-view canvas');
    await canvas.scrollIntoViewIfNeeded();
    const box = (await canvas.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    const y0 = await page.evaluate(() => window.scrollY);
    await page.mouse.wheel(0, 300);
    await scrollStill(page);
    const y1 = await page.evaluate(() => window.scrollY);
    expect(y1).toBeGreaterThan(y0);
    const b2 = (await canvas.boundingBox())!;
    await page.mouse.move(b2.x + b2.width / 2, b2.y + b2.height / 2);
    const before = await canvas.screenshot();
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -200);
    await page.keyboard.up('Control');
    await scrollStill(page);
    await settled(page);
    expect(await page.evaluate(() => window.scrollY)).toBe(y1);
    expect((await canvas.screenshot()).equals(before)).toBe(false);
    await close();
  });

  it('adding and removing panels a hundred times leaves nothing behind', async () => {
    const { page, errors, close } = await demo();
    await scrollThrough(page);
    const start = await debug(page);
    await page.evaluate(async () => {
      const kinds = ['rotation', 'gimbal', 'compose', 'q8', 'scene', 'picture', 'camera', 'airy'];
      const host = document.querySelector('article')!;
      for (let i = 0; i < 100; i++) {
        const el = document.createElement('perspective-lab');
        el.setAttribute('panel', kinds[i % kinds.length]!);
        if (i % 2) el.setAttribute('group', 'churn');
        host.prepend(el);
        await new Promise((r) => requestAnimationFrame(() => r(null)));
        el.remove();
      }
    });
    const end = await debug(page);
    // The same views, panels, groups and contexts (what was drawn last, what was typeset and
    // warmed, and whether anything is still due, aside).
    const kept = ({
      lastDraw: _,
      maxOwnContexts: __,
      typeset: ___,
      working: ____,
      pipelineSteps: _____,
      ...rest
    }: typeof end) => rest;
    expect(kept(end)).toEqual(kept(start));
    expect(end.maxOwnContexts).toBeLessThanOrEqual(8);
    // Every context given back is lost on purpose: no more are live than the views hold.
    // (A context given back is lost a moment later: on a busy machine, after a frame or two.)
    await expect.poll(() => liveWebglContexts(page), { timeout: 10_000 }).toBe(end.contexts);
    expect(errors).toEqual([]);
    await close();
  });
});

describe('the layouts authors use', () => {
  // A wide window in light, then turned dark as the reader's system turns it (the panels follow
  // prefers-color-scheme live); a phone in light.
  for (const [name, viewport, schemes] of [
    ['a wide window, light then dark', { width: 1100, height: 900 }, ['light', 'dark']],
    ['a phone', { width: 390, height: 844 }, ['light']],
  ] as const) {
    it(`720 px column, sidebar, grid and dark section: nothing cut off (${name})`, async () => {
      const { page, errors, close } = await demo(viewport, schemes[0]);
      await scrollThrough(page);
      await page.evaluate(() => document.fonts.ready.then(() => undefined));
      await settled(page);
      const column = await page.evaluate(
        () => document.querySelector('article')!.getBoundingClientRect().width,
      );
      if (viewport.width > 800) expect(column).toBe(720 + 32);
      for (const scheme of schemes) {
        if (scheme === 'dark') {
          await page.emulateMedia({ colorScheme: 'dark' });
          await page.evaluate(
            () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
          );
        }
        const found = await page.evaluate(findOverflow, 'perspective-lab');
        expect(
          found,
          `${scheme}: ${found.map((f) => `${f.host} ${f.what} by ${f.by}px`).join('\n')}`,
        ).toEqual([]);
        const low = await page.evaluate(findLowContrast, {
          selector: 'perspective-lab',
          minimum: 4.5,
        });
        expect(low, `${scheme}: ${JSON.stringify(low.slice(0, 5))}`).toEqual([]);
        if (scheme === 'dark')
          await page.screenshot({ path: shot('embed-demo-dark'), fullPage: false });
      }
      expect(errors).toEqual([]);
      await close();
    });
  }
});

describe('sizes and touch', () => {
  it('panels size to their container, and the aspect attribute shapes the views', async () => {
    const { page, close } = await demo();
    const ratio = await page.evaluate(() => {
      const c = document
        .getElementById('s1')!
        .shadowRoot!.querySelector('.view3d canvas')!
        .getBoundingClientRect();
      return c.width / c.height;
    });
    expect(ratio).toBeCloseTo(16 / 9, 1);
    const widths = await page.evaluate(() =>
      ['r2', 'r3'].map((id) => document.getElementById(id)!.getBoundingClientRect().width),
    );
    const article = await page.evaluate(
      () => document.querySelector('article')!.getBoundingClientRect().width,
    );
    for (const w of widths) expect(w).toBeLessThan(article / 2 + 10); // two to a row in the grid
    await page.evaluate(() => document.getElementById('s1')!.setAttribute('aspect', 'banana'));
    expect(
      await page.evaluate(
        () => document.getElementById('s1')!.shadowRoot!.querySelector('.status')!.textContent,
      ),
    ).toMatch(/aspect: expected a ratio/);
    await close();
  });

  it('works by touch on a tablet: taps do what hovers and clicks do', async () => {
    const context = await browser.newContext({
      viewport: { width: 820, height: 1180 },
      hasTouch: true,
      isMobile: true,
    });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(new URL('index.html?panel=picture&preset=table1', baseUrl()).href);
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('table.table1'),
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('table.table1 tr[data-corner="blue-4"]').tap();
    expect(
      await lab.locator('.picture-svg circle[data-corner="blue-4"]').getAttribute('class'),
    ).toContain('hot');
    await lab.locator('[data-field="projection:airy"]').tap();
    expect(
      await page.evaluate(
        () =>
          (
            document.querySelector('perspective-lab') as unknown as {
              state: { projection: string };
            }
          ).state.projection,
      ),
    ).toBe('airy');
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    await page.screenshot({ path: shot('tablet-picture') });
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('other ways in', () => {
  it('an iframe of index.html?panel=… posts its height and state to the parent', async () => {
    const context = await browser.newContext({ viewport: { width: 1000, height: 800 } });
    const page = await context.newPage();
    await page.goto(new URL('embed-demo.html', baseUrl()).href);
    const messages = await page.evaluate(
      (src) =>
        new Promise<{ type: string }[]>((resolve) => {
          const got: { type: string }[] = [];
          window.addEventListener('message', (e) => {
            if (typeof e.data?.type === 'string' && e.data.type.startsWith('perspective-lab:'))
              got.push(e.data);
            if (
              got.some((m) => m.type === 'perspective-lab:height') &&
              got.some((m) => m.type === 'perspective-lab:state')
            )
              resolve(got);
          });
          const f = document.createElement('iframe');
          f.src = src;
          f.style.width = '900px';
          document.body.prepend(f);
        }),
      new URL('index.html?panel=rotation&preset=eq9', baseUrl()).href,
    );
    const state = messages.find((m) => m.type === 'perspective-lab:state') as unknown as {
      state: { angles: number[] };
    };
    expect(state.state.angles).toEqual([45, 30, 18]);
    const height = messages.find((m) => m.type === 'perspective-lab:height') as unknown as {
      height: number;
    };
    expect(height.height).toBeGreaterThan(300);
    await context.close();
  });

  it('the offline file works opened from disk', async () => {
    const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(
      pathToFileURL(resolve('dist/perspective-lab-offline.html')).href + '?preset=eq9',
    );
    await page.waitForFunction(
      () =>
        !!document
          .querySelector('perspective-lab')
          ?.shadowRoot?.querySelector('[data-readout="matrix"] .katex'),
    );
    const tex = await page.evaluate(
      () =>
        document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelector('[data-readout="matrix"] annotation')!.textContent,
    );
    expect(tex).toContain('0.612 & -0.612 & 0.500');
    // The view draws once its programs have compiled (behind the page, on a software
    // rasteriser: drawGates.ts).
    await expect
      .poll(
        async () => (await pixelCounts(page.locator('perspective-lab .rotation-view canvas'))).ink,
        { timeout: 10_000 },
      )
      .toBeGreaterThan(1000);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('WebGL contexts', () => {
  it('sixteen views on screen at once: 8 draw through their own contexts, the rest through the shared one, and every one shows its t', async () => {
    const body = `<style>.grid{display:grid;grid-template-columns:repeat(4,1fr);gap:4px}</style><div class="grid">${Array.from({ length: 16 }, (_, i) => `<perspective-lab panel="rotation" group="g${i}" angles="${i * 10},20,30"></perspective-lab>`).join('')}</div>`;
    const a = await article(browser, { body, viewport: { width: 1600, height: 1200 } });
    const views = a.page.locator('perspective-lab .rotation-view canvas:not(.copy)');
    expect(await views.count()).toBe(16);
    await settled(a.page);
    const counts = await debug(a.page);
    expect(counts.ownContexts).toBe(8);
    expect(counts.maxOwnContexts).toBe(8);
    // Each view, drawn one way or the other, shows the t.
    for (let i = 0; i < 16; i++) {
      const box = (await views.nth(i).boundingBox())!;
      if (box.y + box.height > 1200) continue; // below the window
      // Drawn in its turn, however busy the machine.
      await expect
        .poll(async () => (await pixelCounts(views.nth(i).locator('..'))).ink, {
          message: `view ${i}`,
          timeout: 15_000,
        })
        .toBeGreaterThan(200);
    }
    expect(a.errors).toEqual([]);
    await a.close();
  });

  it('views that drew through the shared renderer take their own contexts when some are freed', async () => {
    // A window tall enough for all sixteen: eight hold contexts, eight draw through the shared one.
    const body = `<style>.grid{display:grid;grid-template-columns:repeat(4,1fr);gap:4px}</style><div class="grid">${Array.from({ length: 16 }, (_, i) => `<perspective-lab panel="rotation" group="g${i}" angles="${i * 10},20,30"></perspective-lab>`).join('')}</div>`;
    const a = await article(browser, { body, viewport: { width: 1600, height: 8000 } });
    const views = a.page.locator('perspective-lab .rotation-view canvas:not(.copy)');
    const onScreen = () =>
      a.page.evaluate(
        () =>
          [...document.querySelectorAll('perspective-lab')].filter(
            (el) => el.getBoundingClientRect().bottom <= innerHeight,
          ).length,
      );
    // A busy machine takes its time over sixteen first draws: room for it in every wait.
    await expect.poll(onScreen, { timeout: 15_000 }).toBe(16);
    await expect.poll(async () => (await debug(a.page)).ownContexts, { timeout: 15_000 }).toBe(8);
    // The other eight draw through the shared renderer into copies, a heavy first draw a frame
    // (view3d.ts): all of them in time, however busy the machine.
    await expect
      .poll(() => a.page.locator('perspective-lab .rotation-view canvas.copy').count(), {
        timeout: 30_000,
      })
      .toBeGreaterThanOrEqual(8);
    // The first eight go; the others' next draw takes the contexts freed, on their own canvases.
    await a.page.evaluate(() => {
      const all = [...document.querySelectorAll('perspective-lab')];
      all.slice(0, 8).forEach((el) => el.remove());
      for (const el of all.slice(8))
        (el as unknown as { setState(p: unknown): void }).setState({ angles: '5,25,35' });
    });
    await expect.poll(async () => (await debug(a.page)).ownContexts, { timeout: 15_000 }).toBe(8);
    expect(await views.count()).toBe(8);
    for (let i = 0; i < 8; i++)
      await expect
        .poll(async () => (await pixelCounts(views.nth(i).locator('..'))).ink, {
          message: `view ${i + 8}, now with a context of its own`,
          timeout: 15_000,
        })
        .toBeGreaterThan(200);
    expect(a.errors).toEqual([]);
    await a.close();
  });

  it('a view rounds its own corners, through its own context and through the shared one', async () => {
    // The scene's ground fills the bottom of its view: at the very corner, outside the rounded
    // border, the page must show through (the box does not clip its canvas: cornerMask.ts).
    for (const shared of [false, true]) {
      const a = await article(browser, {
        body: `<perspective-lab panel="scene"${shared ? ' webgl="shared"' : ''}></perspective-lab>`,
        scheme: 'light',
      });
      const view = a.page.locator('perspective-lab .scene-panel .view3d');
      await view.scrollIntoViewIfNeeded();
      await waitForDraw(a.page);
      const box = (await view.boundingBox())!;
      const bottom = box.y + box.height;
      const outside = await colourAt(a.page, box.x - 3, bottom - 2);
      const corners = [
        await colourAt(a.page, box.x + 0.5, bottom - 1.5),
        await colourAt(a.page, box.x + box.width - 1.5, bottom - 1.5),
      ];
      const ground = await colourAt(a.page, box.x + 16, bottom - 16);
      const far = (p: readonly number[], q: readonly number[]) =>
        Math.max(...p.map((v, i) => Math.abs(v - q[i]!)));
      expect(far(ground, outside), `the ground is drawn (shared: ${shared})`).toBeGreaterThan(16);
      for (const corner of corners)
        expect(far(corner, outside), `a corner shows the page (shared: ${shared})`).toBeLessThan(4);
      const counts = await debug(a.page);
      expect((counts.maxOwnContexts ?? 0) > 0).toBe(!shared);
      expect(a.errors).toEqual([]);
      await a.close();
    }
  });

  it('a page that asks for one context (webgl="shared") draws every view through it', async () => {
    const body = Array.from(
      { length: 4 },
      (_, i) =>
        `<perspective-lab panel="rotation" group="g${i}"${i === 0 ? ' webgl="shared"' : ''}></perspective-lab>`,
    ).join('');
    const a = await article(browser, { body });
    await scrollThrough(a.page);
    const counts = await debug(a.page);
    expect(counts.maxOwnContexts).toBe(0);
    expect(counts.contexts).toBe(1);
    await expect
      .poll(
        async () =>
          (await pixelCounts(a.page.locator('perspective-lab .rotation-view').first())).ink,
        { timeout: 15_000 },
      )
      .toBeGreaterThan(1000);
    expect(a.errors).toEqual([]);
    await a.close();
  });
});

describe('panels of a group off the screen', () => {
  it('one just below the window waits for the drag above it to pause, one far below until it nears', async () => {
    const body = `<perspective-lab id="a" panel="rotation" group="g"></perspective-lab>
<div id="gap"></div>
<perspective-lab id="b" panel="gimbal" group="g"></perspective-lab>
<div style="height: 3000px"></div>`;
    // A window tall enough for the whole rotation panel above.
    const a = await article(browser, { body, viewport: { width: 1100, height: 1600 } });
    const { page } = a;
    // Put the gimbal panel's top `below` px under the window's bottom edge; count what changes in it.
    const place = (below: number) =>
      page.evaluate(async (by) => {
        window.scrollTo(0, 0);
        const gap = document.getElementById('gap')!;
        const b = document.getElementById('b')!;
        gap.style.height = `${Math.max(0, gap.offsetHeight + innerHeight + by - b.getBoundingClientRect().top)}px`;
        // The visibility reports for the new place (delivered after a frame's layout).
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        const w = window as unknown as { changes: number[] };
        w.changes = [];
        new MutationObserver(() => w.changes.push(performance.now())).observe(b.shadowRoot!, {
          subtree: true,
          childList: true,
          characterData: true,
          attributes: true,
        });
        return Math.round(b.getBoundingClientRect().top - innerHeight);
      }, below);
    // A drag's worth of changes made in panel a: a new angle every 30 ms for about a second.
    const drag = (from: number) =>
      page.evaluate(async (x0) => {
        const el = document.getElementById('a') as unknown as { setState(s: unknown): void };
        for (let i = 0; i <= 30; i++) {
          el.setState({ angles: [x0 + i, 20, 30] });
          await new Promise((r) => setTimeout(r, 30));
        }
        return performance.now();
      }, from);
    const changes = () => page.evaluate(() => (window as unknown as { changes: number[] }).changes);
    const firstAngle = () =>
      page.evaluate(
        () =>
          document
            .getElementById('b')!
            .shadowRoot!.querySelector<HTMLInputElement>('.controls input')!.value,
      );

    // Near (150 px below): nothing changes in it while the drag goes on; it is current once still.
    expect(await place(150)).toBe(150);
    const end = await drag(10);
    expect(await changes()).toEqual([]);
    await settled(page); // it catches up once the drag has paused (panel.ts, whileVisible)
    const after = await changes();
    expect(after.length).toBeGreaterThan(0);
    expect(Math.min(...after)).toBeGreaterThanOrEqual(end);
    expect(await firstAngle()).toBe('40');

    // Far (1500 px below): it stays behind, even when still, until it is scrolled near.
    expect(await place(1500)).toBe(1500);
    await drag(60);
    await settled(page); // nothing is due: a panel far away does not catch up even when still
    expect(await changes()).toEqual([]);
    expect(await firstAngle()).toBe('40');
    await page.evaluate(() => window.scrollBy(0, 1200)); // now 300 px below the window
    await page.waitForFunction(
      () =>
        document
          .getElementById('b')!
          .shadowRoot!.querySelector<HTMLInputElement>('.controls input')!.value === '90',
    );
    expect(a.errors).toEqual([]);
    await a.close();
  });
});

describe('form controls', () => {
  it('each panel’s controls are a form of their own, never submitted; turning the t makes Chromium’s autofill do nothing', async () => {
    const body = ['rotation', 'gimbal', 'compose']
      .map((p) => `<perspective-lab panel="${p}" group="g"></perspective-lab>`)
      .join('');
    const a = await article(browser, { body });
    const { page } = a;
    // Every control belongs to its panel's own form.
    const owners = await page.evaluate(() =>
      [...document.querySelectorAll('perspective-lab')].map((el) => {
        const form = el.shadowRoot!.querySelector('form.part');
        const controls = [...el.shadowRoot!.querySelectorAll('input, select, button, output')];
        return {
          controls: controls.length,
          own: controls.filter((c) => (c as HTMLInputElement).form === form).length,
          submit: controls.filter((c) => (c as HTMLButtonElement).type === 'submit').length,
        };
      }),
    );
    for (const o of owners) {
      expect(o.controls).toBeGreaterThan(5);
      expect(o.own).toBe(o.controls);
      expect(o.submit).toBe(0);
    }
    // Enter in a field applies it and submits nothing: the page stays.
    const url = page.url();
    const field = page.locator('perspective-lab').first().locator('input[data-field="angles-0"]');
    // Every submit event reaching the panel's shadow root (after the form's own listener).
    await page.evaluate(() => {
      const w = window as unknown as { submits: boolean[] };
      w.submits = [];
      document
        .querySelector('perspective-lab')!
        .shadowRoot!.addEventListener('submit', (e) => w.submits.push(e.defaultPrevented));
    });
    await field.fill('25');
    await field.press('Enter');
    await settled(page);
    // No submission the panel did not refuse (a form of many fields and no submit button asks
    // for none), and nothing navigates.
    const submits = await page.evaluate(
      () => (window as unknown as { submits: boolean[] }).submits,
    );
    expect(submits.filter((refused) => !refused)).toEqual([]);
    expect(page.url()).toBe(url);
    const state = await page.evaluate(
      () =>
        (document.querySelector('perspective-lab') as unknown as { state: { angles: number[] } })
          .state.angles,
    );
    expect(state[0]).toBe(25);
    // Turning the t, the fields and selects are written on their beat, and only when they
    // change; autofill posts no task to look over the form controls (it did one a frame when a
    // select was written with its own value, and each cost more the more panels a page had).
    const cdp = await page.context().newCDPSession(page);
    const events: { name: string; args?: { src_func?: string } }[] = [];
    cdp.on('Tracing.dataCollected', (e) => events.push(...(e.value as unknown as typeof events)));
    await cdp.send('Tracing.start', { categories: 'toplevel', transferMode: 'ReportEvents' });
    await page.evaluate(
      () =>
        new Promise<void>((done) => {
          const el = document.querySelector('perspective-lab') as unknown as {
            setState(s: unknown): void;
          };
          let i = 0;
          const tick = (): void => {
            const t = (++i * Math.PI) / 360;
            el.setState({ quat: [Math.cos(t), 0.6 * Math.sin(t), 0.8 * Math.sin(t), 0] });
            if (i < 60) requestAnimationFrame(tick);
            else done();
          };
          requestAnimationFrame(tick);
        }),
    );
    const complete = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
    await cdp.send('Tracing.end');
    await complete;
    expect(events.length).toBeGreaterThan(100); // the trace did record the frames
    expect(events.filter((e) => e.args?.src_func === 'FormControlDidChange')).toEqual([]);
    expect(a.errors).toEqual([]);
    await a.close();
  });
});

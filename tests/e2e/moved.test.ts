/**
 * An element the page moves keeps its state (issues 41 and 42): a framework reordering a keyed
 * list, a drag-and-drop editor or a CMS preview moves an element by removing it and putting it
 * back in one task. Its store, its group, its panel and what it drew stay; one removed for good
 * is taken down after the task.
 */
import { deflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { article } from './article';
import { useBrowser } from './browser';
import { settled } from './helpers';
import { PANEL_NAMES } from '../../src/state';

/** Every kind of panel a page can hold (the lab is made of them). */
const KINDS = PANEL_NAMES.filter((n) => n !== 'lab');

let browser: Browser;
useBrowser((b) => (browser = b));

type Debug = { panels: number; groups: number; views: number };
const debug = (page: Page): Promise<Debug> =>
  page.evaluate(() =>
    (customElements.get('perspective-lab') as unknown as { debug(): Debug }).debug(),
  );

describe('a moved element', () => {
  it('keeps its state, its group and its drawn panel when moved to another parent, or removed and put back in one task', async () => {
    const { page, errors, close } = await article(browser, {
      body: `<div id="a"><perspective-lab id="r" panel="rotation" group="g"></perspective-lab></div>
        <div id="b"></div>
        <perspective-lab id="lone" panel="gimbal"></perspective-lab>`,
    });
    const before = await debug(page);
    const result = await page.evaluate(async () => {
      type El = HTMLElement & { setState(s: unknown): void; state: { angles: number[] } };
      const r = document.getElementById('r') as El;
      const lone = document.getElementById('lone') as El;
      r.setState({ angles: [10, 20, 30] });
      lone.setState({ angles: [5, 60, 7] });
      const panelNode = r.shadowRoot!.querySelector('.panel');
      // appendChild to another parent; then remove and reinsert in one task; then the last
      // (only) element of its group, moved.
      document.getElementById('b')!.appendChild(r);
      r.remove();
      document.getElementById('a')!.append(r);
      document.getElementById('b')!.appendChild(lone);
      await new Promise((done) => setTimeout(done, 50));
      return {
        angles: r.state.angles,
        lone: lone.state.angles,
        samePanel: r.shadowRoot!.querySelector('.panel') === panelNode,
        parent: r.parentElement!.id,
      };
    });
    expect(result).toEqual({
      angles: [10, 20, 30],
      lone: [5, 60, 7],
      samePanel: true,
      parent: 'a',
    });
    await settled(page);
    // Nothing mounted twice, no group made again.
    expect(await debug(page)).toMatchObject({ panels: before.panels, groups: before.groups });
    expect(errors).toEqual([]);
    await close();
  });

  it('keeps the camera panel’s drawn lines when moved', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<div id="a"><perspective-lab id="c" panel="camera" group="photo"></perspective-lab></div><div id="b"></div>',
    });
    const lines = await page.evaluate(async () => {
      type El = HTMLElement & { setState(s: unknown): void; state: { lines: unknown[] } };
      const c = document.getElementById('c') as El;
      c.setState({ lines: 'x:0,0,1,0.1;x:0,1,1,0.9;z:0,0,-1,0.1' });
      document.getElementById('b')!.appendChild(c);
      await new Promise((done) => setTimeout(done, 50));
      return c.state.lines.length;
    });
    expect(lines).toBe(3);
    expect(errors).toEqual([]);
    await close();
  });

  it('is taken down once it stays away, and a new one starts afresh', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab id="r" panel="rotation"></perspective-lab>',
    });
    const before = await debug(page);
    const after = await page.evaluate(async () => {
      const el = document.getElementById('r') as HTMLElement & { setState(s: unknown): void };
      el.setState({ angles: [1, 2, 3] });
      el.remove();
      await new Promise((done) => setTimeout(done, 50));
      const d = (
        customElements.get('perspective-lab') as unknown as { debug(): { panels: number } }
      ).debug();
      return d.panels;
    });
    expect(after).toBe(before.panels - 1);
    expect(errors).toEqual([]);
    await close();
  });
});

describe('what a hostile-input pass found (issue 42)', () => {
  it('events arrive in order in a group of two when a listener on the first calls setState', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab id="a" panel="gimbal" group="pair"></perspective-lab><perspective-lab id="b" panel="rotation" group="pair"></perspective-lab>',
    });
    const seen = await page.evaluate(async () => {
      type El = HTMLElement & { setState(s: unknown): void; state: { yaw: number } };
      const a = document.getElementById('a') as El;
      const b = document.getElementById('b') as El;
      const got: number[] = [];
      a.addEventListener('statechange', (e) => {
        if ((e as CustomEvent<{ yaw: number }>).detail.yaw === 80) a.setState({ yaw: 30 });
      });
      b.addEventListener('statechange', (e) =>
        got.push((e as CustomEvent<{ yaw: number }>).detail.yaw),
      );
      a.setState({ yaw: 80 });
      return { got, state: b.state.yaw };
    });
    expect(seen).toEqual({ got: [80, 30], state: 30 });
    expect(errors).toEqual([]);
    await close();
  });

  it('theme=" dark " is dark inside too; applyText(null) and cyclic input are refused without throwing out of place', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab id="t" panel="q8" theme=" dark "></perspective-lab>',
    });
    const out = await page.evaluate(() => {
      const el = document.getElementById('t') as HTMLElement & {
        applyText(x: unknown): string[];
        setState(x: unknown): void;
      };
      const shell = el.shadowRoot!.querySelector('.shell')!;
      const c: unknown[] = [1, 2];
      c.push(c);
      let cyclic = '';
      try {
        el.setState({ eye: c });
      } catch (e) {
        cyclic = `${(e as Error).name}: ${(e as Error).message}`;
      }
      return {
        scheme: getComputedStyle(shell).colorScheme,
        background: getComputedStyle(shell).backgroundColor,
        applyText: el.applyText(null),
        cyclic,
      };
    });
    expect(out.scheme).toBe('dark');
    expect(out.background).toBe('rgb(23, 25, 30)');
    expect(out.applyText).toEqual([expect.stringMatching(/^applyText expects an object/)]);
    expect(out.cyclic).toMatch(/^RangeError: eye: /);
    expect(errors).toEqual([]);
    await close();
  });

  it('a key given twice in the link: the last is used, and the page says so', async () => {
    const { page, errors, close } = await article(browser, { body: '', settle: false });
    await page.goto(new URL('index.html?panel=picture&yaw=oops&yaw=20', page.url()).href);
    await page.waitForFunction(() => document.getElementById('link-note')?.textContent);
    expect(await page.locator('#link-note').textContent()).toMatch(
      /keys given more than once in the link; the last is used: yaw=20/,
    );
    expect(
      await page.evaluate(
        () => (document.getElementById('lab') as unknown as { state: { yaw: number } }).state.yaw,
      ),
    ).toBe(20);
    expect(errors).toEqual([]);
    await close();
  });
});

/** A valid grey PNG of w × h, all black, deflated (small to send however large it is). */
function blackPng(w: number, h: number): Buffer {
  const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (b: Buffer): number => {
    let c = 0xffffffff;
    for (const x of b) c = crcTable[(c ^ x) & 255]! ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (type: string, data: Buffer): Buffer => {
    const len = Buffer.alloc(4);
    len.writeUInt32BE(data.length);
    const body = Buffer.concat([Buffer.from(type, 'latin1'), data]);
    const sum = Buffer.alloc(4);
    sum.writeUInt32BE(crc(body));
    return Buffer.concat([len, body, sum]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0);
  ihdr.writeUInt32BE(h, 4);
  ihdr.set([8, 0, 0, 0, 0], 8);
  const raw = Buffer.alloc((w + 1) * h); // filter 0, black rows
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', ihdr),
    chunk('IDAT', deflateSync(raw, { level: 1 })),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

describe('the photo (issue 42)', () => {
  it('the latest photo chosen wins, however slowly an earlier one decodes', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="camera"></perspective-lab>',
    });
    const input = page.locator('perspective-lab [data-camera-file]');
    await input.setInputFiles({
      name: 'huge.png',
      mimeType: 'image/png',
      buffer: blackPng(9000, 9000),
    });
    await input.setInputFiles({
      name: 'small.png',
      mimeType: 'image/png',
      buffer: blackPng(40, 30),
    });
    await settled(page); // both decodes are work due: this waits for the slow one too
    const shown = page.locator('perspective-lab image[data-photo]');
    expect(await shown.count()).toBe(1);
    expect(await shown.getAttribute('data-photo')).toBe('small.png');
    expect(errors).toEqual([]);
    await close();
  });

  it('says what is wrong with a file that is no photograph: too large, HEIC, SVG, a long name cut', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="camera"></perspective-lab>',
    });
    const input = page.locator('perspective-lab [data-camera-file]');
    const status = page.locator('perspective-lab .status');
    // Only the header of a 30000 × 30000 PNG: refused before anything is decoded.
    const header = blackPng(30000, 30000).subarray(0, 33);
    await input.setInputFiles({ name: 'wall.png', mimeType: 'image/png', buffer: header });
    await expect
      .poll(() => status.textContent())
      .toMatch(/wall\.png is too large \(30000 × 30000 pixels, 900 MP; the limit is 150 MP\)/);
    await input.setInputFiles({
      name: 'IMG_0001.HEIC',
      mimeType: 'image/heic',
      buffer: Buffer.from('ftypheic not really'),
    });
    await expect
      .poll(() => status.textContent())
      .toMatch(
        /IMG_0001\.HEIC is a HEIC photo, which is not supported by this browser: export it as JPEG/,
      );
    await input.setInputFiles({
      name: 'plan.svg',
      mimeType: 'image/svg+xml',
      buffer: Buffer.from('<svg xmlns="http://www.w3.org/2000/svg"/>'),
    });
    await expect
      .poll(() => status.textContent())
      .toMatch(/plan\.svg is a drawing \(SVG\), not a photograph/);
    const long = `${'x'.repeat(20000)}.txt`;
    await input.setInputFiles({ name: long, mimeType: 'text/plain', buffer: Buffer.from('hello') });
    await expect.poll(() => status.textContent()).toMatch(/is not an image/);
    expect((await status.textContent())!.length).toBeLessThan(200);
    expect(errors).toEqual([]);
    await close();
  });
});

describe('removed panels (issue 42)', () => {
  it('mount and unmount rounds of every kind leak nothing: DOM nodes, listeners and heap come back', async () => {
    // One panel stays throughout (what `settled` asks), the rounds come and go above it.
    const { page, errors, close } = await article(browser, {
      body: '<main id="host"></main><perspective-lab panel="q8"></perspective-lab>',
    });
    const cdp = await page.context().newCDPSession(page);
    const counters = async (): Promise<{ nodes: number; listeners: number; heap: number }> => {
      await cdp.send('HeapProfiler.collectGarbage');
      await cdp.send('HeapProfiler.collectGarbage');
      const c = (await cdp.send('Memory.getDOMCounters')) as {
        nodes: number;
        jsEventListeners: number;
      };
      const heap = await page.evaluate(
        () =>
          (performance as unknown as { memory: { usedJSHeapSize: number } }).memory.usedJSHeapSize,
      );
      return { nodes: c.nodes, listeners: c.jsEventListeners, heap };
    };
    const round = (): Promise<void> =>
      page.evaluate(async (kinds) => {
        const host = document.getElementById('host')!;
        const els = [...kinds, ...Array<string>(7).fill('rotation')].map((kind) => {
          const el = document.createElement('perspective-lab');
          el.setAttribute('panel', kind);
          host.append(el);
          return el as HTMLElement & { whenLoaded(): Promise<void> };
        });
        await Promise.all(els.map((el) => el.whenLoaded()));
        for (const el of els) el.scrollIntoView();
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        for (const el of els) el.remove();
        await new Promise((r) => setTimeout(r, 100));
      }, KINDS);
    await round();
    await settled(page);
    const first = await counters();
    for (let i = 0; i < 3; i++) await round();
    await settled(page);
    const last = await counters();
    expect(last.nodes, `nodes ${first.nodes} → ${last.nodes}`).toBeLessThanOrEqual(
      first.nodes * 1.05,
    );
    expect(last.listeners, `listeners ${first.listeners} → ${last.listeners}`).toBeLessThanOrEqual(
      first.listeners * 1.05,
    );
    // The JS heap still creeps by about 2 KB a panel mounted, in every kind alike, with no node
    // or listener behind it (issue 42's notes): held to 15 % here, where the leak the issue found
    // (formulas kept by the typesetting's lists) had grown it 3.7 times.
    expect(last.heap, `heap ${first.heap} → ${last.heap}`).toBeLessThanOrEqual(first.heap * 1.15);
    expect(errors).toEqual([]);
    await close();
  });
});

describe('a host that enforces Trusted Types (issue 42)', () => {
  it('every kind draws, the airy panel’s Tissot indicatrices included, with no violation', async () => {
    const { page, errors, close } = await article(browser, {
      head: `<meta http-equiv="Content-Security-Policy" content="require-trusted-types-for 'script'">`,
      body: KINDS.map((k) => `<perspective-lab panel="${k}"></perspective-lab>`).join(''),
    });
    const tissots = await page
      .locator('perspective-lab[panel="airy"]')
      .locator('[data-readout^="tissot"] polygon')
      .count();
    expect(tissots).toBeGreaterThan(20);
    expect(errors).toEqual([]);
    await close();
  });
});

/**
 * An element the page moves keeps its state (issues 41 and 42): a framework reordering a keyed
 * list, a drag-and-drop editor or a CMS preview moves an element by removing it and putting it
 * back in one task. Its store, its group, its panel and what it drew stay; one removed for good
 * is taken down after the task.
 */
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { article } from './article';
import { useBrowser } from './browser';
import { settled } from './helpers';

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

/**
 * Panels in someone else's page (issue 11): light or dark as the host is, untouched by the
 * host's text styles, an iframe whose height follows its content both ways, and a loader that
 * fetches only what a panel needs, from wherever its files are.
 */
import { describe, expect, it } from 'vitest';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import type { Browser } from 'playwright-core';
import { article } from './article';
import { baseUrl, loadedFonts, shot, useBrowser } from './browser';
import { findLowContrast } from './contrast';
import { settled } from './helpers';

let browser: Browser;
useBrowser((b) => (browser = b));

const ALL = ['rotation', 'gimbal', 'compose', 'q8', 'scene', 'picture', 'camera', 'airy']
  .map((p) => `<perspective-lab panel="${p}"></perspective-lab>`)
  .join('\n');

/** Colours of a panel's parts, resolved: the panel and a text field (runs in the page). */
function colours(id: string): { paper: string; ink: string; field: string; fieldInk: string } {
  const root = document.getElementById(id)!.shadowRoot!;
  const cs = (sel: string) => getComputedStyle(root.querySelector(sel)!);
  return {
    paper: cs('.shell').backgroundColor,
    ink: cs('.shell').color,
    field: cs('input[type="text"]').backgroundColor,
    fieldInk: cs('input[type="text"]').color,
  };
}
const dark = (rgb: string): boolean => {
  const [r, g, b] = rgb.match(/\d+/g)!.map(Number);
  return 0.2126 * r! + 0.7152 * g! + 0.0722 * b! < 80;
};

describe('themes', () => {
  it('on a dark page every panel is dark, with legible fields and text (≥ 4.5:1)', async () => {
    const { page, errors, close } = await article(browser, {
      scheme: 'dark',
      head: '<meta name="color-scheme" content="light dark"><style>body{background:#111;color:#ddd;max-width:760px;margin:auto}</style>',
      body: ALL.replace('panel="rotation"', 'id="r" panel="rotation"'),
    });
    const c = await page.evaluate(colours, 'r');
    expect(dark(c.paper), c.paper).toBe(true);
    expect(dark(c.field), c.field).toBe(true);
    expect(dark(c.fieldInk), c.fieldInk).toBe(false);
    const low = await page.evaluate(findLowContrast, { selector: 'perspective-lab', minimum: 4.5 });
    expect(low, JSON.stringify(low.slice(0, 8))).toEqual([]);
    // The plots and the vector picture follow the theme.
    const svgs = await page.evaluate(() =>
      [...document.querySelectorAll('perspective-lab')].flatMap((el) =>
        [...el.shadowRoot!.querySelectorAll('.picture-svg, figure.plot > svg')].map(
          (s) => getComputedStyle(s).backgroundColor,
        ),
      ),
    );
    expect(svgs.length).toBeGreaterThan(2);
    for (const bg of svgs) expect(dark(bg), bg).toBe(true);
    await page.screenshot({ path: shot('host-dark'), fullPage: false });
    expect(errors).toEqual([]);
    await close();
  });

  it('in light, text is legible too; theme="dark" and theme="light" override the page', async () => {
    const { page, close } = await article(browser, {
      scheme: 'light',
      body: `${ALL}
<perspective-lab id="d" panel="rotation" theme="dark"></perspective-lab>`,
    });
    const low = await page.evaluate(findLowContrast, {
      selector: 'perspective-lab:not([theme])',
      minimum: 4.5,
    });
    expect(low, JSON.stringify(low.slice(0, 8))).toEqual([]);
    expect(dark((await page.evaluate(colours, 'd')).paper)).toBe(true);
    await close();
    const other = await article(browser, {
      scheme: 'dark',
      body: '<perspective-lab id="l" panel="rotation" theme="light"></perspective-lab><perspective-lab id="bad" panel="rotation" theme="purple"></perspective-lab>',
    });
    expect(dark((await other.page.evaluate(colours, 'l')).paper)).toBe(false);
    // A bad value is reported and reads as auto (dark here).
    expect(
      await other.page.evaluate(
        () => document.getElementById('bad')!.shadowRoot!.querySelector('.status')!.textContent,
      ),
    ).toContain('theme: expected one of auto, light, dark');
    expect(dark((await other.page.evaluate(colours, 'bad')).paper)).toBe(true);
    await other.close();
  });

  it('the styling API: --pl-accent, --pl-paper, --pl-font and ::part reach in; nothing else does', async () => {
    const { page, close } = await article(browser, {
      head: `<style>
        perspective-lab { --pl-accent: rgb(200, 0, 100); --pl-paper: rgb(250, 240, 220); --pl-font: Georgia, serif; }
        perspective-lab::part(status) { font-weight: 700; }
        :root, perspective-lab, * { --ink: red; --bg: red; --accent: red; --line: red; }
      </style>`,
      body: '<perspective-lab id="r" panel="rotation"></perspective-lab>',
    });
    const s = await page.evaluate(() => {
      const root = document.getElementById('r')!.shadowRoot!;
      return {
        pressed: getComputedStyle(root.querySelector('.segmented button[aria-pressed="true"]')!)
          .backgroundColor,
        paper: getComputedStyle(root.querySelector('.shell')!).backgroundColor,
        font: getComputedStyle(root.querySelector('h2')!).fontFamily,
        ink: getComputedStyle(root.querySelector('h2')!).color,
      };
    });
    expect(s.pressed).toBe('rgb(200, 0, 100)');
    expect(s.paper).toBe('rgb(250, 240, 220)');
    expect(s.font).toContain('Georgia');
    expect(s.ink).not.toBe('rgb(255, 0, 0)');
    await close();
  });
});

describe('isolation from the host', () => {
  it('a host’s text styles change nothing inside; its width is the panel’s whole width', async () => {
    const hostile = `<style>
      * { box-sizing: content-box; }
      figure, perspective-lab { text-align: center; text-transform: uppercase; letter-spacing: 4px;
        word-spacing: 12px; line-height: 3; white-space: nowrap; hyphens: auto; font-style: italic;
        text-indent: 40px; font-variant: small-caps; color: magenta; font-size: 30px; }
      perspective-lab { width: 400px; padding: 0; }
    </style>`;
    const read = () =>
      [...document.querySelectorAll('perspective-lab')].map((el) => {
        const root = el.shadowRoot!;
        const pick = (sel: string) => {
          const cs = getComputedStyle(root.querySelector(sel)!);
          return [
            cs.textAlign,
            cs.textTransform,
            cs.letterSpacing,
            cs.wordSpacing,
            cs.lineHeight,
            cs.whiteSpace,
            cs.hyphens,
            cs.fontStyle,
            cs.textIndent,
            cs.fontVariant,
            cs.color,
            cs.fontSize,
          ].join('|');
        };
        return {
          width: el.getBoundingClientRect().width,
          heading: pick('h2'),
          hint: pick('.hint'),
          label: pick('label'),
        };
      });
    const plain = await article(browser, {
      body: '<perspective-lab panel="rotation" style="width:400px"></perspective-lab>',
    });
    const expected = (await plain.page.evaluate(read))[0]!;
    await plain.close();
    const { page, close } = await article(browser, {
      head: hostile,
      body: '<figure><perspective-lab panel="rotation"></perspective-lab></figure>',
    });
    const got = (await page.evaluate(read))[0]!;
    expect(got).toEqual(expected);
    expect(got.width).toBe(400);
    await close();
  });
});

describe('an iframe', () => {
  it('reports a height that follows its content both ways', async () => {
    const context = await browser.newContext({ viewport: { width: 1200, height: 800 } });
    const page = await context.newPage();
    await page.goto(new URL('embed-demo.html', baseUrl()).href);
    await page.evaluate((src) => {
      const w = window as unknown as { heights: number[] };
      w.heights = [];
      const f = document.createElement('iframe');
      f.id = 'frame';
      f.src = src;
      f.style.width = '1000px';
      f.style.border = '0';
      window.addEventListener('message', (e) => {
        if (e.data?.type !== 'perspective-lab:height') return;
        w.heights.push(e.data.height);
        f.style.height = `${e.data.height}px`; // as an author's page does
      });
      document.body.prepend(f);
    }, new URL('index.html?panel=rotation&preset=eq9', baseUrl()).href);
    // The height the frame last announced, once its panel has settled (the message is posted
    // after a frame's layout, and reaches this page a task or two later).
    const settledHeight = async (): Promise<number> => {
      await page.frameLocator('#frame').locator('perspective-lab').waitFor({ state: 'attached' });
      await settled(page.frame({ url: /index\.html/ })!);
      await page.evaluate(
        () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
      );
      return page.evaluate(() => {
        const h = (window as unknown as { heights: number[] }).heights;
        return h[h.length - 1] ?? -1;
      });
    };
    const wide = await settledHeight();
    await page.evaluate(() => (document.getElementById('frame')!.style.width = '360px'));
    const narrow = await settledHeight();
    await page.evaluate(() => (document.getElementById('frame')!.style.width = '1000px'));
    const wideAgain = await settledHeight();
    expect(narrow).toBeGreaterThan(wide + 300);
    expect(Math.abs(wideAgain - wide)).toBeLessThan(40);
    await context.close();
  });
});

describe('weight: only what a panel needs', () => {
  const names = (urls: string[]) => urls.map((u) => new URL(u).pathname.split('/').pop()!);

  it('an airy panel loads neither three.js nor another panel’s code; fonts are woff2 files fetched as drawn', async () => {
    const { requests, errors, close } = await article(browser, {
      body: '<perspective-lab panel="airy" preset="table2"></perspective-lab>',
    });
    const files = names(requests.map((r) => r.url()));
    expect(files.some((f) => /^three-/.test(f))).toBe(false);
    expect(files.some((f) => /^(rotation|gimbal|scene|picture|compose)Panel-/.test(f))).toBe(false);
    expect(files.some((f) => /^airyPanel-/.test(f))).toBe(true);
    expect(files.some((f) => /^d3-/.test(f))).toBe(true);
    const fonts = files.filter((f) => f.endsWith('.woff2'));
    expect(fonts.length).toBeGreaterThan(0);
    // KaTeX declares 20 faces; a page fetches the few its glyphs use.
    expect(fonts.length).toBeLessThan(12);
    expect(files.every((f) => !/\.(woff|ttf)$/.test(f))).toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

  it('a rotation panel loads three.js but no d3; files resolve from a page in any folder', async () => {
    const { page, requests, errors, close } = await article(browser, {
      path: 'blog/2026/12/perspective.html',
      body: '<perspective-lab panel="rotation" preset="eq9"></perspective-lab>',
    });
    const files = names(requests.map((r) => r.url()));
    expect(files.some((f) => /^three-/.test(f))).toBe(true);
    expect(files.some((f) => /^d3-/.test(f))).toBe(false);
    expect(
      await page.evaluate(
        () =>
          document
            .querySelector('perspective-lab')!
            .shadowRoot!.querySelector('[data-readout="matrix"] annotation')?.textContent,
      ),
    ).toContain('0.612 & -0.612 & 0.500');
    expect(requests.every((r) => !r.failure())).toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

  it('the offline file asks for nothing beyond itself, not even an icon', async () => {
    const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    const page = await context.newPage();
    const asked: string[] = [];
    page.on('request', (r) => asked.push(r.url()));
    const file = pathToFileURL(resolve('dist/perspective-lab-offline.html')).href;
    await page.goto(`${file}?preset=eq9`);
    await page.waitForFunction(
      () =>
        !!document
          .querySelector('perspective-lab')
          ?.shadowRoot?.querySelector('[data-readout="matrix"] .katex'),
    );
    await settled(page);
    // Whatever the browser fetches of itself after the load (an icon) has been asked for by now.
    await page.waitForLoadState('networkidle');
    const others = asked.filter((u) => !u.startsWith(file) && !/^(data|blob):/.test(u));
    expect(others).toEqual([]);
    await context.close();
  });
});

describe('in other people’s pages (issue 27)', () => {
  it('a page with its own KaTeX keeps its own fonts; the element draws with its own', async () => {
    const katexDist = resolve('node_modules/katex/dist');
    const { default: katex } = await import('katex');
    const formula = katex.renderToString('a^2 + b^2 = c^2', { output: 'html' });
    const { page, requests, errors, close } = await article(browser, {
      head: '<link rel="stylesheet" href="host-katex/katex.min.css">',
      body: `<p id="host-math">${formula}</p><perspective-lab panel="rotation" preset="eq9"></perspective-lab>`,
      before: (p) =>
        p.route('**/host-katex/**', (route) => {
          const path = new URL(route.request().url()).pathname.replace(/^.*\/host-katex\//, '');
          return route.fulfill({ path: resolve(katexDist, path) });
        }),
    });
    const fonts = await page.evaluate(async () => {
      await document.fonts.ready;
      const host = getComputedStyle(document.querySelector('#host-math .katex')!).fontFamily;
      const ours = getComputedStyle(
        document.querySelector('perspective-lab')!.shadowRoot!.querySelector('.katex')!,
      ).fontFamily;
      const loaded = [...document.fonts]
        .filter((f) => f.status === 'loaded')
        .map((f) => f.family.replace(/["']/g, ''));
      return { host, ours, loaded: [...new Set(loaded)] };
    });
    expect(fonts.host).toMatch(/^"?KaTeX_Main/);
    expect(fonts.ours).toMatch(/^"?PerspectiveLab-KaTeX_Main/);
    // Each drew with its own faces: the host's from its folder, the element's from its own.
    expect(fonts.loaded).toContain('KaTeX_Main');
    expect(fonts.loaded).toContain('PerspectiveLab-KaTeX_Main');
    const woff = requests.map((r) => r.url()).filter((u) => u.endsWith('.woff2'));
    expect(woff.some((u) => u.includes('/host-katex/fonts/KaTeX_Main'))).toBe(true);
    expect(woff.some((u) => u.includes('/perspective-lab/KaTeX_Main'))).toBe(true);
    expect(requests.every((r) => !r.failure())).toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

  it('setAssetPath: the fonts come from where the page says, with no failed request', async () => {
    const dist = resolve('dist/perspective-lab');
    const { page, requests, errors, close } = await article(browser, {
      head: `<script type="module">import { setAssetPath } from './perspective-lab.js'; setAssetPath('/moved-fonts');</script>`,
      body: '<perspective-lab panel="rotation" preset="eq9"></perspective-lab>',
      before: (p) =>
        p.route('**/moved-fonts/**', (route) =>
          route.fulfill({
            path: resolve(dist, new URL(route.request().url()).pathname.split('/').pop()!),
          }),
        ),
    });
    expect(await loadedFonts(page)).toContain('PerspectiveLab-KaTeX_Main');
    const woff = requests.map((r) => new URL(r.url()).pathname).filter((u) => u.endsWith('.woff2'));
    expect(woff.length).toBeGreaterThan(0);
    expect(woff.every((u) => u.startsWith('/moved-fonts/'))).toBe(true);
    expect(requests.every((r) => !r.failure())).toBe(true);
    expect(errors).toEqual([]);
    await close();
  });
});

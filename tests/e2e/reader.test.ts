/**
 * The reader's page (issue 24): a panel that loads never moves the page, its typesetting yields
 * to the browser, and the lab's parts that have not loaded yet are already there to find.
 */
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { article } from './article';
import { openPage, useBrowser } from './browser';
import { settled } from './helpers';
import { SLOW_NETWORK, readToEnd as readScreens } from '../../bench/reader';

let browser: Browser;
useBrowser((b) => (browser = b));

const KINDS = [
  'rotation',
  'gimbal',
  'compose',
  'q8',
  'scene',
  'picture',
  'camera',
  'airy',
  'projective',
];

/** A page of every kind of panel in a box of each of these widths, widths outermost. */
const everyKindAt = (widths: readonly number[]): string =>
  widths
    .flatMap((w) =>
      KINDS.map(
        (k) =>
          `<div style="width:${w}px;margin:0 0 20px"><perspective-lab panel="${k}"></perspective-lab></div>`,
      ),
    )
    .join('\n');

/** Sums the page's layout shifts not caused by input, from before its first script. */
async function observeShifts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __cls: number; __shifts: string[] };
    w.__cls = 0;
    w.__shifts = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries() as (PerformanceEntry & {
        value: number;
        hadRecentInput: boolean;
      })[]) {
        if (e.hadRecentInput) continue;
        w.__cls += e.value;
        w.__shifts.push(`${Math.round(e.startTime)} ms: ${e.value.toFixed(4)}`);
      }
    }).observe({ type: 'layout-shift', buffered: true });
  });
}

/** Reads the page to its end a screen at a time, as a reader does, then waits for its panels. */
async function readToEnd(page: Page): Promise<void> {
  // A reader's pause; what is measured is what the page does meanwhile, not a wait for it.
  await readScreens(page, 300);
  await page.evaluate(() =>
    Promise.all(
      [...document.querySelectorAll('perspective-lab')].map((el) =>
        (el as unknown as { whenLoaded(): Promise<void> }).whenLoaded(),
      ),
    ),
  );
}

describe('a panel that loads', () => {
  for (const touch of [false, true])
    it(`holds, before its code arrives, the height it then has: every kind at three widths${touch ? ', on a touch screen (44 px controls)' : ''}`, async () => {
      const widths = [358, 720, 1100];
      const body = everyKindAt(widths);
      let release!: () => void;
      const held = new Promise<void>((r) => (release = r));
      const a = await article(browser, {
        body,
        settle: false,
        viewport: { width: 1200, height: 900 },
        touch,
        // Each panel's code waits until the placeholders have been measured.
        before: async (page) => {
          await page.route(/perspective-lab\/\w+Panel-[\w-]+\.js$/, async (route) => {
            await held;
            await route.continue();
          });
        },
      });
      try {
        const { page } = a;
        await page.waitForFunction(
          (n) =>
            [...document.querySelectorAll('perspective-lab')].filter((el) =>
              el.shadowRoot?.querySelector('.part[aria-busy]'),
            ).length === n,
          widths.length * KINDS.length,
        );
        const heights = (): Promise<number[]> =>
          page.evaluate(() =>
            [...document.querySelectorAll('perspective-lab')].map((el) =>
              Math.round(el.getBoundingClientRect().height),
            ),
          );
        const before = await heights();
        release();
        await page.waitForFunction(() =>
          [...document.querySelectorAll('perspective-lab')].every(
            (el) =>
              el.shadowRoot?.querySelector('.panel') && !el.shadowRoot.querySelector('[aria-busy]'),
          ),
        );
        await page.evaluate(async () => {
          await document.fonts.ready;
          await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        });
        // The panels' own heights (a part keeps its held height until its panel has filled it).
        const after = await page.evaluate(() =>
          [...document.querySelectorAll('perspective-lab')].map((el) => {
            const part = el.shadowRoot!.querySelector('.part')!;
            const panel = part.lastElementChild!.getBoundingClientRect().height;
            const chrome = el.getBoundingClientRect().height - part.getBoundingClientRect().height;
            return Math.round(panel + chrome);
          }),
        );
        const off = after
          .map((h, i) => ({
            panel: `${KINDS[i % KINDS.length]} at ${widths[Math.floor(i / KINDS.length)]} px`,
            before: before[i]!,
            after: h,
          }))
          .filter((x) => Math.abs(x.after - x.before) > 16);
        // Within a line of text (the table's widths are 10 px apart, and a line may wrap between
        // them); else the panels' layout changed since the table was made: `npm run placeholders`.
        expect(off, JSON.stringify(off)).toEqual([]);
        expect(a.errors).toEqual([]);
      } finally {
        await a.close();
      }
    });

  it('shows a light picture of its first state before three.js and KaTeX arrive, within its held height, moving nothing', async () => {
    const widths = [320, 720, 1280];
    const body = everyKindAt(widths);
    let release!: () => void;
    const held = new Promise<void>((r) => (release = r));
    const heavy: string[] = [];
    const a = await article(browser, {
      body,
      settle: false,
      viewport: { width: 1320, height: 900 },
      before: async (page) => {
        await observeShifts(page);
        // Nothing of a panel's own code, three.js or KaTeX comes until the pictures are seen.
        await page.route(/perspective-lab\/(\w+Panel|three|katex)-[\w-]+\.js$/, async (route) => {
          heavy.push(route.request().url());
          await held;
          await route.continue();
        });
      },
    });
    try {
      const { page } = a;
      const seen: {
        kind: string;
        width: number;
        paths: number;
        labels: number;
        fits: boolean;
        inside: boolean;
      }[] = [];
      const count = widths.length * KINDS.length;
      for (let i = 0; i < count; i++) {
        // Reached as a reader reaches it: a picture is fetched as its placeholder nears the screen.
        await page.evaluate((n) => {
          document.querySelectorAll('perspective-lab')[n]!.scrollIntoView({ block: 'start' });
        }, i);
        await page.waitForFunction((n) => {
          const el = document.querySelectorAll('perspective-lab')[n]!;
          return el.shadowRoot?.querySelector('.part[aria-busy] .placeholder .first-picture path');
        }, i);
        seen.push(
          await page.evaluate(
            ({ n, kinds }) => {
              const el = document.querySelectorAll('perspective-lab')[n]!;
              const part = el.shadowRoot!.querySelector('.part')!;
              const placeholder = part.querySelector('.placeholder')!;
              const svg = placeholder.querySelector('svg.first-picture')!;
              const box = svg.getBoundingClientRect();
              const holder = placeholder.getBoundingClientRect();
              return {
                kind: kinds[n % kinds.length]!,
                width: Math.round(part.getBoundingClientRect().width),
                paths: svg.querySelectorAll('path').length,
                labels: svg.querySelectorAll('text').length,
                // The placeholder, picture and all, no taller than the height held for the panel.
                fits: holder.height <= part.getBoundingClientRect().height,
                inside:
                  box.width > 100 &&
                  box.height > 60 &&
                  box.left >= holder.left - 0.5 &&
                  box.right <= holder.right + 0.5,
              };
            },
            { n: i, kinds: KINDS },
          ),
        );
      }
      // The panels had asked for their code, and none of it (nor three.js, nor KaTeX) had come.
      expect(heavy.filter((u) => /Panel-/.test(u)).length).toBeGreaterThanOrEqual(KINDS.length);
      for (const s of seen) {
        expect(s.paths, `${s.kind} at ${s.width} px`).toBeGreaterThanOrEqual(4);
        expect(s.fits && s.inside, JSON.stringify(s)).toBe(true);
      }
      // The views' letters (x, y, z; P, Q, R, S; the gimbal's rings) and the plot's numbers.
      for (const kind of ['rotation', 'gimbal', 'compose', 'airy'])
        expect(seen.find((s) => s.kind === kind)!.labels, kind).toBeGreaterThanOrEqual(4);
      // Each picture came into a box that already had its shape: nothing moved.
      expect(
        await page.evaluate(() => (window as unknown as { __shifts: string[] }).__shifts),
      ).toEqual([]);
      release();
      await page.waitForFunction(() =>
        [...document.querySelectorAll('perspective-lab')].every(
          (el) =>
            el.shadowRoot?.querySelector('.panel') && !el.shadowRoot.querySelector('[aria-busy]'),
        ),
      );
      // Once the panel shows, its picture has gone with the rest of the placeholder.
      expect(
        await page.evaluate(
          () =>
            [...document.querySelectorAll('perspective-lab')].filter((el) =>
              el.shadowRoot!.querySelector('svg.first-picture'),
            ).length,
        ),
      ).toBe(0);
      expect(a.errors).toEqual([]);
    } finally {
      await a.close();
    }
  });

  for (const viewport of [
    { width: 1280, height: 800 },
    { width: 375, height: 812 },
  ])
    it(`moves nothing on the page when it loads, on a slow network, read at ${viewport.width} px`, async () => {
      const paragraph =
        '<p>The reader reads this paragraph while the figures around it load, and it stays where it is.</p>'.repeat(
          3,
        );
      const body = `<h1>Five figures</h1>${['rotation', 'gimbal', 'picture', 'camera', 'airy']
        .map(
          (k, i) =>
            `${paragraph}<perspective-lab panel="${k}"${i ? '' : ' preset="eq9"'}></perspective-lab>`,
        )
        .join('')}${paragraph}`;
      const a = await article(browser, {
        body,
        settle: false,
        renderBlocking: true,
        viewport,
        head: '<style>body { max-width: 720px; margin: 0 auto; padding: 0 8px; font: 18px/1.6 Georgia, serif; }</style>',
        before: async (page) => {
          await observeShifts(page);
          const cdp = await page.context().newCDPSession(page);
          await cdp.send('Network.enable');
          await cdp.send('Network.emulateNetworkConditions', SLOW_NETWORK);
        },
      });
      try {
        await readToEnd(a.page);
        const { cls, shifts } = await a.page.evaluate(() => {
          const w = window as unknown as { __cls: number; __shifts: string[] };
          return { cls: w.__cls, shifts: w.__shifts };
        });
        expect(cls, shifts.join('; ')).toBeLessThanOrEqual(0.05);
        expect(a.errors).toEqual([]);
      } finally {
        await a.close();
      }
    });
});

/**
 * Stands in for a reader's input: a user-blocking task ready every millisecond for `ms`, which a
 * browser runs as soon as the work yields (scheduler.yield puts the work's rest ahead of ordinary
 * tasks, so a timer alone would wait until the work ends, on a fast machine). Each records in
 * `window.__ticks` the count `what` of `debug()` by then: formulas typeset in slices, or steps of
 * pipeline making.
 */
const inputTicks = (page: Page, what: 'sliced' | 'narrower' | 'pipelineSteps', ms: number) =>
  page.addInitScript(
    ([which, forMs]) => {
      const w = window as unknown as { __ticks: number[] };
      w.__ticks = [];
      const until = performance.now() + forMs;
      const { scheduler } = globalThis as unknown as {
        scheduler: { postTask(f: () => void, o: { priority: string; delay: number }): unknown };
      };
      const post = scheduler.postTask.bind(scheduler);
      const tick = (): void => {
        const lab = customElements.get('perspective-lab') as unknown as
          | { debug(): { typeset: { sliced: number; narrower: number }; pipelineSteps: number } }
          | undefined;
        const counts = lab?.debug();
        w.__ticks.push(
          (which === 'pipelineSteps' ? counts?.pipelineSteps : counts?.typeset[which]) ?? 0,
        );
        if (performance.now() < until) post(tick, { priority: 'user-blocking', delay: 1 });
      };
      tick();
    },
    [what, ms] as const,
  );

/**
 * Checks what `inputTicks` saw: the count reached at least `least`, and at least `partWay`
 * different counts between none and the last were seen (input was answered while the work ran).
 */
function answeredPartWay(ticks: readonly number[], least: number, partWay: number): void {
  const last = ticks[ticks.length - 1]!;
  expect(last).toBeGreaterThanOrEqual(least);
  expect(new Set(ticks.filter((n) => n > 0 && n < last)).size).toBeGreaterThanOrEqual(partWay);
}

describe('typesetting', () => {
  it('yields to the browser: a page’s formulas are typeset over several frames', async () => {
    const a = await article(browser, {
      body: ['rotation', 'q8', 'compose', 'airy', 'camera']
        .map((k) => `<perspective-lab panel="${k}"></perspective-lab>`)
        .join(''),
      settle: false,
      before: (page) => inputTicks(page, 'sliced', 15_000),
    });
    try {
      await a.page.evaluate(() =>
        Promise.all(
          [...document.querySelectorAll('perspective-lab')].map((el) =>
            (el as unknown as { whenLoaded(): Promise<void> }).whenLoaded(),
          ),
        ),
      );
      const ticks = await a.page.evaluate(
        () => (window as unknown as { __ticks: number[] }).__ticks,
      );
      // Five panels' first readouts (matrices, products, sums, the viewer's numbers), with
      // input handled while they were typeset.
      answeredPartWay(ticks, 15, 1);
      expect(a.errors).toEqual([]);
    } finally {
      await a.close();
    }
  });
});

describe('choosing forms by width', () => {
  it('acts on the widths it read in slices that yield: at 320 px, where most formulas take a narrower form', async () => {
    const a = await article(browser, {
      body: ['rotation', 'q8', 'compose', 'picture']
        .map((k) => `<perspective-lab panel="${k}"></perspective-lab>`)
        .join(''),
      viewport: { width: 320, height: 700 },
      settle: false,
      before: (page) => inputTicks(page, 'narrower', 15_000),
    });
    try {
      const { page } = a;
      await page.evaluate(() =>
        Promise.all(
          [...document.querySelectorAll('perspective-lab')].map((el) =>
            (el as unknown as { whenLoaded(): Promise<void> }).whenLoaded(),
          ),
        ),
      );
      // Scrolled through, so that every part's formulas are typeset and measured.
      await readToEnd(page);
      await page.evaluate(() =>
        Promise.all(
          [...document.querySelectorAll('perspective-lab')].map((el) =>
            (el as unknown as { whenSettled(): Promise<void> }).whenSettled(),
          ),
        ),
      );
      const ticks = await page.evaluate(() => (window as unknown as { __ticks: number[] }).__ticks);
      // Each slice takes at most one narrower form: the count never jumps by more than the
      // slices the input ticker missed (in one task, a page's worth would jump at once).
      const jumps = ticks.slice(1).map((n, k) => n - ticks[k]!);
      answeredPartWay(ticks, 20, 8);
      expect(Math.max(...jumps)).toBeLessThanOrEqual(3);
      // And what the slices chose fits: no formula wider than its box but one that scrolls.
      const over = await page.evaluate(() =>
        [...document.querySelectorAll('perspective-lab')].flatMap((el) =>
          [...el.shadowRoot!.querySelectorAll<HTMLElement>('div.math')]
            .filter(
              (m) =>
                !m.querySelector('[data-parked]') &&
                m.clientWidth > 0 &&
                m.scrollWidth > m.clientWidth + 1 &&
                !m.classList.contains('scrolls'),
            )
            .map((m) => m.dataset.readout ?? m.textContent!.slice(0, 40)),
        ),
      );
      expect(over).toEqual([]);
      expect(a.errors).toEqual([]);
    } finally {
      await a.close();
    }
  });
});

describe('a 3-D view joining the page', () => {
  it('makes its pipelines in pieces that yield to the browser, then draws', async () => {
    const a = await article(browser, {
      // Side by side, so that every view is on the screen from the start.
      body: `<div style="display:grid;grid-template-columns:repeat(3,1fr);gap:8px">${[
        'gimbal',
        'rotation',
        'scene',
      ]
        .map((k) => `<perspective-lab panel="${k}"></perspective-lab>`)
        .join('')}</div>`,
      viewport: { width: 1500, height: 1000 },
      settle: false,
      before: (page) => inputTicks(page, 'pipelineSteps', 20_000),
    });
    try {
      const { page } = a;
      // Every view draws (each waits for its pipelines first, on this software rasteriser).
      await expect
        .poll(
          () =>
            page.evaluate(() =>
              [...document.querySelectorAll('perspective-lab')].every((el) =>
                el.shadowRoot?.querySelector('.view3d canvas[data-drawn]'),
              ),
            ),
          { timeout: 20_000 },
        )
        .toBe(true);
      const { ticks, software } = await page.evaluate(() => ({
        ticks: (window as unknown as { __ticks: number[] }).__ticks,
        software: (
          customElements.get('perspective-lab') as unknown as { debug(): { software: boolean } }
        ).debug().software,
      }));
      expect(software).toBe(true);
      // The gimbal alone draws 23 objects; each view's steps are a clear, each object, and all.
      // Input was answered between them: many counts were seen part way.
      answeredPartWay(ticks, 30, 5);
      expect(a.errors).toEqual([]);
    } finally {
      await a.close();
    }
  });
});

describe('a formula far from the screen', () => {
  it('keeps its MathML but not its HTML, in a box of its size, patched meanwhile and back unmoved before it is reached', async () => {
    const a = await article(browser, {
      body: `<perspective-lab panel="rotation" preset="eq9"></perspective-lab>
<div style="height:3000px"></div>
<perspective-lab id="far" panel="rotation" angles="45,30,18"></perspective-lab><p id="after">After.</p>`,
      viewport: { width: 1280, height: 800 },
      before: observeShifts,
    });
    try {
      const { page } = a;
      /** Each display formula of the far panel: parked or not, its height, its numbers in HTML and TeX. */
      const formulas = () =>
        page.evaluate(() => {
          const root = document.querySelector('#far')!.shadowRoot!;
          // Each number is a text node of its own in KaTeX's HTML: read apart, unsigned.
          const numbers = (t: string): string[] => t.match(/\d+\.\d+/g) ?? [];
          const texts = (e: Element): string => {
            const walker = document.createTreeWalker(e, NodeFilter.SHOW_TEXT);
            const out: string[] = [];
            for (let n = walker.nextNode(); n; n = walker.nextNode()) out.push(n.nodeValue ?? '');
            return out.join(' ');
          };
          return [...root.querySelectorAll<HTMLElement>('.katex-display')].map((d) => {
            const html = d.querySelector('.katex-html')!;
            return {
              parked: html.hasAttribute('data-parked'),
              height: d.getBoundingClientRect().height,
              html: html.hasAttribute('data-parked') ? [] : numbers(texts(html)),
              tex: numbers(d.querySelector('annotation')?.textContent ?? ''),
              mathml: d.querySelectorAll('.katex-mathml mn').length,
            };
          });
        });
      // Back to the top (the article was read to its end once, so every panel has drawn).
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.waitForFunction(
        () =>
          document.querySelector('#far')!.shadowRoot!.querySelectorAll('.katex-html[data-parked]')
            .length >= 3,
      );
      const far = await formulas();
      expect(far.filter((f) => f.parked).length).toBeGreaterThanOrEqual(3);
      // A screen reader and a search in the page still find every number: the MathML is there.
      for (const f of far) expect(f.mathml).toBeGreaterThan(0);
      const elements = await page.evaluate(
        () => document.querySelector('#far')!.shadowRoot!.querySelectorAll('*').length,
      );
      expect(elements).toBeLessThanOrEqual(800);
      const after = await page.evaluate(
        () => document.querySelector('#after')!.getBoundingClientRect().top,
      );
      // New numbers while parked: patched into the HTML off the page, or typeset anew.
      await page.evaluate(() =>
        (document.querySelector('#far') as unknown as { setState(x: unknown): void }).setState({
          angles: [-50, 20, 75],
        }),
      );
      await settled(page); // the readouts' pace: several beats, then stillness
      await page.evaluate(() => {
        const root = document.querySelector('#far')!.shadowRoot!;
        root.querySelector('.katex-display')!.scrollIntoView({ block: 'start' });
      });
      await page.waitForFunction(() => {
        const root = document.querySelector('#far')!.shadowRoot!;
        const first = root.querySelector('.katex-display .katex-html');
        return !!first && !first.hasAttribute('data-parked');
      });
      const near = await formulas();
      const shifted = await page.evaluate(() => {
        const w = window as unknown as { __cls: number; __shifts: string[] };
        return { cls: w.__cls, shifts: w.__shifts };
      });
      // Parking and coming back moved nothing: each formula the height it had parked.
      expect(shifted.cls, shifted.shifts.join('; ')).toBeLessThanOrEqual(0.001);
      const afterNow = await page.evaluate(
        () => document.querySelector('#after')!.getBoundingClientRect().top + window.scrollY,
      );
      expect(Math.abs(afterNow - after)).toBeLessThan(0.5);
      for (const [i, f] of near.entries()) {
        if (f.parked) continue;
        expect(Math.abs(f.height - far[i]!.height), `formula ${i}`).toBeLessThan(0.5);
        // What comes back shows the new numbers, as its TeX (and MathML) says (KaTeX's HTML
        // holds a matrix column by column: compared as sets of numbers).
        expect([...f.html].sort(), `formula ${i}`).toEqual([...f.tex].sort());
      }
      expect(near.filter((f) => !f.parked).length).toBeGreaterThanOrEqual(2);
      expect(near[0]!.tex).not.toEqual(far[0]!.tex);
      expect(a.errors).toEqual([]);
    } finally {
      await a.close();
    }
  });
});

describe('the lab’s parts not loaded yet', () => {
  it('are on the page with their headings, for find-in-page and a screen reader, and load when reached', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html',
      { width: 1280, height: 800 },
      false,
    );
    try {
      const parts = await page.evaluate(() => {
        const root = document.querySelector('perspective-lab')!.shadowRoot!;
        return [...root.querySelectorAll('.part')].map((p) => ({
          part: p.getAttribute('data-part'),
          busy: p.hasAttribute('aria-busy'),
          headings: [...p.querySelectorAll('h2, h3')].map((h) => h.textContent),
          height: Math.round(p.getBoundingClientRect().height),
        }));
      });
      const picture = parts.find((p) => p.part === 'picture')!;
      expect(picture.busy).toBe(true);
      expect(picture.headings).toContain('The picture plane (§2, §4)');
      expect(picture.headings).toContain('Table 1, live: the top of the blue box');
      // Its final height already (thousands of pixels), not a loading line's.
      expect(picture.height).toBeGreaterThan(2500);
      const camera = parts.find((p) => p.part === 'camera')!;
      expect(camera.busy).toBe(true);
      expect(camera.headings).toContain('The vanishing points (Eq 3), in least squares');
      // Reached (as find-in-page scrolls to a match), it loads.
      await page.evaluate(() => {
        const root = document.querySelector('perspective-lab')!.shadowRoot!;
        const heading = [...root.querySelectorAll('[data-part="picture"] h3')].find(
          (h) => h.textContent === 'Table 1, live: the top of the blue box',
        )!;
        heading.scrollIntoView({ block: 'center' });
      });
      await page.waitForFunction(() => {
        const part = document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelector('[data-part="picture"]')!;
        return !part.hasAttribute('aria-busy') && !!part.querySelector('[data-readout="table1"]');
      });
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });
});

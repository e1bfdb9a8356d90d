/**
 * Classroom use: the guided tour through W1–W15 and presentation mode, driven from the keyboard.
 */
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { openPage, readoutTex, shot, useBrowser, whenLoaded } from './browser';
import type { LabState } from '../../src/state';
import { TOUR } from '../../src/app/tour';
import { PANEL_NAMES } from '../../src/state';
import { labState, settled } from './helpers';
import { findOverflow, offSlide } from './overflow';

let browser: Browser;
useBrowser((b) => (browser = b));

/** The state each step's own link gives on a fresh load, by step: the step menu must give the same. */
const fresh = new Map<string, LabState>();

/** The lab's parts shown (a slide shows one; out of presentation, all eight). */
const shownParts = (page: Page): Promise<(string | null)[]> =>
  page.evaluate(() =>
    [...document.querySelector('perspective-lab')!.shadowRoot!.querySelectorAll('.part')]
      .filter((p) => getComputedStyle(p).display !== 'none')
      .map((p) => p.getAttribute('data-part')),
  );

describe('the guided tour', () => {
  it('steps through W1–W15 and §1’s steps with the keyboard, loading each preset and pointing at it', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html');
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.airy-panel'),
    );
    const seen: string[] = [];
    for (let i = 0; i < TOUR.length; i++) {
      await page.keyboard.press('ArrowRight');
      await settled(page);
      const step = await page.locator('#tour').getAttribute('data-step');
      seen.push(step!);
      const pointed = await page.evaluate(
        () =>
          document.querySelector('perspective-lab')!.shadowRoot!.querySelectorAll('.spotlight')
            .length,
      );
      expect(pointed, `${step} points at something`).toBe(1);
      if (step === 'W1') expect((await labState(page)).scene).toBe('boxes');
      if (step === 'W3') {
        expect((await labState(page)).pitch).toBe(30);
        // Eq 5 per corner: the turned corner (1.866, −0.518, 4.90) is on screen (W3).
        await expect
          .poll(() =>
            page.locator('perspective-lab table.table1 tr[data-corner="blue-2"]').innerText(),
          )
          .toMatch(/1\.866\s+−1\.000\s+4\.500\s+1\.866\s+−0\.518\s+4\.897\s+0\.381\s+−0\.106/);
      }
      if (step === 'W4')
        expect(await page.locator('perspective-lab [data-box="green"]').innerText()).toMatch(
          /green: a 2 m × 1 m top at y = 1, 1\.5 m tall, square to the view/,
        );
      if (step === 'W11')
        // The quarter turns one after the other, with the intermediate (0, 0, −1, 0).
        expect(await readoutTex(page, 'quat-chain')).toContain(
          'q_1\\,\\left(0.000,\\ 0.000,\\ 0.000,\\ 1.000\\right)\\,q_1^{*} &= \\left(0.000,\\ 0.000,\\ -1.000,\\ 0.000\\right)',
        );
      // The tour card stays in view at every step (fixed, not sticky).
      const card = (await page.locator('#tour').boundingBox())!;
      expect(card.y, `${step}: the card's top`).toBeGreaterThanOrEqual(0);
      expect(card.y + card.height, `${step}: the card's bottom`).toBeLessThanOrEqual(900 + 0.5);
      if (step === 'W6')
        expect(await readoutTex(page, 'matrix')).toContain('0.612 & -0.612 & 0.500');
      if (step === 'W10') expect((await labState(page)).mode).toBe('axis');
      if (step === 'W5') {
        // Space plays the step: the next stage of Fig 8's construction.
        await page.keyboard.press(' ');
        expect(
          await page.evaluate(
            () =>
              !!document
                .querySelector('perspective-lab')!
                .shadowRoot!.querySelector('[data-fig8-step="1"]'),
          ),
        ).toBe(true);
      }
      if (step === 'W15') {
        expect(await page.locator('#tour [data-tour="text"]').textContent()).toMatch(/tan α/);
        // Appendix 1 in full: tan α, A1.2 and A1.3 with their numbers, for a, b, y0, z0 typed in.
        const tex = await readoutTex(page, 'appendix1');
        expect(tex).toContain('= 0.3062'); // tan α = 1.2/√(16 − 0.64)
        expect(tex).toContain('\\text{A1.2}');
        expect(tex).toContain('\\text{A1.3}');
        await page.locator('perspective-lab [data-field="appendix1-a"]').fill('0.8');
        await expect
          .poll(() => readoutTex(page, 'appendix1'))
          .toContain(
            '\\tan\\alpha = \\frac{a}{\\sqrt{z_0^2 - b^2}} = \\frac{0.8000}{\\sqrt{4.0000^2 - 0.8000^2}} = 0.2041',
          );
      }
      if (step === 'W15')
        // Focus left the field typed into: the tour's keys are the tour's again.
        await page.evaluate(() =>
          (
            document.querySelector('perspective-lab')!.shadowRoot!
              .activeElement as HTMLElement | null
          )?.blur(),
        );
      if (step === 'conics')
        // §1's projective steps: the eye's plane cuts the board's circle (note 13).
        await expect
          .poll(() => page.locator('perspective-lab [data-readout="conic-kind"]').textContent())
          .toMatch(/is a hyperbola/);
    }
    expect(seen).toEqual(TOUR.map((step) => step.id));
    expect(new URL(page.url()).hash).toBe(`#tour=${TOUR.at(-1)!.id}`);
    await page.keyboard.press('ArrowLeft');
    expect(await page.locator('#tour').getAttribute('data-step')).toBe(TOUR.at(-2)!.id);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('keys typed into a field are not taken by the tour', async () => {
    const { page, context } = await openPage(browser, 'index.html#tour=W6');
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.panel'),
    );
    expect(await page.locator('#tour').getAttribute('data-step')).toBe('W6');
    const field = page.locator('perspective-lab [data-field="angles-0"]').first();
    await field.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('p');
    expect(await page.locator('#tour').getAttribute('data-step')).toBe('W6');
    expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(false);
    await context.close();
  });
});

describe('presentation mode', () => {
  it('P presents: large type and thick lines; Esc leaves', async () => {
    const { page, context } = await openPage(browser, 'index.html?preset=table1');
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.panel'),
    );
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { whenLoaded(): Promise<void> }
      ).whenLoaded(),
    );
    const size = () =>
      page.evaluate(
        () =>
          getComputedStyle(
            document.querySelector('perspective-lab')!.shadowRoot!.querySelector('.shell')!,
          ).fontSize,
      );
    const stroke = () =>
      page.evaluate(
        () =>
          getComputedStyle(
            document
              .querySelector('perspective-lab')!
              .shadowRoot!.querySelector('.picture-svg .scene-lines path')!,
          ).strokeWidth,
      );
    const before = [await size(), await stroke()];
    await page.keyboard.press('p');
    expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(true);
    expect(await page.locator('perspective-lab').getAttribute('present')).toBe('');
    expect(parseFloat(await size())).toBeGreaterThan(parseFloat(before[0]!));
    expect(parseFloat(await stroke())).toBeGreaterThan(parseFloat(before[1]!));
    await page.screenshot({ path: shot('present') });
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(false);
    await context.close();
  });

  // At 1280 × 720 the same checks are made on each step's own link (below): here the steps
  // are reached with the arrow key in one presentation, on a projector's screen.
  it.each([[1920, 1080]])(
    'presents each step as a slide: its panel beside its text, every formula unclipped at %i × %i',
    async (width, height) => {
      const { page, context, errors } = await openPage(browser, 'index.html#tour=W1', {
        width,
        height,
      });
      await page.keyboard.press('p');
      for (let i = 0; i < TOUR.length; i++) {
        if (i) await page.keyboard.press('ArrowRight');
        await settled(page);
        const step = await page.locator('#tour').getAttribute('data-step');
        const parts = await shownParts(page);
        expect(parts, `${step}: one panel on the slide`).toHaveLength(1);
        expect(
          await page.evaluate(findOverflow, 'perspective-lab'),
          `${step}: nothing clipped`,
        ).toEqual([]);
        // The slide shows what the step points at (entered at W1 and pressed P, too).
        await expect
          .poll(
            () =>
              page.evaluate(() => {
                const r = document
                  .querySelector('perspective-lab')!
                  .shadowRoot!.querySelector('.spotlight')
                  ?.getBoundingClientRect();
                return !!r && r.bottom > 0 && r.top < innerHeight && r.height > 0;
              }),
            { message: `${step}: its target on the screen` },
          )
          .toBe(true);
        // It fits the screen: nothing of it outside, nothing scrolling (the slide is drawn
        // smaller if need be, once its formulas are typeset and its figures drawn).
        await expect
          .poll(() => page.evaluate(offSlide, 'perspective-lab'), {
            message: `${step}: the slide fits ${width} × ${height}`,
            timeout: 10_000,
          })
          .toEqual([]);
        // The step's text is beside the panel, not over it.
        const card = (await page.locator('#tour').boundingBox())!;
        const lab = (await page.locator('perspective-lab').boundingBox())!;
        expect(card.x, step!).toBeGreaterThanOrEqual(lab.x + lab.width - 1);
        expect(card.height, step!).toBeCloseTo(height, 0);
        if (step === 'W6' || step === 'W5')
          await page.screenshot({ path: shot(`slide-${step}-${width}x${height}`) });
      }
      await page.keyboard.press('Escape');
      // Every part of the lab again: each panel once.
      expect((await shownParts(page)).length).toBe(PANEL_NAMES.length - 1);
      // The index goes straight to a step.
      await page.locator('#tour [data-tour="index"]').selectOption({ index: 12 });
      expect(await page.locator('#tour').getAttribute('data-step')).toBe('W12');
      expect(errors).toEqual([]);
      await context.close();
    },
    // Fifteen steps on one page: a busy 2-core machine takes up to three times as long.
    120_000,
  );
});

describe('slides entered by their own links', () => {
  // Five or six steps a test, each a fresh page load of its own link: about 3 s a step on an
  // idle 2-core machine, so a busy one has room. Each slide is checked as the arrow-key
  // presentation above checks its own at 1920 × 1080.
  const groups = [TOUR.slice(0, 5), TOUR.slice(5, 10), TOUR.slice(10)].map((g) =>
    g.map((step) => step.id),
  );
  it.each(groups.map((ids) => [ids[0]!, ids[ids.length - 1]!, ids] as const))(
    'steps %s–%s, each opened at its #tour= link and presented, fit 1280 × 720 without scrolling',
    async (_first, _last, ids) => {
      const { page, context, errors } = await openPage(browser, `index.html#tour=${ids[0]}`, {
        width: 1280,
        height: 720,
      });
      for (const [k, id] of ids.entries()) {
        if (k > 0) {
          // A fresh load of the step's own link (a hash change alone would not reload the page).
          const url = page.url().replace(/#tour=\w+/, `#tour=${id}`);
          await page.goto('about:blank');
          await page.goto(url);
        }
        await expect.poll(() => page.locator('#tour').getAttribute('data-step')).toBe(id);
        fresh.set(id, await labState(page));
        await page.keyboard.press('p');
        await expect.poll(() => page.locator('#tour').getAttribute('data-step')).toBe(id);
        await expect
          .poll(
            () =>
              page.evaluate(() => {
                const r = document
                  .querySelector('perspective-lab')!
                  .shadowRoot!.querySelector('.part.slide .spotlight')
                  ?.getBoundingClientRect();
                return !!r && r.top >= 0 && r.bottom <= innerHeight;
              }),
            { message: `${id}: its target on the slide`, timeout: 15_000 },
          )
          .toBe(true);
        await expect
          .poll(() => page.evaluate(offSlide, 'perspective-lab'), {
            message: `${id}: the slide fits`,
            timeout: 10_000,
          })
          .toEqual([]);
        // Nothing else of the lab: one part, and of it the step's target and what it names.
        expect((await shownParts(page)).length).toBe(1);
        expect(
          await page.evaluate(findOverflow, 'perspective-lab'),
          `${id}: nothing clipped`,
        ).toEqual([]);
        // The step's text is beside the panel, not over it, the screen's height.
        const card = (await page.locator('#tour').boundingBox())!;
        const lab = (await page.locator('perspective-lab').boundingBox())!;
        expect(card.x, id).toBeGreaterThanOrEqual(lab.x + lab.width - 1);
        expect(card.height, id).toBeCloseTo(720, 0);
        if (id === 'W5') {
          // Fig 8's picture shows, dashed, the ellipse its steps build, from step 0.
          expect(
            await page.locator('perspective-lab svg[data-fig8-panel="C"] [data-fig8-goal]').count(),
          ).toBe(1);
          await page.screenshot({ path: shot('slide-W5-direct') });
        }
        await page.keyboard.press('Escape');
      }
      expect(errors).toEqual([]);
      await context.close();
    },
    120_000,
  );

  it('shows each step as its own link does, reached from any other by the step menu', async () => {
    // What a fresh link to each step shows: kept by the tests above, which load every step's
    // own link; loaded here for any they did not (a run of this test alone).
    const ids = TOUR.map((step) => step.id);
    for (const id of ids.filter((i) => !fresh.has(i))) {
      const { page, context } = await openPage(
        browser,
        `index.html#tour=${id}`,
        { width: 1280, height: 800 },
        false,
      );
      fresh.set(id, await labState(page));
      await context.close();
    }
    // The steps in a teacher's own order (W14's 160° before W3's boxes among them).
    const order = [
      'W14',
      'W3',
      'W9',
      'W1',
      'W15',
      'maps',
      'W7',
      'W5',
      'W12',
      'W2',
      'W11',
      'W6',
    ].concat(['W13', 'W4', 'W10', 'W8', 'maps', 'W14', 'W1']);
    const { page, context, errors } = await openPage(
      browser,
      'index.html',
      { width: 1280, height: 800 },
      false,
    );
    for (const id of order) {
      const n = TOUR.findIndex((step) => step.id === id) + 1;
      await page.locator('#tour [data-tour="index"]').selectOption({ index: n });
      expect(await page.locator('#tour').getAttribute('data-step')).toBe(id);
      expect(await labState(page), id).toEqual(fresh.get(id));
    }
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('the picture on a teacher’s screen (issue 26, item 12)', () => {
  it('fits the height the card leaves at 1280 × 720, and frames the whole of Fig 6', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html?preset=table1', {
      width: 1280,
      height: 720,
    });
    const svg = page.locator('perspective-lab .picture-panel .picture-wrap > svg');
    // The link opens at the picture's part; the picture, with its heading, above the card.
    await expect
      .poll(
        async () => {
          const box = await svg.boundingBox();
          const card = await page.locator('#tour').boundingBox();
          return !!box && !!card && box.y >= 0 && box.y + box.height <= card.y + 1;
        },
        { timeout: 15_000 },
      )
      .toBe(true);
    const box = (await svg.boundingBox())!;
    expect(box.width / box.height).toBeCloseTo(4 / 3, 2);
    // Every line of the three boxes inside the picture: the red box's top too (v = 2.5/3).
    const outside = await page.evaluate(() => {
      const root = document.querySelector('perspective-lab')!.shadowRoot!;
      const picture = root.querySelector<SVGSVGElement>('.picture-wrap > svg')!;
      const frame = picture.getBoundingClientRect();
      const lines = [...picture.querySelectorAll<SVGPathElement>('.scene-lines path')];
      if (lines.length < 3) return -1; // the three boxes not drawn
      return lines
        .map((p) => p.getBoundingClientRect())
        .filter(
          (r) =>
            r.width + r.height > 0 &&
            (r.top < frame.top ||
              r.bottom > frame.bottom ||
              r.left < frame.left ||
              r.right > frame.right),
        ).length;
    });
    expect(outside).toBe(0);
    expect(await labState(page)).toMatchObject({ fov: 100 });
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('links and the tour card', () => {
  it('a link with a preset opens at its part, and the address names the part on screen', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?preset=table1',
      { width: 1280, height: 800 },
      false,
    );
    const top = (part: string) =>
      page.evaluate(
        (p) =>
          document
            .querySelector('perspective-lab')!
            .shadowRoot!.querySelector(`.part[data-part="${p}"]`)!
            .getBoundingClientRect().top,
        part,
      );
    // Table 1 is in the picture part, three screens down: the link opens there.
    await expect.poll(() => top('picture')).toBeLessThan(5);
    expect(await top('picture')).toBeGreaterThan(-5);
    // (Once the parts near it have loaded: the picture fits the screen in index.html, so its
    // part may end shorter than the height reserved for it, which is an embed's.)
    await whenLoaded(page);
    // Scrolled to the camera part, the address bar's link says so …
    await page.evaluate(() =>
      document
        .querySelector('perspective-lab')!
        .shadowRoot!.querySelector('.part[data-part="camera"]')!
        .scrollIntoView({ block: 'start' }),
    );
    await expect.poll(() => new URL(page.url()).hash).toBe('#part=camera');
    // … and a fresh page of that link opens at the camera part.
    const again = await context.newPage();
    await again.goto(page.url());
    await expect
      .poll(() =>
        again.evaluate(
          () =>
            document
              .querySelector('perspective-lab')!
              .shadowRoot!.querySelector('.part[data-part="camera"]')!
              .getBoundingClientRect().top,
        ),
      )
      .toBeLessThan(5);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('the card starts folded to a small bar, unfolds with the tour, folds again on request', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html',
      { width: 390, height: 844 },
      false,
    );
    const card = page.locator('#tour');
    const height = async () => (await card.boundingBox())!.height;
    const folded = await height();
    expect(folded).toBeLessThan(844 * 0.1);
    // Folded on a phone, the list of steps has the bar's look and the room the title leaves.
    const list = await page.evaluate(() => {
      const select = document.querySelector('#tour select')!;
      const next = document.querySelector('#tour [data-tour="next"]')!;
      return {
        look: getComputedStyle(select).backgroundColor,
        buttons: getComputedStyle(next).backgroundColor,
        width: select.getBoundingClientRect().width,
      };
    });
    expect(list.look).toBe(list.buttons);
    expect(list.width).toBeGreaterThan(140);
    await card.locator('[data-tour="next"]').click();
    expect(await card.getAttribute('data-step')).toBe('W1');
    const unfolded = await height();
    expect(unfolded).toBeGreaterThan(folded);
    await card.locator('[data-tour="fold"]').click();
    expect(await card.locator('[data-tour="fold"]').getAttribute('aria-expanded')).toBe('false');
    expect(await height()).toBeLessThan(844 * 0.1);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('what the keyboard focuses is never under the card', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html',
      { width: 1280, height: 720 },
      false,
    );
    await page.locator('#tour [data-tour="next"]').click();
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    const hidden: string[] = [];
    for (let i = 0; i < 40; i++) {
      await page.keyboard.press('Tab');
      const where = await page.evaluate(() => {
        let a: Element | null = document.activeElement;
        while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
        if (!a || a.closest('#tour')) return null;
        const r = a.getBoundingClientRect();
        const card = document.getElementById('tour')!.getBoundingClientRect();
        return {
          name: `${a.tagName.toLowerCase()}[${a.getAttribute('data-field') ?? a.getAttribute('aria-label') ?? a.textContent?.trim().slice(0, 20)}]`,
          under: r.bottom > card.top + 1 && r.top < card.bottom,
        };
      });
      if (where?.under) hidden.push(where.name);
    }
    expect(hidden).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});

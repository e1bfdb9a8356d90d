/**
 * Fingers on a phone (issue 25): real touch input through the browser's pipeline (CDP
 * `Input.dispatchTouchEvent`) on a Pixel 7–sized screen. A swipe the page takes as a scroll
 * changes nothing in any panel; sideways drags turn and orbit; handles are grabbed by a fingertip
 * beside them; a pinch never orbits.
 */
import type { Browser, Locator, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { baseUrl, useBrowser, whenLoaded } from './browser';
import { pixels, differs, scrollStill, settled } from './helpers';
import type { Phone, Point } from './touch';
import { onPhone, onScreen, pinch, swipe, tap } from './touch';

let browser: Browser;
useBrowser((b) => (browser = b));

/** Every panel's state on the page, as text: what a reader's lesson is. */
const states = (page: Page): Promise<string> =>
  page.evaluate(() =>
    JSON.stringify(
      [...document.querySelectorAll('perspective-lab')].map(
        (el) => (el as unknown as { state: unknown }).state,
      ),
    ),
  );

const PHONE_HEIGHT = 915;

const scrollY = (page: Page): Promise<number> => page.evaluate(() => window.scrollY);

/** A page with room to scroll below its one panel, as an article has. */
const tallPage = (page: Page): Promise<void> =>
  page.evaluate(() => {
    const more = document.createElement('div');
    more.style.height = '3000px';
    document.body.append(more);
  });

/** Points of an element's box, as fractions of its width and height. */
async function pointsOf(
  locator: Locator,
  fractions: ReadonlyArray<readonly [number, number]>,
): Promise<Point[]> {
  await onScreen(locator);
  const box = (await locator.boundingBox())!;
  return fractions.map(([fx, fy]) => [box.x + box.width * fx, box.y + box.height * fy]);
}

/**
 * A reader's upward swipe from `from` (a 220 px flick, the page scrolling down under it), then
 * the page scrolled back: what the swipe changed.
 */
async function scrollFrom(
  phone: Phone,
  from: Point,
): Promise<{ scrolled: number; changed: boolean }> {
  const before = await states(phone.page);
  const y0 = await scrollY(phone.page);
  await swipe(phone, from, [from[0] + 6, from[1] - 220], 10);
  await scrollStill(phone.page);
  const scrolled = (await scrollY(phone.page)) - y0;
  const changed = (await states(phone.page)) !== before;
  return { scrolled, changed };
}

/**
 * Where a view's handles are (its canvas's `attribute`, CSS px), drawn afresh: `key` of the
 * state is nudged and put back, which draws the view with `data-want-anchors` set.
 */
async function anchors(
  page: Page,
  canvas: Locator,
  attribute: string,
  key: string,
): Promise<unknown> {
  await canvas.evaluate((c, name) => {
    (c as HTMLCanvasElement).dataset.wantAnchors = '';
    c.removeAttribute(name);
  }, attribute);
  await page.evaluate((k) => {
    const el = document.querySelector('perspective-lab') as unknown as {
      state: Record<string, unknown>;
      setState(p: unknown): void;
    };
    const was = el.state[k];
    const nudged = Array.isArray(was)
      ? [(was[0] as number) + 0.5, ...was.slice(1)]
      : (was as number) + 0.5;
    el.setState({ [k]: nudged });
    el.setState({ [k]: was });
  }, key);
  await canvas.evaluate(
    (c, name) =>
      new Promise<void>((resolve) => {
        const look = (): void =>
          c.getAttribute(name) ? resolve() : void requestAnimationFrame(look);
        look();
      }),
    attribute,
  );
  return JSON.parse((await canvas.getAttribute(attribute))!);
}

describe('a swipe the page takes as a scroll changes nothing', () => {
  const cases: Array<{ panel: string; at: string; label: string }> = [
    { panel: 'rotation&preset=eq9', at: '.view3d canvas:not(.copy)', label: 'the t' },
    { panel: 'gimbal', at: '.view3d canvas:not(.copy)', label: 'the gimbal' },
    { panel: 'scene', at: '.view3d canvas:not(.copy)', label: 'the scene' },
    { panel: 'compose', at: '.view3d canvas:not(.copy)', label: 'the sphere' },
    { panel: 'camera', at: '.camera-svg', label: 'the camera picture' },
    { panel: 'picture', at: '.picture-svg', label: 'the picture' },
    { panel: 'airy', at: 'svg[aria-label^="The perturbation"]', label: 'the h plot' },
  ];
  for (const c of cases) {
    it(`on ${c.label}, from anywhere in it`, async () => {
      await onPhone(browser, `index.html?panel=${c.panel}`, async (phone) => {
        await whenLoaded(phone.page);
        await tallPage(phone.page);
        const target = phone.page.locator(`perspective-lab ${c.at}`).first();
        const fractions = [
          [0.5, 0.5],
          [0.25, 0.3],
          [0.75, 0.3],
          [0.3, 0.75],
          [0.7, 0.8],
        ] as const;
        for (const f of fractions) {
          const [p] = await pointsOf(target, [f]);
          const { scrolled, changed } = await scrollFrom(phone, p!);
          expect(scrolled, `${c.label} at ${f.join(', ')}`).toBeGreaterThan(100);
          expect(changed, `${c.label} at ${f.join(', ')}`).toBe(false);
        }
      });
    });
  }

  it('on every slider’s track, anywhere along it, and on the embed demo’s views', async () => {
    await onPhone(browser, 'embed-demo.html', async (phone) => {
      await whenLoaded(phone.page);
      const sliders = phone.page.locator('perspective-lab .slider-wrap');
      const n = await sliders.count();
      expect(n).toBeGreaterThanOrEqual(8);
      // Every third slider (of every panel kind on the page), each at a place of its own along
      // its track, and every fourth view.
      for (let i = 0; i < n; i += 3) {
        const slider = sliders.nth(i);
        if (!(await slider.isVisible())) continue;
        const [p] = await pointsOf(slider, [[0.1 + 0.8 * ((i * 0.37) % 1), 0.5]]);
        const { scrolled, changed } = await scrollFrom(phone, p!);
        expect(scrolled, `slider ${i}`).toBeGreaterThan(100);
        expect(changed, `slider ${i}`).toBe(false);
      }
      const views = phone.page.locator('perspective-lab .view3d canvas:not(.copy)');
      for (let i = 0; i < (await views.count()); i += 4) {
        const [p] = await pointsOf(views.nth(i), [[0.5, 0.5]]);
        const { scrolled, changed } = await scrollFrom(phone, p!);
        expect(scrolled, `view ${i}`).toBeGreaterThan(100);
        expect(changed, `view ${i}`).toBe(false);
      }
    });
  });
});

describe('a finger that means the panel', () => {
  it('turns the t by a sideways drag, orbits beside it, and the page stays', async () => {
    await onPhone(browser, 'index.html?panel=rotation&preset=eq9', async (phone) => {
      await whenLoaded(phone.page);
      const canvas = phone.page.locator('perspective-lab .view3d canvas:not(.copy)').first();
      const [centre, corner] = await pointsOf(canvas, [
        [0.5, 0.5],
        [0.06, 0.08],
      ]);
      const y0 = await scrollY(phone.page);
      const before = await states(phone.page);
      await swipe(phone, centre!, [centre![0] + 90, centre![1] + 4]);
      expect(await scrollY(phone.page)).toBe(y0);
      const turned = await states(phone.page);
      expect(turned).not.toBe(before);
      // Beside the t the camera orbits: the picture changes, the lesson does not.
      const shown = await pixels(canvas);
      await swipe(phone, corner!, [corner![0] + 80, corner![1]]);
      expect(await states(phone.page)).toBe(turned);
      expect(differs(shown, await pixels(canvas))).toBe(true);
    });
  });

  it('shapes h on the airy plot by a sideways drag, and draws a camera line', async () => {
    for (const [panel, at] of [
      ['airy', 'svg[aria-label^="The perturbation"]'],
      ['camera', '.camera-svg'],
    ] as const) {
      await onPhone(browser, `index.html?panel=${panel}`, async (phone) => {
        await whenLoaded(phone.page);
        const [p] = await pointsOf(phone.page.locator(`perspective-lab ${at}`).first(), [
          [0.3, 0.3],
        ]);
        const before = await states(phone.page);
        await swipe(phone, p!, [p![0] + 100, p![1] + 20]);
        expect(await states(phone.page), panel).not.toBe(before);
      });
    }
  });

  it('moves a slider by its thumb dragged sideways, or by a tap on its track', async () => {
    await onPhone(browser, 'index.html?panel=rotation&preset=eq9', async (phone) => {
      await whenLoaded(phone.page);
      const slider = phone.page.locator('perspective-lab .slider-wrap').first();
      const input = slider.locator('input');
      const before = Number(await input.inputValue());
      const [left] = await pointsOf(slider, [[0.15, 0.5]]);
      await tap(phone, left!);
      await expect.poll(async () => Number(await input.inputValue())).toBeLessThan(before);
      const tapped = Number(await input.inputValue());
      const box = (await input.boundingBox())!;
      const min = Number(await input.getAttribute('min'));
      const max = Number(await input.getAttribute('max'));
      const thumb = box.x + 8 + ((tapped - min) / (max - min)) * (box.width - 16);
      const y = box.y + box.height / 2;
      await swipe(phone, [thumb + 6, y], [thumb + 6 + box.width * 0.3, y]);
      expect(Number(await input.inputValue())).toBeGreaterThan(tapped + (max - min) * 0.15);
    });
  });

  it('a tap on the picture shows what is under it, and it stays when the finger lifts', async () => {
    await onPhone(browser, 'index.html?panel=picture', async (phone) => {
      await whenLoaded(phone.page);
      const picture = phone.page.locator('perspective-lab .picture-svg').first();
      const readout = phone.page.locator('perspective-lab [data-readout="hover"]').first();
      expect((await readout.textContent())?.trim() ?? '').toBe('');
      const [p] = await pointsOf(picture, [[0.6, 0.4]]);
      await tap(phone, p!);
      await expect
        .poll(async () => (await readout.textContent()) ?? '', { timeout: 5000 })
        .toMatch(/θ|u, v/);
    });
  });

  it('grabs every handle 10 px from its centre, and drags P and Q over the sphere', async () => {
    const handles: Array<{
      panel: string;
      attribute: string;
      key: string;
      pick: (a: unknown) => Array<[string, Point]>;
    }> = [
      {
        panel: 'scene',
        attribute: 'data-handles',
        key: 'yaw',
        pick: (a) => Object.entries(a as Record<string, Point>),
      },
      {
        panel: 'rotation&preset=eq9&mode=axis',
        attribute: 'data-axis-handle',
        key: 'angle',
        pick: (a) => [['axis', a as Point]],
      },
      {
        panel: 'compose',
        attribute: 'data-poles',
        key: 'p',
        pick: (a) =>
          Object.entries(a as Record<string, { x: number; y: number }>).map(([k, v]) => [
            k,
            [v.x, v.y] as Point,
          ]),
      },
    ];
    for (const h of handles) {
      await onPhone(browser, `index.html?panel=${h.panel}`, async (phone) => {
        await whenLoaded(phone.page);
        const canvas = phone.page.locator('perspective-lab .view3d canvas:not(.copy)').first();
        await onScreen(canvas);
        for (const [name, at] of h.pick(await anchors(phone.page, canvas, h.attribute, h.key))) {
          for (const [dx, dy] of [
            [10, 0],
            [0, -10],
          ] as const) {
            const box = (await canvas.boundingBox())!;
            const from: Point = [box.x + at[0] + dx, box.y + at[1] + dy];
            const before = await states(phone.page);
            await swipe(phone, from, [from[0] + 40, from[1] + 6]);
            expect(await states(phone.page), `${h.panel}: ${name} by ${dx}, ${dy}`).not.toBe(
              before,
            );
            // Back where it was, for the next press: the keys that changed, as they were.
            await phone.page.evaluate((s) => {
              const el = document.querySelector('perspective-lab') as unknown as {
                state: Record<string, unknown>;
                setState(p: unknown): void;
              };
              const was = (JSON.parse(s) as Array<Record<string, unknown>>)[0]!;
              // Of the rotation, only the mode's own keys: the others follow from them.
              const follow: Record<string, string[]> = {
                euler: ['quat', 'axis', 'angle'],
                axis: ['quat', 'angles'],
                quat: ['angles', 'axis', 'angle'],
              };
              const changed = Object.keys(was).filter(
                (k) =>
                  JSON.stringify(was[k]) !== JSON.stringify(el.state[k]) &&
                  !follow[was.mode as string]!.includes(k),
              );
              el.setState(Object.fromEntries(changed.map((k) => [k, was[k]])));
            }, before);
            expect(await states(phone.page)).toBe(before);
            await anchors(phone.page, canvas, h.attribute, h.key);
          }
        }
      });
    }
  });

  it('a pinch zooms the view and never orbits or changes the lesson; on a plot it changes nothing', async () => {
    for (const [panel, at] of [
      ['rotation&preset=eq9', '.view3d canvas:not(.copy)'],
      ['gimbal', '.view3d canvas:not(.copy)'],
      ['airy', 'svg[aria-label^="The perturbation"]'],
      ['camera', '.camera-svg'],
    ] as const) {
      await onPhone(browser, `index.html?panel=${panel}`, async (phone) => {
        await whenLoaded(phone.page);
        const target = phone.page.locator(`perspective-lab ${at}`).first();
        const [centre] = await pointsOf(target, [[0.5, 0.5]]);
        const before = await states(phone.page);
        const shown = await pixels(target);
        const y0 = await scrollY(phone.page);
        await pinch(phone, centre!, 60, 180);
        await scrollStill(phone.page);
        await settled(phone.page);
        expect(await states(phone.page), panel).toBe(before);
        // A 3-D view came nearer (its picture changed, the page neither scrolled nor zoomed).
        if (at.includes('view3d')) {
          expect(differs(shown, await pixels(target)), panel).toBe(true);
          expect(await scrollY(phone.page)).toBe(y0);
          expect(await phone.page.evaluate(() => visualViewport?.scale ?? 1)).toBe(1);
        }
      });
    }
  });
});

/**
 * Every visible control of the page and its panels smaller than `min` CSS px across (its target:
 * a checkbox's label, a slider's wrapper), as "what: w × h".
 */
async function smallTargets(page: Page, min: number): Promise<string[]> {
  return page.evaluate((least) => {
    const out: string[] = [];
    const roots: Array<Document | ShadowRoot> = [document];
    for (const el of document.querySelectorAll('perspective-lab'))
      if (el.shadowRoot) roots.push(el.shadowRoot);
    const selector =
      'a[href], button, input, select, textarea, summary, [tabindex]:not([tabindex="-1"]), [role="button"]';
    for (const root of roots) {
      for (const el of root.querySelectorAll<HTMLElement>(selector)) {
        if (el.closest('.visually-hidden, [hidden], [inert]')) continue;
        if (el.matches('canvas')) continue; // the views themselves: hundreds of px
        const style = getComputedStyle(el);
        if (style.visibility === 'hidden' || style.display === 'none') continue;
        // The box a finger hits: the label a checkbox sits in, the wrapper a slider lets through.
        const target =
          (el.matches('input[type="checkbox"], input[type="radio"]') &&
            ((el as HTMLInputElement).labels?.[0] ?? null)) ||
          (style.pointerEvents === 'none' && el.parentElement) ||
          el;
        const r = target.getBoundingClientRect();
        if (r.width === 0 && r.height === 0) continue;
        // Inline links in running text are exempt (WCAG 2.5.8), as is what is scrolled away.
        if (el.matches('a') && getComputedStyle(el).display === 'inline') continue;
        // The quaternion group's 64 products must be seen at once: in a phone's column its
        // cells are as wide as nine columns allow (at least 24 px, WCAG's minimum), 44 px tall.
        const across = el.closest('table.cayley') ? Math.min(least, 24) : least;
        if (r.width < across - 0.5 || r.height < least - 0.5) {
          const name =
            el.getAttribute('data-field') ??
            el.getAttribute('aria-label') ??
            el.textContent?.trim().slice(0, 24) ??
            '';
          out.push(
            `${el.tagName.toLowerCase()} ${name}: ${r.width.toFixed(1)} × ${r.height.toFixed(1)}`,
          );
        }
      }
    }
    return out;
  }, min);
}

describe('targets for fingers', () => {
  it('no control under 44 px on a touch screen, none under 24 px with a mouse', async () => {
    for (const path of ['index.html', 'embed-demo.html']) {
      await onPhone(browser, path, async (phone) => {
        await whenLoaded(phone.page);
        expect(await smallTargets(phone.page, 44), `${path} by touch`).toEqual([]);
      });
      const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
      try {
        const page = await context.newPage();
        await page.goto(new URL(path, baseUrl()).href);
        await whenLoaded(page);
        expect(await smallTargets(page, 24), `${path} by mouse`).toEqual([]);
      } finally {
        await context.close();
      }
    }
  });
});

/**
 * Every piece of visible text on the page and in its panels drawn under `min` CSS px, as
 * "where: text (size)": HTML text by its font size, SVG text by its font size times the
 * drawing's scale on screen. KaTeX's formulas are measured as the formula's base size (their
 * sub- and superscripts are smaller by design, as in print).
 */
async function smallText(page: Page, min: number): Promise<string[]> {
  return page.evaluate((least) => {
    const out = new Set<string>();
    const roots: Array<Document | ShadowRoot> = [document];
    for (const el of document.querySelectorAll('perspective-lab'))
      if (el.shadowRoot) roots.push(el.shadowRoot);
    for (const root of roots) {
      const walker = document.createTreeWalker(
        root instanceof Document ? root.body : root,
        NodeFilter.SHOW_TEXT,
      );
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const text = n.textContent?.replace(/[\s\u200b]+/g, ' ').trim();
        const el = n.parentElement;
        if (!text || !el) continue;
        // A formula's scripts and fractions are set smaller by design, as in print.
        if (
          el.closest(
            '.katex-mathml, .katex [class*="reset-size"], .katex .msupsub, .katex .mfrac, .visually-hidden, [hidden], title, style, script',
          )
        )
          continue;
        const box = el.getBoundingClientRect();
        if (box.width === 0 || box.height === 0) continue;
        const style = getComputedStyle(el);
        if (style.visibility === 'hidden' || Number(style.opacity) === 0) continue;
        let size = parseFloat(style.fontSize);
        const svg = el instanceof SVGElement ? el.ownerSVGElement : null;
        if (svg) {
          const vb = svg.viewBox.baseVal;
          const shown = svg.getBoundingClientRect().width;
          if (vb && vb.width > 0 && shown > 0) size *= shown / vb.width;
        }
        if (size < least - 0.05)
          out.add(
            `${el.closest('[data-readout],[data-field],figure,table,svg,section')?.getAttribute('class') || el.tagName}: ${text.slice(0, 24)} (${size.toFixed(1)} px)`,
          );
      }
    }
    return [...out];
  }, min);
}

describe('legible on a phone', () => {
  it('no text under 12 px on the lab and the embed demo', async () => {
    for (const path of ['index.html', 'embed-demo.html']) {
      await onPhone(browser, path, async (phone) => {
        await whenLoaded(phone.page);
        expect(await smallText(phone.page, 12), path).toEqual([]);
      });
    }
  });
});

describe('the classroom on a phone', () => {
  for (const [orientation, viewport] of [
    ['upright', { width: 412, height: 915 }],
    ['sideways', { width: 915, height: 412 }],
  ] as const)
    it(`presents on a phone held ${orientation}: the slide's panel wide, every button of the card in reach`, async () => {
      await onPhone(
        browser,
        'index.html#tour=W6',
        async (phone) => {
          await whenLoaded(phone.page);
          await tap(phone, await onScreen(phone.page.locator('#tour [data-tour="present"]')));
          await expect
            .poll(() => phone.page.evaluate(() => document.body.classList.contains('present')))
            .toBe(true);
          await settled(phone.page);
          await scrollStill(phone.page);
          for (let i = 0; i < 3; i++) {
            const step = await phone.page.locator('#tour').getAttribute('data-step');
            // Every control of the card is on the screen (none above its top edge).
            const controls = await phone.page.evaluate(() =>
              [...document.querySelectorAll('#tour button, #tour select')]
                .filter((b) => !(b as HTMLElement).hidden && getComputedStyle(b).display !== 'none')
                .map((b) => {
                  const r = b.getBoundingClientRect();
                  return { name: b.getAttribute('data-tour'), top: r.top, bottom: r.bottom };
                }),
            );
            for (const c of controls) {
              expect(c.top, `${step}: ${c.name}`).toBeGreaterThanOrEqual(0);
              expect(c.bottom, `${step}: ${c.name}`).toBeLessThanOrEqual(viewport.height + 0.5);
            }
            // The slide's panel has room: most of the width upright, beside the card sideways.
            const part = await phone.page.evaluate(() => {
              const p = [
                ...document.querySelector('perspective-lab')!.shadowRoot!.querySelectorAll('.part'),
              ].find((x) => getComputedStyle(x).display !== 'none')!;
              // The widest picture on the slide (what the slide hides measures 0).
              const views = [...p.querySelectorAll('canvas, svg, img')].map(
                (v) => v.getBoundingClientRect().width,
              );
              return { width: p.getBoundingClientRect().width, view: Math.max(0, ...views) };
            });
            const card = (await phone.page.locator('#tour').boundingBox())!;
            if (orientation === 'upright') {
              expect(part.width, step!).toBeGreaterThan(viewport.width * 0.9);
              expect(card.height, `${step}: the card's share of the screen`).toBeLessThan(
                viewport.height * 0.4,
              );
            } else {
              expect(part.width, step!).toBeGreaterThan(viewport.width * 0.55);
              expect(card.x, step!).toBeGreaterThan(viewport.width * 0.6);
            }
            expect(part.view, `${step}: its picture`).toBeGreaterThan(200);
            await tap(phone, await onScreen(phone.page.locator('#tour [data-tour="next"]')));
            await settled(phone.page);
            await scrollStill(phone.page);
          }
        },
        viewport,
      );
    });

  it('the card starts small, speaks of taps, and plays a step by a button', async () => {
    await onPhone(browser, 'index.html', async (phone) => {
      await whenLoaded(phone.page);
      const card = (await phone.page.locator('#tour').boundingBox())!;
      expect(card.height).toBeLessThan(PHONE_HEIGHT * 0.2);
      await tap(phone, await onScreen(phone.page.locator('#tour [data-tour="fold"]')));
      expect(await phone.page.locator('#tour [data-tour="text"]').textContent()).toContain('Tap');
      // W5 plays Fig 8's construction step by step: Space with a keyboard, Play by touch.
      await phone.page.locator('#tour [data-tour="index"]').selectOption({ index: 5 });
      const play = phone.page.locator('#tour [data-tour="play"]');
      expect(await play.isVisible()).toBe(true);
      const stepButton = phone.page.locator('perspective-lab [data-action="fig8-step"]');
      const before = await stepButton.textContent();
      await tap(phone, await onScreen(play));
      await expect.poll(() => stepButton.textContent()).not.toBe(before);
      // The end of the page is never under the card: scrolled to the end (again, while parts
      // that load on the way there still grow the page), the lab ends above the card's top.
      await expect
        .poll(
          () =>
            phone.page.evaluate(() => {
              window.scrollTo(0, document.documentElement.scrollHeight);
              const bottom = document
                .querySelector('perspective-lab')!
                .getBoundingClientRect().bottom;
              const top = document.querySelector('#tour')!.getBoundingClientRect().top;
              return bottom - top;
            }),
          { message: 'the lab’s end above the card', timeout: 15_000 },
        )
        .toBeLessThanOrEqual(1);
    });
  });
});

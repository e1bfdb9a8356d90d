/**
 * Every formula the panels typeset is valid TeX: KaTeX marks a formula it cannot parse with
 * `.katex-error` (red source text). Open every panel with every preset and find none.
 */
import { describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { openPage, useBrowser } from './browser';
import { PRESET_NAMES } from '../../src/state';

let browser: Browser;
useBrowser((b) => (browser = b));

describe('formulas', () => {
  it('no panel shows a KaTeX error for any preset', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html');
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.katex'),
    );
    const bad: string[] = [];
    for (const preset of PRESET_NAMES) {
      for (const extra of [{}, { frame: 'intrinsic', order: 'ZXZ' }]) {
        await page.evaluate(
          ([p, e]) =>
            (
              document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
            ).setState({ preset: p, ...e }),
          [preset, extra] as const,
        );
        const found = await page.evaluate(() =>
          [
            ...document
              .querySelector('perspective-lab')!
              .shadowRoot!.querySelectorAll('.katex-error'),
          ].map((e) => e.getAttribute('title') ?? e.textContent ?? ''),
        );
        bad.push(...found.map((f) => `${preset}: ${f}`));
      }
    }
    expect(bad).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('a change of numbers alone is patched in place, a change of sign is typeset again, and either shows what a fresh page typesets', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    const read = (p: typeof page) =>
      p.evaluate(() => {
        const r = document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelector('[data-readout="matrix"]')!;
        const k = r.querySelector('.katex') as (Element & { __mark?: boolean }) | null;
        return {
          marked: !!k?.__mark,
          pending: r.hasAttribute('data-pending'),
          html: r.querySelector('.katex-html')?.textContent ?? '',
          mathml: r.querySelector('.katex-mathml math')?.textContent ?? '',
        };
      });
    const mark = () =>
      page.evaluate(() => {
        const k = document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelector('[data-readout="matrix"] .katex') as Element & {
          __mark?: boolean;
        };
        k.__mark = true;
      });
    const set = (angles: string) =>
      page.evaluate(
        (a) =>
          (
            document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
          ).setState({ angles: a }),
        angles,
      );
    const fresh = async (angles: string) => {
      const other = await context.newPage();
      await other.goto(page.url().replace(/angles=[^&]*/, `angles=${angles}`));
      await other.waitForFunction(
        () =>
          !!document
            .querySelector('perspective-lab')
            ?.shadowRoot?.querySelector('[data-readout="matrix"] .katex'),
      );
      const got = await read(other);
      await other.close();
      return got;
    };
    // Once KaTeX's fonts are in (their arrival typesets every formula again, to measure it).
    await page.evaluate(() => document.fonts.ready.then(() => undefined));
    await page.waitForTimeout(400);
    await mark();
    // 18° → 19° about x: the same signs and digit counts, so the numbers are patched.
    await set('45,30,19');
    await expect.poll(async () => (await read(page)).pending).toBe(false);
    const patched = await read(page);
    expect(patched.marked).toBe(true);
    expect(patched.html).toContain('19');
    expect(patched.mathml).toContain('0.326'); // sin 19°
    await expect.poll(() => new URL(page.url()).searchParams.get('angles')).toBe('45,30,19');
    const expected = await fresh('45,30,19');
    expect(patched.html).toBe(expected.html);
    expect(patched.mathml).toBe(expected.mathml);
    // −45° about z: signs change, the spacing of a minus with them: typeset again.
    await set('-45,30,19');
    await expect.poll(async () => (await read(page)).pending).toBe(false);
    const again = await read(page);
    expect(again.marked).toBe(false);
    expect(again.html).toBe((await fresh('-45,30,19')).html);
    expect(errors).toEqual([]);
    await context.close();
  });
});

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
});

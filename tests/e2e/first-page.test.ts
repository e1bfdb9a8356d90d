/**
 * The first page in a real browser: Vite, TypeScript, the core, KaTeX and Chromium together.
 */
import { describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { openPage, readoutTex, shot, useBrowser } from './browser';

let browser: Browser;
useBrowser((b) => (browser = b));

describe('index.html', () => {
  it('shows the app and, typeset by KaTeX, the Eq 9 matrix with its axis and angle (W6)', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html');
    await expect.poll(() => page.title()).toBe('Perspective Lab');
    expect(await page.locator('h1').textContent()).toBe('Perspective Lab');
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.katex'),
    );
    const matrix = await readoutTex(page, 'matrix');
    // Eq 9 as printed (three decimals), computed live by the core.
    expect(matrix).toContain(
      '0.612 & -0.612 & 0.500 \\\\ 0.782 & 0.563 & -0.268 \\\\ -0.118 & 0.555 & 0.824',
    );
    const axis = await readoutTex(page, 'axis');
    expect(axis).toContain('0.475,\\ 0.357,\\ 0.805');
    expect(axis).toContain('60.025^\\circ');
    expect(axis).toContain('1.99926');
    // KaTeX really rendered (glyph boxes with size), with its fonts loaded.
    const box = await page.locator('perspective-lab').evaluate((el) => {
      const k = el.shadowRoot!.querySelector('[data-readout="matrix"] .katex-html') as HTMLElement;
      const r = k.getBoundingClientRect();
      return {
        w: r.width,
        h: r.height,
        fonts: [...document.fonts].filter(
          (f) => f.family.includes('KaTeX') && f.status === 'loaded',
        ).length,
      };
    });
    expect(box.w).toBeGreaterThan(200);
    expect(box.h).toBeGreaterThan(40);
    expect(box.fonts).toBeGreaterThan(0);
    // The state and the derived values are reachable from the page, as the embed contract says.
    const derived = await page.evaluate(
      () =>
        (
          document.querySelector('perspective-lab') as unknown as {
            derived: { axisAngle: { angle: number } };
          }
        ).derived.axisAngle.angle,
    );
    expect(derived).toBeCloseTo(60.0246, 3);
    await page.screenshot({ path: shot('first-page-wide'), fullPage: true });
    expect(errors).toEqual([]);
    await context.close();
  });

  it('works on a phone-sized viewport', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html', {
      width: 390,
      height: 844,
    });
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.katex'),
    );
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    await page.screenshot({ path: shot('first-page-phone'), fullPage: true });
    expect(errors).toEqual([]);
    await context.close();
  });
});

/**
 * Panels at home in someone else's page (issue 11): laid out from their own width, themed,
 * isolated from the host's text styles. Each panel is embedded, as an article would, in columns
 * of 320, 374, 720, 1100 and 1400 px on a wide window (so only a container query can tell the column
 * is narrow) and nothing may stick out of its box or be clipped inside it.
 */
import { describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { article } from './article';
import { shot, useBrowser } from './browser';
import { findOverflow } from './overflow';

let browser: Browser;
useBrowser((b) => (browser = b));

const PANELS: readonly (readonly [string, string])[] = [
  ['rotation', 'preset="eq9"'],
  ['rotation', 'mode="axis" angle="180" axis="1,1,0"'],
  ['gimbal', 'angles="45,90,18"'],
  ['compose', 'preset="app2"'],
  ['q8', 'element="A3B" times="B" quat="1,2,3,4"'],
  ['scene', 'preset="table1"'],
  ['picture', 'preset="table1"'],
  ['picture', 'preset="fig23" fov="200"'],
  ['picture', 'scene="wheels"'],
  ['picture', 'preset="table1" stereo="parallel"'],
  ['scene', 'preset="fig7" stereo="anaglyph"'],
  ['airy', 'preset="table2"'],
  [
    'camera',
    'lines="x:0.25,-0.25,0.414672312,-0.2222222222;x:0.2545693136,-0.1863576716,0.1027532655,-0.2055065309;z:0.414672312,-0.2222222222,0.2545693136,-0.1863576716;z:0.1027532655,-0.2055065309,0.25,-0.25"',
  ],
  ['camera', 'yaw="25" pitch="-15" d="1.3"'],
  ['projective', ''],
  ['projective', 'figure="brianchon" eye="0,0,2.5" pitch="-35"'],
  ['projective', 'figure="desargues"'],
  ['projective', 'figure="riemann"'],
];

const elements = (attrs = ''): string =>
  PANELS.map(
    ([panel, a]) => `<perspective-lab panel="${panel}" ${a} ${attrs}></perspective-lab>`,
  ).join('\n');

describe('panels in an article column', () => {
  for (const width of [320, 374, 720, 1100, 1400]) {
    it(`nothing sticks out of or is clipped inside any panel in a ${width} px column`, async () => {
      const { page, errors, close } = await article(browser, {
        head: `<style>body{margin:0;padding:20px} .col{width:${width}px;margin:0 auto} perspective-lab{margin:16px 0}</style>`,
        body: `<div class="col">${elements()}</div>`,
      });
      const found = await page.evaluate(findOverflow, 'perspective-lab');
      expect(
        await page.evaluate(() =>
          [...document.querySelectorAll('perspective-lab')].reduce(
            (n, el) => n + el.shadowRoot!.querySelectorAll('.katex-error').length,
            0,
          ),
        ),
        'no formula, in any of its forms, is a KaTeX error',
      ).toBe(0);
      await page.screenshot({ path: shot(`column-${width}`), fullPage: true });
      expect(found, found.map((f) => `${f.host} ${f.what} by ${f.by}px`).join('\n')).toEqual([]);
      // The panels fill their column exactly: a host's width is the panel's whole width.
      const widths = await page.evaluate(() =>
        [...document.querySelectorAll('perspective-lab')].map(
          (el) => el.getBoundingClientRect().width,
        ),
      );
      for (const w of widths) expect(w).toBeCloseTo(width, 0);
      expect(errors).toEqual([]);
      await close();
    });
  }
});

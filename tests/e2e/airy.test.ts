/**
 * The airy panel in a real browser: Table 2 and note 7 reproduced through the panel, the
 * perturbation shaped with the mouse, and the plots drawn wide and on a phone.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { article } from './article';
import { openSettled, readoutTex, shot, useBrowser } from './browser';
import { drag, labState } from './helpers';

let browser: Browser;
useBrowser((b) => (browser = b));

const derivedI = (page: Page) =>
  page.evaluate(
    () =>
      (
        document.querySelector('perspective-lab') as unknown as {
          derived: { misrepresentation: number };
        }
      ).derived.misrepresentation,
  );

describe('Table 2 and note 7 through the panel', () => {
  it('every row of Table 2, shown with one click, gives the printed value (W13)', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=airy&preset=table2',
    );
    const lab = page.locator('perspective-lab');
    const rows = await lab.locator('table.table2 tbody tr').all();
    expect(rows).toHaveLength(9);
    for (const row of rows) {
      const [name, printed, computed] = await row.locator('td').allTextContents();
      expect(computed, name).toBe(printed);
      await row.locator('button').click();
      const value = await derivedI(page);
      const digits = printed!.replace(/^0\.0*/, '').replace('.', '').length;
      expect(value.toPrecision(digits), name).toBe(printed);
      expect(await readoutTex(page, 'misrepresentation')).toContain(value.toPrecision(6));
    }
    expect(errors).toEqual([]);
    await context.close();
  });

  it('Table 2 downloads as CSV and as LaTeX, its worksheet code loaded only when asked for', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=airy&preset=table2',
    );
    const lab = page.locator('perspective-lab');
    const worksheets = () =>
      page.evaluate(
        () =>
          performance.getEntriesByType('resource').filter((e) => /worksheet-/.test(e.name)).length,
      );
    expect(await worksheets()).toBe(0);
    const [csv] = await Promise.all([
      page.waitForEvent('download'),
      lab.locator('[data-download="table2-csv"]').click(),
    ]);
    expect(csv.suggestedFilename()).toBe('table2.csv');
    expect(await worksheets()).toBe(1);
    const text = readFileSync((await csv.path())!, 'utf8');
    expect(text).toContain('0.007260');
    expect(text).toContain('3.0601');
    expect(text.split('\r\n').length).toBeGreaterThan(8);
    const [tex] = await Promise.all([
      page.waitForEvent('download'),
      lab.locator('[data-download="table2-latex"]').click(),
    ]);
    const latex = readFileSync((await tex.path())!, 'utf8');
    expect(latex).toContain('\\begin{tabular}');
    expect(latex).toContain('0.13325');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('note 7: balancing over the whole map gives 0.002604, 0.03909, 0.4407 (2.8×, 3.4×, 6.9× lower)', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=airy');
    const lab = page.locator('perspective-lab');
    for (const [thetaMax, value, ratio] of [
      [180 / Math.PI, '0.002604', '2.8'],
      [90, '0.03909', '3.4'],
      [135, '0.4407', '6.9'],
    ] as const) {
      await page.evaluate(
        (t) =>
          (
            document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
          ).setState({ thetaMax: t, balance: 0, perturb: [0, 1] }),
        thetaMax,
      );
      await lab.locator('[data-action="balance-thetamax"]').click();
      expect((await labState(page)).balance).toBeCloseTo(thetaMax, 9);
      expect((await derivedI(page)).toPrecision(4)).toBe(value);
      expect(await lab.locator('[data-readout="free-edge"]').textContent()).toContain(
        `${ratio} times less`,
      );
    }
    await context.close();
  });
});

describe('shaping the perturbation', () => {
  it('dragging on the h plot changes the integral, which never falls below h = 0', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=airy&preset=table2',
    );
    const lab = page.locator('perspective-lab');
    const svg = lab.locator('figure.plot > svg').nth(3); // the h(θ) plot
    await svg.scrollIntoViewIfNeeded(); // a person scrolls to it before dragging on it
    const box = (await svg.boundingBox())!;
    const base = await derivedI(page);
    const seen: number[] = [];
    for (const [fx, fy] of [
      [0.25, 0.3],
      [0.5, 0.7],
      [0.75, 0.45],
      [0.3, 0.55],
    ] as const) {
      await drag(
        page,
        [box.x + box.width * 0.5, box.y + box.height * 0.5],
        [box.x + box.width * fx, box.y + box.height * fy],
        6,
      );
      const s = await labState(page);
      const value = await derivedI(page);
      seen.push(value);
      if (s.perturb[0] !== 0) expect(value).toBeGreaterThan(base);
      expect(value).toBeGreaterThanOrEqual(base * (1 - 1e-12));
    }
    expect(new Set(seen.map((v) => v.toPrecision(8))).size).toBeGreaterThan(1);
    // The bump family too.
    await lab.locator('[data-field="perturbShape"]').selectOption('bump');
    await drag(
      page,
      [box.x + box.width * 0.5, box.y + box.height * 0.5],
      [box.x + box.width * 0.5, box.y + box.height * 0.2],
      6,
    );
    expect((await labState(page)).perturb[0]).not.toBe(0);
    expect(await derivedI(page)).toBeGreaterThan(base);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('plots', () => {
  it('render at wide and phone sizes', async () => {
    for (const [name, viewport] of [
      ['wide', { width: 1280, height: 900 }],
      ['phone', { width: 390, height: 844 }],
    ] as const) {
      const { page, context } = await openSettled(
        browser,
        'index.html?panel=airy&preset=table2&balance=60',
        viewport,
      );
      const lab = page.locator('perspective-lab');
      const paths = await lab
        .locator('figure.plot > svg path[data-series]')
        .evaluateAll((ps) => ps.map((p) => (p.getAttribute('d') ?? '').length));
      expect(paths.length).toBeGreaterThanOrEqual(8);
      for (const len of paths) expect(len).toBeGreaterThan(20);
      const first = lab.locator('figure.plot > svg').first();
      const b = (await first.boundingBox())!;
      expect(b.width).toBeGreaterThan(250);
      expect(await lab.locator('.tissot polygon').count()).toBeGreaterThan(30);
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - window.innerWidth,
      );
      expect(overflow).toBeLessThanOrEqual(0);
      await page.screenshot({ path: shot(`airy-${name}`), fullPage: true });
      await context.close();
    }
  });

  it('no label meets another (ticks, axis titles, markers; legends beside), text at least 12 px, in any column and presenting', async () => {
    for (const [width, present] of [
      [320, false],
      [720, false],
      [1100, false],
      [1100, true],
    ] as const) {
      const a = await article(browser, {
        body: `<div style="width:${width}px"><perspective-lab panel="airy" preset="table2" balance="60" perturb="0.01,4" ${present ? 'present' : ''}></perspective-lab></div>`,
      });
      const found = await a.page.evaluate(() => {
        const root = document.querySelector('perspective-lab')!.shadowRoot!;
        const out = {
          overlaps: [] as string[],
          legends: [...root.querySelectorAll('.plot-legend')].map((l) =>
            [...l.querySelectorAll('li')].map((li) => li.textContent).join('|'),
          ),
          smallest: Infinity,
          plots: 0,
          labels: 0,
        };
        for (const svg of root.querySelectorAll<SVGSVGElement>('figure.plot > svg')) {
          out.plots++;
          const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
          const texts = [...svg.querySelectorAll('text')].filter((t) => t.textContent!.trim());
          const boxes = texts.map((t) => {
            out.smallest = Math.min(out.smallest, parseFloat(getComputedStyle(t).fontSize) * scale);
            const r = t.getBoundingClientRect();
            return { t: t.textContent!, r };
          });
          out.labels += boxes.length;
          for (let i = 0; i < boxes.length; i++)
            for (let j = i + 1; j < boxes.length; j++) {
              const p = boxes[i]!.r;
              const q = boxes[j]!.r;
              if (p.left < q.right && q.left < p.right && p.top < q.bottom && q.top < p.bottom)
                out.overlaps.push(`"${boxes[i]!.t}" × "${boxes[j]!.t}"`);
            }
        }
        return out;
      });
      expect(found.plots, `${width}`).toBe(5);
      expect(found.labels).toBeGreaterThan(50);
      // The legends are lists beside the drawings (they can cover neither curves nor labels).
      expect(found.legends).toEqual([
        'Airy, Eq 26|Airy, β = 60.0°|linear: tan θ|equidistant: θ',
        'Eq 26|β = 60.0°',
        'ε_A (area), Eq 26|ε_D (shape), Eq 26|ε_A, β = 60.0°|ε_D, β = 60.0°',
        'h(θ)',
        '∫ Q sin θ dθ',
      ]);
      expect(found.overlaps, `${width} px${present ? ', presenting' : ''}`).toEqual([]);
      // Laid out at a whole number of pixels (and again only past 2 px), so within 0.1 px of 12.
      expect(found.smallest).toBeGreaterThanOrEqual(12 - 0.1);
      await a.close();
    }
  });
});

describe('the picture sphere’s family on Airy’s measure (issue 29, note 12)', () => {
  it('a folded section, built when opened, whose table follows θmax; derived.comparison agrees', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=airy&preset=table2',
    );
    const lab = page.locator('perspective-lab');
    const section = lab.locator('details[data-section="map-comparison"]');
    // Folded and not yet built: the panel's first paint is as it was.
    expect(await section.locator('table').count()).toBe(0);
    await section.locator('summary').click();
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(p: unknown): void }
      ).setState({ thetaMax: 180 / Math.PI }),
    );
    const cell = (p: string) =>
      lab.locator(`table.comparison tr[data-projection="${p}"] td`).nth(1);
    await expect.poll(() => cell('airy').textContent()).toBe('0.007260');
    expect(await cell('equidistant').textContent()).toBe('0.004884');
    expect(await cell('equal-area').textContent()).toBe('0.004917');
    expect(await cell('airy-balanced').textContent()).toBe('0.002604 (least)');
    expect(await lab.locator('table.comparison tr.best').getAttribute('data-projection')).toBe(
      'airy-balanced',
    );
    // Beside the table, each map's total against θmax: seven curves, a dot at the panel's θmax
    // on each that has a finite total there (all but linear's, at 1 rad all seven).
    expect(await section.locator('path[data-series]').count()).toBe(7);
    await expect
      .poll(() => section.locator('figure.plot circle, figure.plot .marker').count())
      .toBeGreaterThanOrEqual(6);
    // θmax to 90°: linear perspective's total runs off; the table follows at once.
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(p: unknown): void }
      ).setState({ thetaMax: 90 }),
    );
    await expect.poll(() => cell('linear').textContent()).toBe('∞ (r runs off at 90°)');
    expect(await cell('airy').textContent()).toBe('0.1333');
    expect(await cell('airy-balanced').textContent()).toBe('0.03909 (least)');
    const comparison = await page.evaluate(
      () =>
        (
          document.querySelector('perspective-lab') as unknown as {
            derived: { comparison: { projection: string; total: number | null }[] };
          }
        ).derived.comparison,
    );
    expect(comparison.find((r) => r.projection === 'linear')!.total).toBeNull();
    expect(comparison.find((r) => r.projection === 'equal-area')!.total).toBeCloseTo(0.06929, 5);
    expect(await lab.locator('[data-readout="note12"]').textContent()).toContain('note 12');
    // Table 2's third edge, by its button: 3π/4, where the orthographic map has ended.
    await section.locator('[data-preset="compare-135"]').click();
    expect((await labState(page)).thetaMax).toBe(135);
    await expect.poll(() => cell('airy').textContent()).toBe('3.060');
    expect(await cell('equal-area').textContent()).toBe('0.7792');
    expect(await cell('airy-balanced').textContent()).toBe('0.4407 (least)');
    expect(await cell('orthographic').textContent()).toBe('— (the map ends at 90°)');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('puts another map’s ε_A, ε_D and Q sin θ beside Airy’s on the plots', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=airy&preset=compare-90',
    );
    const lab = page.locator('perspective-lab');
    const curves = () => lab.locator('.map-plots path[data-series]').count();
    const before = await curves();
    await lab.locator('select[data-field="plots-beside"]').selectOption('equal-area');
    // Q sin θ gains one curve, the error plot two (ε_A and ε_D of Lambert's map).
    await expect.poll(curves).toBe(before + 3);
    const legend = await lab.locator('.map-plots').allInnerTexts();
    expect(legend.join(' ')).toContain('ε_A, Equal-area (Lambert)');
    await lab.locator('select[data-field="plots-beside"]').selectOption('none');
    await expect.poll(curves).toBe(before);
    expect(errors).toEqual([]);
    await context.close();
  });
});

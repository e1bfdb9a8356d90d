/**
 * The q8 panel (issue 15, Appendix 3): the permutations and matrices the article prints, the
 * products ij = k and ji = −k worked out on screen, the 64-cell table, and each element as the
 * turn of the t — in a group with a rotation panel, that panel turns too.
 */
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import type { Q8Element } from '../../src/core';
import { q8Multiply } from '../../src/core';
import { article } from './article';
import { openPage, readoutTex, shot, useBrowser } from './browser';
import { labState } from './helpers';

let browser: Browser;
useBrowser((b) => (browser = b));

/** Appendix 3's permutations and matrices, as printed (rows of [re, im]). */
const PRINTED: Record<string, { cycles: string; matrix: number[][][] }> = {
  I: {
    cycles: '()',
    matrix: [
      [
        [1, 0],
        [0, 0],
      ],
      [
        [0, 0],
        [1, 0],
      ],
    ],
  },
  A: {
    cycles: '(1247)(3685)',
    matrix: [
      [
        [0, 1],
        [0, 0],
      ],
      [
        [0, 0],
        [0, -1],
      ],
    ],
  },
  A2: {
    cycles: '(14)(27)(38)(56)',
    matrix: [
      [
        [-1, 0],
        [0, 0],
      ],
      [
        [0, 0],
        [-1, 0],
      ],
    ],
  },
  A3: {
    cycles: '(1742)(3586)',
    matrix: [
      [
        [0, -1],
        [0, 0],
      ],
      [
        [0, 0],
        [0, 1],
      ],
    ],
  },
  B: {
    cycles: '(1348)(2576)',
    matrix: [
      [
        [0, 0],
        [-1, 0],
      ],
      [
        [1, 0],
        [0, 0],
      ],
    ],
  },
  AB: {
    cycles: '(1645)(2378)',
    matrix: [
      [
        [0, 0],
        [0, -1],
      ],
      [
        [0, -1],
        [0, 0],
      ],
    ],
  },
  A2B: {
    cycles: '(1843)(2675)',
    matrix: [
      [
        [0, 0],
        [1, 0],
      ],
      [
        [-1, 0],
        [0, 0],
      ],
    ],
  },
  A3B: {
    cycles: '(1546)(2873)',
    matrix: [
      [
        [0, 0],
        [0, 1],
      ],
      [
        [0, 1],
        [0, 0],
      ],
    ],
  },
};

const q8 = (page: Page) =>
  page.evaluate(
    () =>
      (
        document.querySelector('perspective-lab') as unknown as {
          derived: { q8: Record<string, unknown> };
        }
      ).derived.q8,
  );

describe('the q8 panel', () => {
  it('reproduces every permutation and matrix of Appendix 3, on screen and in derived.q8', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html?panel=q8');
    const lab = page.locator('perspective-lab');
    for (const [name, printed] of Object.entries(PRINTED)) {
      await lab
        .locator(`.segmented [data-element]`)
        .nth(['I', 'A', 'A2', 'A3', 'B', 'AB', 'A2B', 'A3B'].indexOf(name))
        .click();
      const d = await q8(page);
      expect(d.article, name).toBe(name);
      expect(d.permutation, name).toBe(printed.cycles);
      expect(d.matrix, name).toEqual(printed.matrix);
      // On screen: the cycles in words and drawn as arrows, the matrix typeset.
      expect(await lab.locator('[data-readout="q8-facts"]').textContent()).toContain(
        printed.cycles,
      );
      const arrows = await lab.locator('svg.permutation .arrows path').count();
      expect(arrows, name).toBe(name === 'I' ? 0 : 8);
      expect(await readoutTex(page, 'q8-matrix')).toContain('\\begin{pmatrix}');
    }
    expect(await readoutTex(page, 'q8-matrix')).toContain('0 & i \\\\ i & 0'); // A³B
    await page.screenshot({ path: shot('q8'), fullPage: true });
    expect(errors).toEqual([]);
    await context.close();
  });

  it('ij = k and ji = −k worked out; the 64-cell table; the relations checked', async () => {
    const { page, context } = await openPage(browser, 'index.html?panel=q8');
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-cell="i,j"]').click();
    const s = await labState(page);
    expect([s.element, s.times]).toEqual(['i', 'j']);
    expect((await q8(page)).product).toBe('k');
    const product = await readoutTex(page, 'q8-product');
    expect(product).toContain('\\mathbf{i}\\,\\mathbf{j} = \\mathbf{k}');
    expect(product).toContain('\\mathbf{j}\\,\\mathbf{i} = -\\mathbf{k}');
    expect(product).toContain('B\\cdot A = A^3B');
    const cells = await lab
      .locator('table.cayley td button')
      .evaluateAll((bs) => bs.map((b) => [(b as HTMLElement).dataset.cell, b.textContent]));
    expect(cells).toHaveLength(64);
    for (const [cell, text] of cells) {
      const [x, y] = cell!.split(',') as [Q8Element, Q8Element];
      expect(text, cell).toBe(q8Multiply(x, y).replace('-', '−'));
    }
    const relations = await readoutTex(page, 'q8-relations');
    for (const r of ['A^4 = I', 'B^4 = I', 'A^2 = B^2', 'BA = A^3B'])
      expect(relations).toContain(`${r}\\ \\checkmark`);
    // The keyboard: one tab stop in the table, arrows move, Enter chooses.
    await lab.locator('[data-cell="i,j"]').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Enter');
    expect((await labState(page)).times).toBe('k');
    await context.close();
  });

  it('i turns the t 180° about x, −i the same; a rotation panel of the group turns with it', async () => {
    const { page, errors, close } = await article(browser, {
      body: `<perspective-lab id="g" panel="q8" group="q"></perspective-lab>
<perspective-lab id="r" panel="rotation" group="q"></perspective-lab>`,
    });
    const derived = (id: string) =>
      page.evaluate(
        (i) =>
          (
            document.getElementById(i) as unknown as {
              derived: { matrix: number[][]; q8: { rotation: unknown } };
            }
          ).derived,
        id,
      );
    const g = page.locator('#g');
    for (const x of ['i', '-i']) {
      await g.locator(`[data-element="${x}"]`).click();
      const d = await derived('g');
      expect(d.q8.rotation).toEqual({ axis: x === 'i' ? [1, 0, 0] : [-1, 0, 0], angle: 180 });
      const m = (await derived('r')).matrix;
      const expected = [
        [1, 0, 0],
        [0, -1, 0],
        [0, 0, -1],
      ];
      for (let r = 0; r < 3; r++)
        for (let c = 0; c < 3; c++) expect(m[r]![c]).toBeCloseTo(expected[r]![c]!, 12);
    }
    expect(await g.locator('table.cover tr.hot').textContent()).toContain('180° about x');
    expect(errors).toEqual([]);
    await close();
  });

  it('a general quaternion: its matrix as a weighted sum, norm, conjugate, inverse q*/|q|² (note 10)', async () => {
    const { page, context } = await openPage(browser, 'index.html?panel=q8&quat=1,2,3,4');
    expect(await readoutTex(page, 'q8-sum')).toContain(
      '1.000\\,I + 2.000\\,A + 3.000\\,B + 4.000\\,AB',
    );
    const algebra = await readoutTex(page, 'q8-algebra');
    expect(algebra).toContain(`|q| = \\sqrt{a^2 + b^2 + c^2 + d^2} = ${Math.sqrt(30).toFixed(3)}`);
    expect(algebra).toContain(`(${[1, -2, -3, -4].map((x) => (x / 30).toFixed(3)).join(',\\ ')})`);
    expect(await page.locator('perspective-lab .erratum').allTextContents()).toEqual(
      expect.arrayContaining([
        expect.stringContaining('note 10'),
        expect.stringContaining('note 11'),
      ]),
    );
    await context.close();
  });

  for (const how of ['link', 'attribute', 'setState'] as const)
    it(`the element key turns the t as its button does, given by ${how}`, async () => {
      const { page, context, errors } = await openPage(
        browser,
        how === 'link' ? 'index.html?panel=q8&element=-k' : 'index.html?panel=q8',
      );
      if (how === 'attribute')
        await page.evaluate(() =>
          document.querySelector('perspective-lab')!.setAttribute('element', '-k'),
        );
      if (how === 'setState')
        await page.evaluate(() =>
          (
            document.querySelector('perspective-lab') as unknown as { setState(p: unknown): void }
          ).setState({ element: '-k' }),
        );
      // −k = (0, 0, 0, −1): the t turned 180° about z, and the general quaternion shows it.
      await expect.poll(async () => (await labState(page)).quat).toEqual([0, 0, 0, -1]);
      expect((await labState(page)).element).toBe('-k');
      const lab = page.locator('perspective-lab');
      await expect
        .poll(() =>
          Promise.all(
            [0, 1, 2, 3].map((i) => lab.locator(`input[data-field="q8-quat-${i}"]`).inputValue()),
          ),
        )
        .toEqual(['0', '0', '0', '-1']);
      expect(errors).toEqual([]);
      await context.close();
    });

  it('bad values of element and times are reported and the state is kept', async () => {
    const { page, context } = await openPage(browser, 'index.html?panel=q8&element=A3B&times=q');
    const s = await labState(page);
    expect(s.element).toBe('-k');
    expect(s.times).toBe('j');
    expect(await page.locator('#link-note').textContent()).toContain('times: expected one of');
    const thrown = await page.evaluate(() => {
      try {
        (
          document.querySelector('perspective-lab') as unknown as { setState(p: unknown): void }
        ).setState({
          element: 'z',
        });
        return '';
      } catch (e) {
        return (e as Error).message;
      }
    });
    expect(thrown).toMatch(/^element: expected one of/);
    expect((await labState(page)).element).toBe('-k');
    await context.close();
  });
});

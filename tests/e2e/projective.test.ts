/**
 * The projective panel (issue 40, §1, Fig 4): Pascal, Brianchon and Desargues hold in the
 * picture for any viewer, set through a linked panel; the table's kept rows are equal on the
 * board and in the picture; the circle's picture turns from ellipse to parabola to hyperbola as
 * the eye's plane crosses it; its points move by mouse, keyboard and finger; bad keys are
 * refused with the state kept.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { article } from './article';
import { shot, useBrowser } from './browser';
import { differs, labState, pixels, settled, waitForDraw } from './helpers';
import { onPhone, onScreen, swipe } from './touch';

let browser: Browser;
useBrowser((b) => (browser = b));

const inPanel = (page: Page, selector: string) =>
  page.locator('perspective-lab[panel="projective"]').locator(selector);

type Side = {
  pascal?: { residual: number };
  brianchon?: { residual: number };
  desargues?: { centreResidual: number; axisResidual: number };
  crossRatio: number | null;
};
type Projective = {
  world: Side;
  picture: Side & { conicKind: string; points: (number[] | null)[] };
  problem: string | null;
};

const projective = (page: Page): Promise<Projective> =>
  page.evaluate(() => {
    const el = document.querySelector('perspective-lab[panel="projective"]') as unknown as {
      derived: { projective: unknown };
    };
    return JSON.parse(JSON.stringify(el.derived.projective)) as Projective;
  });

/** The kept table's rows: id → [board value, picture value, verdict]. */
const keptRows = (page: Page): Promise<Record<string, [string, string, string]>> =>
  inPanel(page, '.kept-table tbody tr').evaluateAll((rows) =>
    Object.fromEntries(
      rows.map((r) => {
        const cells = [...r.querySelectorAll('td')];
        return [
          r.getAttribute('data-row')!,
          [
            cells[0]!.getAttribute('data-value')!,
            cells[1]!.getAttribute('data-value')!,
            cells[2]!.textContent!,
          ],
        ];
      }),
    ),
  );

describe('the projective panel', () => {
  it('Pascal and Brianchon hold in the picture for random viewers set through a linked picture panel', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="picture" group="g"></perspective-lab><perspective-lab panel="projective" group="g"></perspective-lab>',
    });
    // A seeded walk of viewers, each set on the picture panel.
    let seed = 7;
    const rnd = (): number => (seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32;
    let checked = 0;
    for (let n = 0; n < 12; n++) {
      const viewer = {
        yaw: Math.round((rnd() * 80 - 40) * 10) / 10,
        pitch: Math.round((rnd() * 50 - 40) * 10) / 10,
        eye: [
          Math.round((rnd() * 2 - 1) * 100) / 100,
          Math.round((rnd() * 1.5 - 0.5) * 100) / 100,
          0,
        ],
        d: Math.round((0.5 + rnd() * 1.5) * 100) / 100,
        figure: n % 2 ? 'brianchon' : 'pascal',
      };
      await page.evaluate((v) => {
        const [picture] = document.querySelectorAll('perspective-lab');
        (picture as unknown as { setState(s: unknown): void }).setState(v);
      }, viewer);
      await settled(page);
      const p = await projective(page);
      if (p.problem) continue;
      checked++;
      if (viewer.figure === 'pascal') {
        expect(p.picture.pascal!.residual).toBeLessThanOrEqual(1e-9);
        const rows = await keptRows(page);
        // The kept rows are equal to 1e-9; the changed ones differ.
        expect(Number(rows['incidence-pascal']![1])).toBeLessThanOrEqual(1e-9);
        const [b, q] = rows['cross-ratio']!.map(Number) as [number, number];
        expect(Math.abs(b - q)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(b)));
        expect(rows['cross-ratio']![2]).toBe('kept');
        expect(rows['length']![2]).toBe('changed');
      } else {
        expect(p.picture.brianchon!.residual).toBeLessThanOrEqual(1e-9);
        expect((await keptRows(page))['incidence-brianchon']![2]).toBe('kept');
      }
    }
    expect(checked).toBeGreaterThan(8);
    await page.screenshot({ path: shot('projective-linked'), fullPage: true });
    expect(errors).toEqual([]);
    await close();
  });

  it('the circle’s picture goes ellipse → parabola → hyperbola as the eye’s plane crosses it, and Pascal holds on the hyperbola', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="projective"></perspective-lab>',
      scheme: 'dark',
    });
    const touching = (Math.atan(1.5) * 180) / Math.PI;
    const kinds: string[] = [];
    for (const pitch of [0, touching - 1, touching, touching + 1, 70]) {
      await page.evaluate(
        (p) =>
          (
            document.querySelector('perspective-lab') as unknown as { setState(s: unknown): void }
          ).setState({ pitch: p }),
        pitch,
      );
      await settled(page);
      const text = await inPanel(page, '[data-readout="conic-kind"]').textContent();
      kinds.push(/is an? (\w+)/.exec(text ?? '')![1]!);
    }
    expect(kinds).toEqual(['ellipse', 'ellipse', 'parabola', 'hyperbola', 'hyperbola']);
    // The button's view: over the board, its circle cut by the eye's plane.
    await inPanel(page, 'button[data-action="hyperbola"]').click();
    await settled(page);
    const p = await projective(page);
    expect(p.picture.conicKind).toBe('hyperbola');
    expect(p.picture.points.some((x) => x === null)).toBe(true);
    expect(p.picture.pascal!.residual).toBeLessThanOrEqual(1e-9);
    expect(await inPanel(page, '[data-readout="note13"]').textContent()).toMatch(/note 13/);
    expect(
      await inPanel(page, '.projective-picture path.conic:not(.other-branch)').getAttribute('d'),
    ).toMatch(/^M/);
    await inPanel(page, '.panel').screenshot({ path: shot('projective-hyperbola-dark') });
    expect(errors).toEqual([]);
    await close();
  });

  it('moves a point along the circle by keyboard and by mouse; Desargues’s A′ keeps the perspective, A breaks it', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="projective"></perspective-lab>',
    });
    const start = (await labState(page)).hexagon;
    const a = inPanel(page, '.handle[data-point="0"]');
    await a.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowLeft');
    await settled(page);
    expect((await labState(page)).hexagon[0]).toBeCloseTo(start[0]! + 5 - 10, 9);
    expect(await a.getAttribute('aria-valuetext')).toMatch(/^A at 145 degrees/);
    // A mouse drag: point B (265°) to the circle's right-hand side.
    const box = (await inPanel(page, '.board-svg').boundingBox())!;
    const b = (await inPanel(page, '.handle[data-point="1"]').boundingBox())!;
    await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.75, box.y + box.height * 0.6, { steps: 8 });
    await page.mouse.up();
    await settled(page);
    const dragged = (await labState(page)).hexagon[1]!;
    expect(dragged).toBeGreaterThan(300);
    expect((await projective(page)).picture.pascal!.residual).toBeLessThanOrEqual(1e-9);

    await inPanel(page, 'button[data-value="desargues"]').click();
    await settled(page);
    const image = inPanel(page, '.handle[data-point="3"]');
    await image.focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
    await settled(page);
    let p = await projective(page);
    expect(p.world.desargues!.centreResidual).toBeLessThan(1e-9);
    expect(p.world.desargues!.axisResidual).toBeLessThan(1e-9);
    expect(p.picture.desargues!.axisResidual).toBeLessThan(1e-9);
    await inPanel(page, '.handle[data-point="0"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    await settled(page);
    p = await projective(page);
    expect(p.world.desargues!.centreResidual).toBeGreaterThan(1e-4);
    expect(p.world.desargues!.axisResidual).toBeGreaterThan(1e-4);
    expect(await inPanel(page, '[data-readout="projective-verdict"]').textContent()).toMatch(
      /broken/,
    );
    expect(errors).toEqual([]);
    await close();
  });

  it('refuses bad keys naming them, keeps the state, and says why a board seen edge-on has no picture', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="projective"></perspective-lab>',
    });
    const before = await labState(page);
    const messages = await page.evaluate(() => {
      const el = document.querySelector('perspective-lab') as unknown as {
        setState(s: unknown): void;
      };
      const out: string[] = [];
      for (const bad of [
        { hexagon: [0, 60, 120, 180, 240, 360] },
        { triangles: [0, 0, 1, 1, 2, 2, 0, 1, 1, 0, 3, 3] },
        { board: 'a,b' },
        { figure: 'ellipse' },
      ])
        try {
          el.setState(bad);
        } catch (e) {
          out.push(`${(e as Error).name}: ${(e as Error).message}`);
        }
      return out;
    });
    expect(messages.map((m) => /^RangeError: (\w+)/.exec(m)?.[1])).toEqual([
      'hexagon',
      'triangles',
      'board',
      'figure',
    ]);
    expect((await labState(page)).hexagon).toEqual(before.hexagon);
    await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(s: unknown): void }
      ).setState({ board: [0, 0, 2.5, 0, 0] }),
    );
    await settled(page);
    const problem = inPanel(page, '[data-readout="projective-problem"]');
    expect(await problem.isVisible()).toBe(true);
    expect(await problem.textContent()).toMatch(/edge-on/);
    // The worksheet: the table as CSV, the board as a standalone SVG.
    const [csv] = await Promise.all([
      page.waitForEvent('download'),
      inPanel(page, '[data-download="kept-csv"]').click(),
    ]);
    const text = readFileSync((await csv.path())!, 'utf8');
    expect(text).toContain('on the board,in the picture');
    expect(text).toContain('the length AB');
    const [svg] = await Promise.all([
      page.waitForEvent('download'),
      inPanel(page, '[data-download="board-svg"]').click(),
    ]);
    expect(readFileSync((await svg.path())!, 'utf8')).toMatch(/^<\?xml[\s\S]*<circle/);
    expect(JSON.stringify(await projective(page))).not.toMatch(/NaN|null,null,null,null,null,null/);
    expect(errors).toEqual([]);
    await close();
  });

  it('the Riemann sphere and the sphere of directions: 3-D views, turned by the arrow keys', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="projective" figure="riemann"></perspective-lab>',
      viewport: { width: 390, height: 844 },
    });
    const views = inPanel(page, '.spheres .view3d');
    expect(await views.count()).toBe(2);
    const canvas = inPanel(page, '.spheres .view3d canvas:not(.copy)').first();
    await canvas.scrollIntoViewIfNeeded();
    await waitForDraw(page);
    expect(await canvas.getAttribute('aria-label')).toMatch(/north pole N/);
    expect(await canvas.getAttribute('role')).toBe('application');
    const before = await pixels(views.first());
    await canvas.focus();
    for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowLeft');
    await waitForDraw(page);
    expect(differs(before, await pixels(views.first()))).toBe(true);
    expect(await inPanel(page, '.spheres figcaption').nth(1).textContent()).toMatch(
      /vanishing point/,
    );
    await inPanel(page, '.panel').screenshot({ path: shot('projective-riemann-390') });
    expect(errors).toEqual([]);
    await close();
  });

  it('stands its board in the group’s scene panel, where moving the eye redraws this panel’s picture', async () => {
    const { page, errors, close } = await article(browser, {
      body: '<perspective-lab panel="scene" group="g"></perspective-lab><perspective-lab panel="projective" group="g"></perspective-lab>',
    });
    const scene = page
      .locator('perspective-lab[panel="scene"]')
      .locator('.view3d canvas:not(.copy)');
    await scene.scrollIntoViewIfNeeded();
    await waitForDraw(page);
    expect(await scene.getAttribute('data-board')).toBe('shown');
    const before = (await projective(page)).picture.points[0]!;
    await scene.focus();
    await page.keyboard.press('w'); // the eye a quarter metre forward, from the scene's keys
    await page.keyboard.press('r'); // and up
    await settled(page);
    const after = (await projective(page)).picture.points[0]!;
    expect(Math.hypot(after[0]! - before[0]!, after[1]! - before[1]!)).toBeGreaterThan(0.01);
    expect((await labState(page)).eye).toEqual([0, 0.25, 0.25]);
    await page
      .locator('perspective-lab[panel="scene"]')
      .screenshot({ path: shot('projective-board-in-scene') });
    // Without the projective panel, the scene shows no board.
    await page.evaluate(() =>
      document.querySelector('perspective-lab[panel="projective"]')!.remove(),
    );
    await waitForDraw(page);
    await expect.poll(() => scene.getAttribute('data-board')).toBe('');
    expect(errors).toEqual([]);
    await close();
  });

  it('by a finger: a sideways drag moves a point, a steep swipe scrolls the page and changes nothing', async () => {
    await onPhone(browser, 'index.html?panel=projective', async (phone) => {
      const { page, cdp } = phone;
      await page.evaluate(async () => {
        await customElements.whenDefined('perspective-lab');
        await (
          document.querySelector('perspective-lab') as unknown as { whenLoaded(): Promise<void> }
        ).whenLoaded();
      });
      await settled(page);
      void cdp;
      const handle = page.locator('perspective-lab').locator('.handle[data-point="2"]');
      const at = await onScreen(handle);
      const before = (await labState(page)).hexagon;
      const scroll = await page.evaluate(() => scrollY);
      await swipe(phone, at, [at[0] + 4, at[1] + 120]);
      await settled(page);
      expect((await labState(page)).hexagon).toEqual(before);
      expect(await page.evaluate(() => scrollY)).not.toBe(scroll);
      const again = await onScreen(handle);
      await swipe(phone, again, [again[0] - 60, again[1] + 10]);
      await settled(page);
      expect((await labState(page)).hexagon[2]).not.toBe(before[2]);
    });
  });
});

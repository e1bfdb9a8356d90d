/**
 * Two eyes (issue 15, §1): the eyes where the contract puts them, a real red–cyan anaglyph in the
 * vector picture and the solid views, parallel and crossed pairs that are each other swapped,
 * depth recovered from disparity, and bad values reported with the state kept.
 */
import { describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { directionFromViewer } from '../../src/core';
import { openPage, readoutTex, shot, useBrowser } from './browser';
import { labState, pixelCounts, setLabState, waitForDraw } from './helpers';

let browser: Browser;
useBrowser((b) => (browser = b));

describe('two eyes', () => {
  it('derived.stereo puts the eyes at eye ∓ (separation/2)·r, r the viewer’s right', async () => {
    const { page, context } = await openPage(
      browser,
      'index.html?panel=picture&preset=table1&eye=1,0.5,-2&yaw=30&pitch=10&separation=0.1&stereo=parallel',
    );
    const stereo = await page.evaluate(
      () =>
        (
          document.querySelector('perspective-lab') as unknown as {
            derived: { stereo: { left: number[]; right: number[] } };
          }
        ).derived.stereo,
    );
    const DEG = Math.PI / 180;
    const r = directionFromViewer([1, 0, 0], 30 * DEG, 10 * DEG);
    const sight = directionFromViewer([0, 0, 1], 30 * DEG, 10 * DEG);
    const eye = [1, 0.5, -2];
    for (let i = 0; i < 3; i++) {
      expect(stereo.left[i]).toBeCloseTo(eye[i]! - 0.05 * r[i]!, 12);
      expect(stereo.right[i]).toBeCloseTo(eye[i]! + 0.05 * r[i]!, 12);
    }
    const apart = stereo.right.map((x, i) => x - stereo.left[i]!);
    expect(Math.hypot(...apart)).toBeCloseTo(0.1, 12);
    expect(apart.reduce((s, x, i) => s + x * sight[i]!, 0)).toBeCloseTo(0, 12); // across the line of sight
    expect(apart[1]).toBeCloseTo(0, 12); // level: turning right and looking up keep r horizontal
    await context.close();
  });

  it('the anaglyph really is red and cyan, in the vector picture and in the solid views', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=picture&preset=table1&stereo=anaglyph&separation=0.4',
    );
    const lab = page.locator('perspective-lab');
    const svg = lab.locator('svg.stereo-svg');
    const strokes = await svg
      .locator('path')
      .evaluateAll((ps) => [...new Set(ps.map((p) => p.getAttribute('stroke')).filter(Boolean))]);
    expect(strokes.sort()).toEqual(['#00ffff', '#ff0000']);
    expect(await svg.evaluate((s) => getComputedStyle(s).backgroundColor)).toBe(
      'rgb(255, 255, 255)',
    );
    const drawn = await pixelCounts(svg);
    expect(drawn.red).toBeGreaterThan(200);
    expect(drawn.cyan).toBeGreaterThan(200);
    // The solid linear view: cyan fringes appear only with two eyes (the scene has no cyan).
    const solid = lab.locator('canvas[data-solid="linear"]');
    await solid.scrollIntoViewIfNeeded();
    await waitForDraw(page);
    const two = await pixelCounts(solid);
    await setLabState(page, { stereo: 'off' });
    await waitForDraw(page);
    const one = await pixelCounts(solid);
    expect(two.cyan).toBeGreaterThan(100);
    expect(one.cyan).toBeLessThan(10);
    expect(two.red).toBeGreaterThan(one.red);
    await setLabState(page, { stereo: 'anaglyph' });
    await waitForDraw(page);
    await lab.locator('.stereo-section').screenshot({ path: shot('stereo-anaglyph') });
    expect(errors).toEqual([]);
    await context.close();
  });

  it('parallel and crossed pairs are the same two pictures, swapped', async () => {
    const { page, context } = await openPage(
      browser,
      'index.html?panel=picture&preset=table1&stereo=parallel&separation=0.3',
    );
    const lab = page.locator('perspective-lab');
    const eyes = () =>
      lab.locator('svg.stereo-svg g.eye').evaluateAll((gs) =>
        gs.map((g) => ({
          eye: g.getAttribute('data-eye'),
          paths: [...g.querySelectorAll('path')].map((p) => p.getAttribute('d')).join(''),
        })),
      );
    const parallel = await eyes();
    expect(parallel.map((e) => e.eye)).toEqual(['left', 'right']);
    expect(parallel[0]!.paths).not.toBe(parallel[1]!.paths); // the eyes see differently
    await lab.locator('[data-field="stereo:cross"]').click();
    const cross = await eyes();
    expect(cross.map((e) => e.eye)).toEqual(['right', 'left']);
    expect(cross[0]!.paths).toBe(parallel[1]!.paths);
    expect(cross[1]!.paths).toBe(parallel[0]!.paths);
    await context.close();
  });

  it('depth from disparity: z = d·b/(u_L − u_R) gives each corner’s true depth', async () => {
    const { page, context } = await openPage(
      browser,
      'index.html?panel=picture&preset=table1&stereo=parallel&separation=0.065&d=1.5',
    );
    const lab = page.locator('perspective-lab');
    for (const corner of ['blue-1', 'blue-3']) {
      await lab.locator(`table.table1 tr[data-corner="${corner}"]`).dispatchEvent('pointerenter');
      const tex = await readoutTex(page, 'disparity');
      const z = Number(/= (-?\d+\.\d+)$/.exec(tex.replace(/\\end\{gathered\}\s*$/, '').trim())![1]);
      const note = await lab.locator('[data-readout="disparity-note"]').textContent();
      const truth = Number(/true depth from the eyes is z = (-?\d+\.\d+)/.exec(note!)![1]);
      expect(z).toBeCloseTo(truth, 4);
      // And both from the scene itself: Table 1's corners at z = 4 and 5.366 before the eye.
      expect(truth).toBeCloseTo(corner === 'blue-1' ? 4 : 5.366, 3);
      expect(tex).toContain('\\frac{1.500 \\times 0.065}');
    }
    await context.close();
  });

  it('the scene shows both eyes and both sets of strings', async () => {
    const { page, context } = await openPage(
      browser,
      'index.html?panel=scene&preset=table1&stereo=anaglyph&separation=0.6',
    );
    const lab = page.locator('perspective-lab');
    expect(await lab.locator('[data-readout="viewer"]').textContent()).toMatch(
      /Two eyes \(§1\), 60\.0 cm apart: the left at \([−-]?0\.300, 0\.000, 0\.000\)/,
    );
    const canvas = lab.locator('.scene-panel canvas');
    await waitForDraw(page);
    const two = await pixelCounts(canvas);
    await setLabState(page, { stereo: 'off' });
    await waitForDraw(page);
    const one = await pixelCounts(canvas);
    expect(two.cyan).toBeGreaterThan(one.cyan + 20);
    await context.close();
  });

  it('bad values of stereo and separation are reported and the state is kept', async () => {
    const { page, context } = await openPage(
      browser,
      'index.html?panel=picture&stereo=parallel&separation=0.1',
    );
    for (const [key, value] of [
      ['stereo', 'sideways'],
      ['separation', '0'],
      ['separation', '2'],
      ['separation', 'wide'],
    ] as const) {
      const message = await page.evaluate(
        ([k, v]) => {
          try {
            (
              document.querySelector('perspective-lab') as unknown as {
                setState(p: unknown): void;
              }
            ).setState({ [k as string]: v });
            return '';
          } catch (e) {
            return (e as Error).message;
          }
        },
        [key, value],
      );
      expect(message, `${key}=${value}`).toMatch(new RegExp(`^${key}: `));
      const s = await labState(page);
      expect([s.stereo, s.separation]).toEqual(['parallel', 0.1]);
    }
    await context.close();
  });
});

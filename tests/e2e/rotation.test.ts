/**
 * The rotation lab in a real browser: preset links, dragging the t, the view and the rings,
 * bad input in every field, and pictures that follow the orientation.
 */
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { openSettled, readoutTex, shot, useBrowser } from './browser';
import { decodePng, differs, drag, labState, pixels, setLabState, waitForDraw } from './helpers';
import { rotationError } from '../state/support';

let browser: Browser;
useBrowser((b) => (browser = b));

/** A point (page px) on the t that the axis handle does not cover. */
async function tPoint(page: Page): Promise<[number, number]> {
  const canvas = page.locator('perspective-lab .rotation-view canvas');
  await canvas.evaluate((c) => ((c as HTMLCanvasElement).dataset.wantAnchors = ''));
  const s = await labState(page);
  await setLabState(page, { order: s.order === 'XYZ' ? 'ZYX' : 'XYZ' }); // any change redraws …
  await setLabState(page, { order: s.order, ...(s.mode === 'euler' ? { angles: s.angles } : {}) }); // … and back
  await waitForDraw(page);
  const [x, y] = JSON.parse((await canvas.getAttribute('data-t-anchor'))!) as [number, number];
  const box = (await canvas.boundingBox())!;
  return [box.x + x, box.y + y];
}

describe('preset links reproduce the article (§3)', () => {
  it('eq9: the Eq 9 matrix, both Euler solutions, the axis and angle (W6)', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    expect(await readoutTex(page, 'matrix')).toContain('0.612 & -0.612 & 0.500');
    const euler = await readoutTex(page, 'euler');
    expect(euler).toContain('45.000^\\circ');
    expect(euler).toContain('-135.000^\\circ');
    expect(await readoutTex(page, 'axis')).toContain('60.025^\\circ');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('eq11 and eq12: the two completions of the sudoku and their Euler angles (W7)', async () => {
    const { page, context } = await openSettled(
      browser,
      'index.html?panel=rotation&preset=eq11&digits=1',
    );
    const s = await labState(page);
    expect(s.angles.map((a) => a.toFixed(1))).toEqual(['67.1', '28.6', '78.6']);
    expect(await readoutTex(page, 'matrix')).toContain('0.342 & -0.809 & 0.478');
    await setLabState(page, { preset: 'eq12' });
    expect((await labState(page)).angles.map((a) => a.toFixed(1))).toEqual([
      '-41.5',
      '-62.8',
      '-67.6',
    ]);
    await context.close();
  });

  it('fig16: Rx90 then Rz90 leaves the face towards +x; the figures show both orders (W8, W11)', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=rotation&preset=fig16');
    expect(await readoutTex(page, 'quat')).toContain(
      'q^{*} = \\left(0,\\ 1.000,\\ 0.000,\\ 0.000\\right)',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-field="preset"]').selectOption('fig16');
    await waitForDraw(page);
    const captions = await lab.locator('figure.tile figcaption').allTextContents();
    expect(captions).toEqual([
      'Rx90 — face −y',
      'Rx90, then Rz90 — face +x',
      'Rz90 — face +z',
      'Rz90, then Rx90 — face −y',
    ]);
    await lab.locator('[data-figure="fig20"]').click();
    await waitForDraw(page);
    const names = await lab.locator('figure.tile figcaption strong').allTextContents();
    expect(names).toEqual(['ppp', 'ppm', 'pmp', 'pmm', 'mpp', 'mpm', 'mmp', 'mmm']);
    await lab.locator('[data-figure="sudoku"]').click();
    await waitForDraw(page);
    const sudoku = await lab.locator('figure.tile figcaption').allTextContents();
    expect(
      sudoku.some((c) => c.includes('(Eq 11)') && c.includes('α = 78.6°, β = 28.6°, γ = 67.1°')),
    ).toBe(true);
    expect(
      sudoku.some((c) => c.includes('(Eq 12)') && c.includes('α = −67.6°, β = −62.8°, γ = −41.5°')),
    ).toBe(true);
    await lab.locator('details.figures').screenshot({ path: shot('rotation-sudoku') });
    await context.close();
  });

  it('app2 on the compose panel: r, γ and the angle at R of Appendix 2 (W10)', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=compose&preset=app2');
    expect(await readoutTex(page, 'compose-vectors')).toContain(
      '\\mathbf{p}\\cdot\\mathbf{q} = 0.7377',
    );
    expect(await readoutTex(page, 'compose-eq17')).toContain('0.5806,\\ 0.4882,\\ 0.6516');
    expect(await readoutTex(page, 'compose-triangle')).toContain('83.3^\\circ');
    expect(await readoutTex(page, 'compose-check')).toContain('\\checkmark');
    await page.screenshot({ path: shot('compose-app2'), fullPage: true });
    await context.close();
  });
});

describe('the view', () => {
  it("draws in 11 calls, each triad's three letters one of them, every letter beyond its arrow's tip", async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    await page.emulateMedia({ colorScheme: 'dark' });
    const canvas = page.locator('perspective-lab .rotation-view canvas');
    await tPoint(page); // asks for the anchors, and redraws
    const calls = await page.evaluate(
      () =>
        (
          customElements.get('perspective-lab') as unknown as {
            debug(): { lastDraw: { calls: number } };
          }
        ).debug().lastDraw.calls,
    );
    // The t (three materials), two arrow meshes, two letter meshes, the sphere's rings, the
    // axis and its handle, the corner mask: 11, where six sprites made 15.
    expect(calls).toBe(11);
    const at = JSON.parse((await canvas.getAttribute('data-letters'))!) as Record<
      string,
      [number, number]
    >;
    expect(Object.keys(at).sort()).toEqual(['u', 'v', 'w', 'x', 'y', 'z']);
    const { width, data } = decodePng(await canvas.screenshot());
    const family: Record<string, (r: number, g: number, b: number) => boolean> = {
      red: (r, g, b) => r > g + 50 && r > b + 60,
      yellow: (r, g, b) => r > 150 && g > 130 && b < 110,
      blue: (r, g, b) => b > r + 50 && b > g + 25,
    };
    const colour: Record<string, string> = {
      x: 'red',
      u: 'red',
      y: 'yellow',
      v: 'yellow',
      z: 'blue',
      w: 'blue',
    };
    for (const [letter, [cx, cy]] of Object.entries(at)) {
      // Within 9 px of the letter's centre: its colour, and its white ring (nothing else in the
      // dark view is that white but the t, which lies nearer the middle).
      let ink = 0;
      let ring = 0;
      for (let y = Math.round(cy) - 9; y <= Math.round(cy) + 9; y++)
        for (let x = Math.round(cx) - 9; x <= Math.round(cx) + 9; x++) {
          const i = (y * width + x) * 4;
          const [r, g, b] = [data[i]!, data[i + 1]!, data[i + 2]!];
          if (family[colour[letter]!]!(r, g, b)) ink++;
          if (Math.min(r, g, b) > 225) ring++;
        }
      expect(ink, letter).toBeGreaterThan(15);
      expect(ring, letter).toBeGreaterThan(3);
    }
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('the compose view', () => {
  it('frames its axis letters whole, wide and on a phone', async () => {
    const { page, context, errors } = await openSettled(browser, 'index.html?panel=compose');
    const canvas = page.locator('perspective-lab canvas').first();
    await canvas.evaluate((c) => ((c as HTMLCanvasElement).dataset.wantAnchors = ''));
    for (const width of [1190, 320]) {
      await page.setViewportSize({ width, height: 800 });
      await waitForDraw(page);
      await canvas.evaluate((c) => delete (c as HTMLCanvasElement).dataset.letters);
      // Any change draws again: P a degree further round, and back.
      const { p } = (await labState(page)) as unknown as { p: [number, number, number] };
      await setLabState(page, { p: [p[0], p[1] + 1, p[2]] });
      await setLabState(page, { p });
      await expect
        .poll(() => canvas.evaluate((c) => (c as HTMLCanvasElement).dataset.letters ?? null))
        .not.toBeNull();
      const at = JSON.parse((await canvas.getAttribute('data-letters'))!) as Record<
        string,
        [number, number]
      >;
      const box = (await canvas.boundingBox())!;
      expect(Object.keys(at).sort()).toEqual(['x', 'y', 'z']);
      // Each letter's centre at least 10 px inside the view: none is cut by its edge (the y at
      // the top was, until the camera stood further back).
      for (const [letter, [x, y]] of Object.entries(at)) {
        expect(x, `${letter} at ${width} px`).toBeGreaterThan(10);
        expect(x, `${letter} at ${width} px`).toBeLessThan(box.width - 10);
        expect(y, `${letter} at ${width} px`).toBeGreaterThan(10);
        expect(y, `${letter} at ${width} px`).toBeLessThan(box.height - 10);
      }
    }
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('dragging', () => {
  it('dragging the t turns it; every representation stays consistent; the URL follows', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    const canvas = page.locator('perspective-lab .rotation-view canvas');
    const before = await pixels(canvas);
    const s0 = await labState(page);
    const [cx, cy] = await tPoint(page);
    await drag(page, [cx, cy], [cx + 90, cy + 30]);
    await waitForDraw(page);
    const s1 = await labState(page);
    expect(s1.mode).toBe('euler');
    expect(s1.angles).not.toEqual(s0.angles);
    expect(rotationError(s1)).toBeLessThan(1e-9);
    // Continuity: a drag changes the Euler angles by a modest amount, never a jump to the other solution.
    for (let i = 0; i < 3; i++) expect(Math.abs(s1.angles[i]! - s0.angles[i]!)).toBeLessThan(120);
    expect(differs(before, await pixels(canvas))).toBe(true);
    // The address follows once the state has been still for a moment (src/app/main.ts).
    await expect
      .poll(() => new URL(page.url()).searchParams.get('angles'))
      .toBe(s1.angles.map((a) => String(Number(a.toPrecision(10)))).join(','));
    expect(errors).toEqual([]);
    await context.close();
  });

  it('dragging empty space orbits the view and leaves the state alone', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=rotation&preset=eq9');
    const canvas = page.locator('perspective-lab .rotation-view canvas');
    const box = (await canvas.boundingBox())!;
    const before = await pixels(canvas);
    const s0 = await labState(page);
    await drag(page, [box.x + 20, box.y + 20], [box.x + 140, box.y + 60]);
    await waitForDraw(page);
    expect(await labState(page)).toEqual(s0);
    expect(differs(before, await pixels(canvas))).toBe(true);
    await context.close();
  });

  it('in quaternion and axis modes a drag keeps the sign and the axis continuous', async () => {
    for (const mode of ['quat', 'axis'] as const) {
      const { page, context } = await openSettled(
        browser,
        `index.html?panel=rotation&preset=eq9&mode=${mode}`,
      );
      const [cx, cy] = await tPoint(page);
      const s0 = await labState(page);
      await drag(page, [cx, cy], [cx - 40, cy + 50], 20);
      const s1 = await labState(page);
      expect(s1.mode).toBe(mode);
      expect(rotationError(s1)).toBeLessThan(1e-9);
      if (mode === 'quat')
        expect(s1.quat.reduce((a, x, i) => a + x * s0.quat[i]!, 0)).toBeGreaterThan(0.5);
      else expect(s1.axis.reduce((a, x, i) => a + x * s0.axis[i]!, 0)).toBeGreaterThan(0);
      await context.close();
    }
  });

  it('dragging the axis handle over the sphere sets the axis and keeps the angle', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=rotation&mode=axis&axis=0,0,1&angle=50',
    );
    const canvas = page.locator('perspective-lab .rotation-view canvas');
    await canvas.evaluate((c) => ((c as HTMLCanvasElement).dataset.wantAnchors = ''));
    await setLabState(page, { angle: 50.5 });
    await setLabState(page, { angle: 50 });
    await waitForDraw(page);
    const [hx, hy] = JSON.parse((await canvas.getAttribute('data-axis-handle'))!) as [
      number,
      number,
    ];
    const box = (await canvas.boundingBox())!;
    await drag(page, [box.x + hx, box.y + hy], [box.x + hx + 60, box.y + hy - 40], 15);
    const s = await labState(page);
    expect(s.mode).toBe('axis');
    expect(s.angle).toBe(50);
    expect(Math.hypot(...s.axis)).toBeCloseTo(1, 9);
    expect(s.axis[2]).toBeLessThan(0.99); // it moved off +z
    expect(rotationError(s)).toBeLessThan(1e-9);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('each gimbal ring turns its own angle when dragged', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=gimbal&order=ZYX&frame=intrinsic&angles=20,30,40',
    );
    const canvas = page.locator('perspective-lab .gimbal-panel canvas').first();
    await canvas.evaluate((c) => ((c as HTMLCanvasElement).dataset.wantAnchors = ''));
    await setLabState(page, { angles: [20, 30, 40.5] });
    await waitForDraw(page);
    const box = (await canvas.boundingBox())!;
    for (const rotation of [0, 1, 2]) {
      await setLabState(page, { angles: [20, 30, 40 + rotation] }); // redraw, refresh anchors
      await waitForDraw(page);
      const anchors = JSON.parse((await canvas.getAttribute('data-ring-anchors'))!) as Record<
        string,
        [number, number] | null
      >;
      const a = anchors[rotation];
      expect(a, `ring ${rotation + 1} has a visible point`).toBeTruthy();
      const s0 = await labState(page);
      const from: [number, number] = [box.x + a![0], box.y + a![1]];
      await drag(page, from, [from[0] + 35, from[1] + 35], 10);
      const s1 = await labState(page);
      const changed = [0, 1, 2].filter((i) => Math.abs(s1.angles[i]! - s0.angles[i]!) > 0.5);
      expect(changed).toEqual([rotation]);
      expect(rotationError(s1)).toBeLessThan(1e-9);
    }
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('gimbal lock', () => {
  it('at lock the rings light up, the lost axis is named, and a 5° turn makes the Euler angles jump', async () => {
    const { page, context } = await openSettled(
      browser,
      'index.html?panel=gimbal&order=ZYX&frame=extrinsic&angles=30,80,20',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-action="lock-pose"]').click();
    await waitForDraw(page);
    expect((await labState(page)).angles[1]).toBe(90);
    const text = await lab.locator('[data-readout="lock-text"]').textContent();
    expect(text).toMatch(/Gimbal lock: the rings of rotations 1 and 3 turn about the same axis/);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await lab.locator('[data-action="lost-turn"]').click();
    await expect
      .poll(() => lab.locator('[data-readout="jump"]').textContent())
      .toMatch(/turned by 5°/);
    const jump = (await lab.locator('[data-readout="jump"]').textContent())!;
    const deltas = [...jump.matchAll(/([+−-]\d+(?:\.\d+)?)°/g)].map((m) =>
      Math.abs(Number(m[1]!.replace('−', '-'))),
    );
    expect(Math.max(...deltas)).toBeGreaterThan(20); // the Euler angles jump …
    expect(rotationError(await labState(page))).toBeLessThan(1e-9); // … yet still describe the t
    await page.screenshot({ path: shot('gimbal-lock'), fullPage: true });
    // Another pose (another lost axis, say): the sentence about the last jump goes (issue 26, 13).
    await setLabState(page, { order: 'XYX', angles: [10, 0, 30] });
    await expect.poll(() => lab.locator('[data-readout="jump"]').textContent()).toBe('');
    await context.close();
  });

  it('the buttons in order, animated: Go to gimbal lock, then Turn the t 5° about the lost axis', async () => {
    // Animated (no reduced motion): a frame's timestamp may precede the click; no RangeError.
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=gimbal&angles=45,60,18',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-action="lock-pose"]').click();
    expect((await labState(page)).angles).toEqual([45, 90, 18]);
    await lab.locator('[data-action="lost-turn"]').click();
    await expect
      .poll(() => lab.locator('[data-readout="jump"]').textContent(), { timeout: 10_000 })
      .toMatch(/turned by 5°/);
    const after = (await labState(page)).angles;
    expect(after).not.toEqual([45, 90, 18]);
    expect(rotationError(await labState(page))).toBeLessThan(1e-9);
    // And the race's Play runs to its end the same way.
    await lab.locator('[data-action="interp-play"]').click();
    await expect
      .poll(() => lab.locator('[data-field="interp-t"]').inputValue(), { timeout: 10_000 })
      .toBe('1');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('Euler interpolation and slerp start and end together and part in between', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=gimbal');
    const lab = page.locator('perspective-lab');
    const scrub = lab.locator('[data-field="interp-t"]');
    for (const [t, expectSame] of [
      ['0', true],
      ['0.5', false],
      ['1', true],
    ] as const) {
      await scrub.fill(t);
      const text = (await lab.locator('[data-readout="interp"]').textContent())!;
      const apart = Number(/differ by ([\d.]+)°/.exec(text)![1]);
      if (expectSame) expect(apart).toBeLessThan(0.01);
      else expect(apart).toBeGreaterThan(10);
    }
    await context.close();
  });
});

describe('bad input never crashes and never loses state', () => {
  it('every text field of the rotation panel rejects bad values with a message and keeps the state', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    const lab = page.locator('perspective-lab');
    const fields = lab.locator('.rotation-panel input[type="text"]');
    const count = await fields.count();
    expect(count).toBeGreaterThanOrEqual(10);
    for (let i = 0; i < count; i++) {
      const field = fields.nth(i);
      const name = (await field.getAttribute('name'))!;
      if (name.startsWith('sudoku')) continue;
      const s0 = await labState(page);
      for (const bad of ['abc', '', '1e999', '--3', 'NaN']) {
        await field.fill(bad);
        const message = await lab.locator(`[data-message-for="${name}"]`).textContent();
        expect(message, `${name} = ${JSON.stringify(bad)}`).toMatch(/expected|must/);
        expect(await field.getAttribute('aria-invalid')).toBe('true');
        expect(await labState(page)).toEqual(s0);
      }
      // Left with a refused value, the field puts the last valid one back and says so.
      await field.blur();
      const kept = await lab.locator(`[data-message-for="${name}"]`).textContent();
      expect(kept, name).toMatch(/kept .+, the last valid value\.$/);
      expect(await field.inputValue()).not.toBe('NaN');
      // A good value typed again clears the note.
      await field.fill(await field.inputValue());
      expect(await lab.locator(`[data-message-for="${name}"]`).textContent()).toBe('');
      await field.blur();
      expect(await lab.locator(`[data-message-for="${name}"]`).textContent()).toBe('');
    }
    // Zero vectors are refused as a whole: axis (0, 0, 0).
    await setLabState(page, { mode: 'axis', axis: [0, 0, 1], angle: 30 });
    await lab.locator('[data-field="axis-2"]').fill('0');
    // Said of the field typed in, not of the state key behind it.
    expect(await lab.locator('[data-message-for="axis-2"]').textContent()).toMatch(
      /^axis z: must not be all zeros/,
    );
    // A good value is applied as it is typed.
    await lab.locator('[data-field="angles-0"]').fill('12.5');
    expect((await labState(page)).angles[0]).toBe(12.5);
    // A decimal comma reads as a decimal point in a one-number field (issue 26, 9).
    await lab.locator('[data-field="angles-0"]').fill('3,5');
    expect((await labState(page)).angles[0]).toBe(3.5);
    expect(await lab.locator('[data-message-for="angles-0"]').textContent()).toBe('');
    await lab.locator('[data-field="angles-0"]').fill('abc');
    expect(await lab.locator('[data-message-for="angles-0"]').textContent()).toBe(
      '1st: about z: expected a number, got "abc"',
    );
    expect(errors).toEqual([]);
    await context.close();
  });

  it('bad URL values are reported and the rest of the link still applies', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=rotation&order=XYZ&angles=1,2,oops&frame=sideways',
    );
    const s = await labState(page);
    expect(s.order).toBe('XYZ');
    expect(s.frame).toBe('extrinsic');
    const status = await page
      .locator('perspective-lab')
      .evaluate((el) => el.shadowRoot!.querySelector('.status')?.textContent ?? '');
    const note = await page.locator('#link-note').textContent();
    expect(`${status} ${note}`).toMatch(/angles: expected a number/);
    expect(`${status} ${note}`).toMatch(/frame: expected one of extrinsic, intrinsic/);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('the picture follows the orientation, wide and on a phone', () => {
  it('screenshots change with the orientation', async () => {
    for (const [name, viewport] of [
      ['wide', { width: 1280, height: 900 }],
      ['phone', { width: 390, height: 844 }],
    ] as const) {
      const { page, context } = await openSettled(
        browser,
        'index.html?panel=rotation&preset=eq9',
        viewport,
      );
      const canvas = page.locator('perspective-lab .rotation-view canvas');
      const a = await pixels(canvas);
      await page.screenshot({ path: shot(`rotation-${name}-eq9`), fullPage: true });
      await setLabState(page, { preset: 'fig20' });
      await waitForDraw(page);
      const b = await pixels(canvas);
      expect(differs(a, b)).toBe(true);
      await page.screenshot({ path: shot(`rotation-${name}-fig20`), fullPage: true });
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - window.innerWidth,
      );
      expect(overflow).toBeLessThanOrEqual(0);
      await context.close();
    }
  });
});

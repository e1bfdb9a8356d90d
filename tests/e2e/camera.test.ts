/**
 * The camera panel (issue 16, §2 turned round), in Chromium: lines traced along a box in a
 * picture that the app projects from a known viewer give that viewer back; Eq 4 on a level
 * view; noisy lines give a residual and a near answer; handles move by mouse (with the loupe)
 * and by keyboard; a photo opened through the file input is shown, turned upright by its EXIF
 * orientation, and stays out of the URL; bad lines are reported with the state kept; the
 * recovered camera applies to the group and downloads as JSON.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import type { CameraDerived } from '../../src/state';
import { openPage, shot, useBrowser } from './browser';
import { centre, decodePng, labState, setLabState } from './helpers';
import { photographed } from '../state/photographed';
import { withExif } from '../support/exifBlock';

let browser: Browser;
useBrowser((b) => (browser = b));

const camera = (page: Page): Promise<CameraDerived> =>
  page.evaluate(
    () =>
      (
        document.querySelector('perspective-lab') as unknown as {
          derived: { camera: CameraDerived };
        }
      ).derived.camera,
  );

/** The text of one of the viewer's readouts on screen. */
const shown = (page: Page, key: string): Promise<string> =>
  page.locator(`perspective-lab [data-camera-value="${key}"]`).innerText();

describe('the camera panel', () => {
  it('gives back the viewer from lines traced along the green box (three vanishing points)', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=camera&yaw=25&pitch=-15&d=1.3',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-camera="trace-green"]').click();
    const c = await camera(page);
    expect(c.status).toEqual({ x: 'finite', y: 'finite', z: 'finite' });
    expect(Math.abs(c.d! - 1.3)).toBeLessThan(1e-6);
    expect(Math.abs(c.yaw! - 25)).toBeLessThan(1e-6);
    expect(Math.abs(c.pitch! + 15)).toBeLessThan(1e-6);
    expect(Math.abs(c.roll!)).toBeLessThan(1e-6);
    // On screen, with all three vanishing points marked (x off the frame: an arrow).
    expect(await shown(page, 'd')).toBe('1.30000');
    expect(await shown(page, 'yaw')).toBe('25.000°');
    expect(await shown(page, 'pitch')).toBe('−15.000°');
    expect(await lab.locator('[data-camera-vp]').count()).toBe(3);
    expect(await lab.locator('[data-camera-vp="x"] path').count()).toBe(1);
    expect(await lab.locator('[data-direction="y"]').innerText()).toContain('(0.0000, −4.8517)');
    // Placing the plate's five points gives d a second time.
    await lab.locator('[data-camera="trace-plate"]').click();
    expect((await camera(page)).circle.d).toBeCloseTo(1.3, 6);
    expect(await lab.locator('[data-readout="camera-circle"]').innerText()).toMatch(
      /From the circle: d = 1\.30000, beside the vanishing points’ d = 1\.30000/,
    );
    await page.screenshot({ path: shot('camera-green'), fullPage: true });
    // Apply: move the viewer away, the lines stay, and applying brings the viewer back.
    await setLabState(page, { yaw: 0, pitch: 0, d: 1 });
    await lab.locator('[data-camera="apply"]').click();
    const s = await labState(page);
    expect(s.yaw).toBeCloseTo(25, 6);
    expect(s.pitch).toBeCloseTo(-15, 6);
    expect(s.d).toBeCloseTo(1.3, 6);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('gives d by Eq 4 from the blue box’s two horizontal directions on a level view', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html?panel=camera');
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-camera="trace-blue"]').click();
    const c = await camera(page);
    expect(c.status.y).toBe('parallel');
    expect(c.vanishingPoints.x![0]).toBeCloseTo(Math.sqrt(3), 9);
    expect(c.vanishingPoints.z![0]).toBeCloseTo(-1 / Math.sqrt(3), 9);
    expect(c.d).toBeCloseTo(1, 9);
    expect(c.yaw).toBeCloseTo(30, 7);
    const eq4 = await lab.locator('[data-readout="camera-eq4"] annotation').first().textContent();
    expect(eq4).toContain('u_x\\,u_z = (1.7321)(-0.5774) = -1.0000 = -d^2');
    expect(eq4).toContain('d = 1.0000');
    expect(await lab.locator('[data-direction="y"]').innerText()).toContain('at infinity');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('gives a residual and a near answer for noisy lines, and flags a wrong one', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=camera&yaw=-20&pitch=-15&d=1.3',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-camera="trace-green"]').click();
    await lab.locator('[data-camera="shake"]').click();
    const c = await camera(page);
    // Two lines always meet exactly; three or more miss by a little.
    const counts = (await labState(page)).lines.reduce(
      (n, l) => ({ ...n, [l.dir]: (n[l.dir] ?? 0) + 1 }),
      {} as Record<string, number>,
    );
    expect(counts.x).toBeGreaterThanOrEqual(3);
    for (const a of ['x', 'y', 'z'] as const)
      if (counts[a]! >= 3) expect(c.rms[a]).toBeGreaterThan(1e-4);
    expect(Math.abs(c.d! - 1.3)).toBeGreaterThan(1e-5);
    expect(Math.abs(c.d! - 1.3)).toBeLessThan(0.1);
    expect(Math.abs(c.yaw! + 20)).toBeLessThan(3);
    expect(Math.abs(c.pitch! + 15)).toBeLessThan(3);
    expect(c.flagged.some(Boolean)).toBe(false);
    const meter = await lab
      .locator('[data-direction="x"] meter')
      .evaluate((m) => (m as HTMLMeterElement).value);
    expect(meter).toBeGreaterThan(0);
    // One x line turned onto a z edge's slant: flagged on screen and in the list.
    const lines = (await labState(page)).lines;
    const i = lines.findIndex((l) => l.dir === 'x');
    const wrong = lines.map((l, k) => (k === i ? { ...l, to: [l.to[0], l.to[1] + 0.3] } : l));
    await setLabState(page, { lines: wrong });
    expect((await camera(page)).flagged[i]).toBe(true);
    await expect.poll(() => lab.locator(`[data-line="${i}"].flagged`).count()).toBe(1);
    expect(await lab.locator(`[data-flagged="${i}"]`).innerText()).toContain(`x line ${i + 1}`);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('moves a line’s end by mouse drag, with the loupe, and by the keyboard alone', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=camera&yaw=25&pitch=-15&d=1.3',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-camera="trace-green"]').click();
    const before = await camera(page);
    const traced = (await labState(page)).lines[0]!;
    const handle = lab.locator('[data-handle="0:from"]');
    const [x, y] = await centre(handle);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 20, y + 12, { steps: 6 });
    // The loupe shows what is under the handle while it moves.
    expect(await lab.locator('.camera-wrap.loupe-on .loupe').isVisible()).toBe(true);
    await page.mouse.move(x + 40, y + 25, { steps: 6 });
    await page.mouse.up();
    expect(await lab.locator('.camera-wrap.loupe-on').count()).toBe(0);
    const after = await camera(page);
    const moved = (await labState(page)).lines[0]!;
    expect(moved.from[0]).toBeGreaterThan(traced.from[0] + 0.02);
    expect(moved.from[1]).toBeLessThan(traced.from[1] - 0.01);
    expect(after.d).not.toBe(before.d);
    expect(after.rms[moved.dir]).toBeGreaterThan(1e-3);

    // Keyboard only: Tab to the first handle, arrows, a direction key, Delete.
    await lab.locator('[data-camera="clear"]').focus();
    await lab.locator('[data-camera="trace-green"]').press('Enter');
    const start = (await labState(page)).lines;
    await lab.locator('[data-handle="0:from"]').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    const nudged = (await labState(page)).lines[0]!;
    const hw = (await camera(page)).halfWidth;
    expect(nudged.from[0] - start[0]!.from[0]).toBeCloseTo((2 * hw) / 200, 3);
    expect(nudged.from[1] - start[0]!.from[1]).toBeCloseTo((10 * hw) / 200, 3);
    // Focus stays on the handle through the redraws.
    expect(
      await page.evaluate(() =>
        document
          .querySelector('perspective-lab')!
          .shadowRoot!.activeElement?.getAttribute('data-handle'),
      ),
    ).toBe('0:from');
    await page.keyboard.press('z');
    expect((await labState(page)).lines[0]!.dir).toBe('z');
    await page.keyboard.press('Delete');
    expect((await labState(page)).lines).toHaveLength(start.length - 1);
    // A click on a line changes its direction: x → y.
    const dir = (await labState(page)).lines[1]!.dir;
    const line = lab.locator('[data-line="1"] .hit');
    const box = (await line.boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    expect((await labState(page)).lines[1]!.dir).toBe({ x: 'y', y: 'z', z: 'x' }[dir]);
    // A drag on empty picture draws a new line of the chosen direction.
    await lab.locator('[data-field="camera-tool:y"]').click();
    const n = (await labState(page)).lines.length;
    const svg = (await lab.locator('.camera-svg').boundingBox())!;
    await page.mouse.move(svg.x + svg.width * 0.55, svg.y + svg.height * 0.2);
    await page.mouse.down();
    await page.mouse.move(svg.x + svg.width * 0.56, svg.y + svg.height * 0.45, { steps: 8 });
    await page.mouse.up();
    const drawn = (await labState(page)).lines;
    expect(drawn).toHaveLength(n + 1);
    expect(drawn[n]!.dir).toBe('y');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('takes the reference circle’s five points from clicks, on lines too, and gives d a second time', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=camera&yaw=25&pitch=-15&d=1.3',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-camera="trace-green"]').click();
    // Where the plate's image is: its five exact points, then cleared to be clicked by hand.
    await lab.locator('[data-camera="trace-plate"]').click();
    const exact = (await labState(page)).circle;
    await setLabState(page, { circle: '' });
    const lines = (await labState(page)).lines;
    await lab.locator('[data-field="camera-tool:circle"]').click();
    const box = (await lab.locator('.camera-svg').boundingBox())!;
    const k = (380 / 1.3) * (box.width / 800); // CSS px per picture unit (extent d·tan 45° = 1.3)
    for (let i = 0; i < 5; i++)
      await page.mouse.click(
        box.x + box.width / 2 + exact[2 * i]! * k,
        box.y + box.height / 2 - exact[2 * i + 1]! * k,
      );
    const clicked = (await labState(page)).circle;
    expect(clicked).toHaveLength(10);
    clicked.forEach((x, i) => expect(Math.abs(x - exact[i]!)).toBeLessThan(2 / k));
    // The lines were left as they were, and the ellipse through the points is drawn.
    expect((await labState(page)).lines).toEqual(lines);
    expect(await lab.locator('.circle-fit').count()).toBe(1);
    const c = await camera(page);
    expect(Math.abs(c.circle.d! - 1.3)).toBeLessThan(0.1);
    expect(await lab.locator('[data-readout="camera-circle"]').innerText()).toMatch(
      /^From the circle: d = /,
    );
    expect(errors).toEqual([]);
    await context.close();
  });

  it('shows a photo opened from disk, upright by its EXIF orientation, and keeps it out of the URL', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html?panel=camera');
    // A 60 × 30 JPEG made by the browser, with an EXIF block of our own.
    const jpeg = Buffer.from(
      await page.evaluate(() => {
        const c = document.createElement('canvas');
        c.width = 60;
        c.height = 30;
        const g = c.getContext('2d')!;
        g.fillStyle = '#c33';
        g.fillRect(0, 0, 60, 30);
        g.fillStyle = '#33c';
        g.fillRect(0, 0, 20, 30);
        return c.toDataURL('image/jpeg').split(',')[1]!;
      }),
      'base64',
    );
    // "Turn 90° clockwise" (6), and a 26 mm lens in 35 mm terms (a phone's main camera).
    const file = withExif(jpeg, { orientation: 6, focal35: 26 });
    await page.locator('perspective-lab [data-camera-file]').setInputFiles({
      name: 'kitchen.jpg',
      mimeType: 'image/jpeg',
      buffer: file,
    });
    const lab = page.locator('perspective-lab');
    await expect.poll(() => lab.locator('image[data-photo="kitchen.jpg"]').count()).toBe(1);
    const note = await lab.locator('[data-readout="camera-photo"]').innerText();
    expect(note).toContain('30 × 60 pixels');
    expect(note).toContain('EXIF');
    // Half the photo's width is one unit: the frame is 1 × 2 units either side.
    const href = await lab.locator('image[data-photo]').getAttribute('href');
    expect(href).toMatch(/^blob:/);
    expect((await camera(page)).halfWidth).toBe(1);
    // Two directions drawn over the photo: the recovery works in half-widths.
    await setLabState(page, {
      lines: 'x:-0.8,0.1,0,0.2;x:-0.8,-0.5,0,-0.3;z:0.8,0.1,0.2,0.2;z:0.8,-0.5,0.2,-0.3',
    });
    const c = await camera(page);
    expect(c.d).not.toBeNull();
    expect(c.fov).toBeCloseTo((2 * Math.atan(1 / c.d!) * 180) / Math.PI, 9);
    expect(await shown(page, 'd')).toContain('half-widths');
    // The file's own field of view beside the recovered one: 26 mm on a 30 × 60 upright photo
    // spans 43.27·30/√(30² + 60²) = 19.35 mm of film, 2·atan(19.35/52) = 40.8°.
    const claimed =
      (2 * Math.atan((Math.hypot(36, 24) * 30) / Math.hypot(30, 60) / 52) * 180) / Math.PI;
    expect(claimed).toBeCloseTo(40.8, 1);
    expect(await lab.locator('[data-readout="camera-warnings"]').innerText()).toContain(
      `The file says its camera’s lens is 26 mm in 35 mm terms (EXIF): a horizontal field of view of 40.8° for this photo; the lines give ${c.fov!.toFixed(1)}°, ${Math.abs(c.fov! - claimed).toFixed(1)}° ${c.fov! > claimed ? 'wider' : 'narrower'}`,
    );
    // The address follows the state once it is still.
    await expect.poll(() => page.url()).toContain('lines=x:-0.8,0.1,0,0.2;');
    expect(page.url()).not.toMatch(/blob|data:|kitchen|photo/);
    await page.screenshot({ path: shot('camera-photo'), fullPage: true });
    // Back to the group's picture: the photo is gone and its URL revoked.
    await lab.locator('[data-camera="own-picture"]').click();
    expect(await lab.locator('image[data-photo]').count()).toBe(0);
    // d = 1 and fov 90: the group's picture is tan 45° = 1 unit either side.
    expect((await camera(page)).halfWidth).toBeCloseTo(1, 12);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('reports malformed lines and a file that is not an image, with the state kept', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=camera&lines=x:0,0,0,0;z:1,2,3,4&yaw=10',
    );
    const lab = page.locator('perspective-lab');
    expect(await lab.locator('[part="status"], .status').first().innerText()).toMatch(
      /lines: line 1 has two equal ends/,
    );
    const s = await labState(page);
    expect(s.lines).toEqual([]);
    expect(s.yaw).toBe(10);
    // setState refuses and keeps what is drawn.
    await lab.locator('[data-camera="trace-blue"]').click();
    const drawn = (await labState(page)).lines;
    const thrown = await page.evaluate(() => {
      try {
        (
          document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
        ).setState({
          lines: 'x:1,1,2',
        });
        return null;
      } catch (e) {
        return e instanceof RangeError ? e.message : String(e);
      }
    });
    expect(thrown).toMatch(/^lines: line 1: expected two or more points u,v/);
    expect((await labState(page)).lines).toEqual(drawn);
    // Too few vanishing points, said in words.
    await setLabState(page, { lines: 'x:0,0,1,0;x:0,1,1,1;z:0,0,1,1;z:1,0,0,1' });
    expect(await lab.locator('[data-readout="camera-problem"]').innerText()).toMatch(
      /Too few vanishing points.*x’s lines are parallel/,
    );
    expect(await lab.locator('[data-camera="apply"]').isDisabled()).toBe(true);
    // A text file is not an image.
    await page.locator('perspective-lab [data-camera-file]').setInputFiles({
      name: 'notes.txt',
      mimeType: 'text/plain',
      buffer: Buffer.from('hello'),
    });
    await expect
      .poll(() => lab.locator('[part="status"], .status').first().innerText())
      .toMatch(/notes\.txt is not an image/);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('downloads the recovered camera as JSON, with three.js’s parameters', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=camera&yaw=25&pitch=-15&d=1.3',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-camera="trace-green"]').click();
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      lab.locator('[data-camera="export"]').click(),
    ]);
    expect(download.suggestedFilename()).toBe('camera.json');
    const json = JSON.parse(readFileSync((await download.path())!, 'utf8'));
    expect(json.d).toBeCloseTo(1.3, 8);
    expect(json.yaw).toBeCloseTo(25, 7);
    expect(json.pitch).toBeCloseTo(-15, 7);
    expect(json.units).toBe('picture units of Eq 1');
    // The group's own picture at fov 90 is 1.3 · tan 45° = 1.3 units either side of its centre.
    expect(json.horizontalFov).toBeCloseTo(90, 6);
    // Its frame: 380 by 280 of the picture's 800 × 600 units, inside a 20-unit margin.
    expect(json.threejs.aspect).toBeCloseTo(380 / 280, 9);
    expect(json.threejs.fov).toBeCloseTo((2 * Math.atan(280 / 380) * 180) / Math.PI, 6);
    expect(Math.hypot(...json.threejs.quaternion)).toBeCloseTo(1, 12);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('lines of many points and the lens (issue 28)', () => {
  const asText = (lines: ReturnType<typeof photographed>): string =>
    lines
      .map(
        (l) =>
          `${l.dir}:${('points' in l ? l.points : [l.from, l.to])
            .flat()
            .map((x) => Number(x.toPrecision(10)))
            .join(',')}`,
      )
      .join(';');

  it('fits a barrel lens from bent edges, draws them as curves and straightened, and gives the camera with its ±', async () => {
    const lines = photographed({
      yaw: 25,
      pitch: -15,
      d: 1.3,
      k1: -0.05,
      n: 6,
      noise: 0.0005,
      seed: 5,
    });
    const { page, context, errors } = await openPage(
      browser,
      `index.html?panel=camera&yaw=25&pitch=-15&d=1.3&lens=fit&lines=${asText(lines)}`,
    );
    const lab = page.locator('perspective-lab');
    const c = await camera(page);
    expect(c.lens.fitted).toBe(true);
    expect(Math.abs(c.lens.k1 + 0.05)).toBeLessThan(3 * c.lens.sigma! + 1e-4);
    const u = c.uncertainty;
    expect(u.d).toBeGreaterThan(0);
    expect(Math.abs(c.d! - 1.3)).toBeLessThan(4 * u.d!);
    expect(Math.abs(c.yaw! - 25)).toBeLessThan(4 * u.yaw!);
    // On screen: the fitted k₁ with its ±, and ± beside the viewer's numbers.
    expect(await lab.locator('[data-readout="camera-lens"]').innerText()).toMatch(
      /^Fitted: k₁ = −0\.0\d{3} ± [\d.]+ \(barrel\); the corrected points lie [\d.]+/,
    );
    expect(await shown(page, 'd')).toMatch(/^1\.\d{5} ± 0\.\d+$/);
    expect(await shown(page, 'yaw')).toMatch(/^2\d\.\d{3}° ± [\d.]+°$/);
    // Each edge is drawn as the lens bends a straight line (a curve through its points), and
    // dashed and straight as corrected, until asked not to.
    const path = await lab.locator('[data-line="0"] .stroke').getAttribute('d');
    expect(path!.match(/L/g)).toHaveLength(32);
    expect(await lab.locator('[data-corrected]').count()).toBe(lines.length);
    expect(await lab.locator('[data-handle^="0:"]').count()).toBe(6);
    await page.screenshot({ path: shot('camera-lens'), fullPage: true });
    await lab.locator('[data-field="lens-corrected"]').uncheck();
    expect(await lab.locator('[data-corrected]').count()).toBe(0);
    // None: the same bent lines give a different camera, and no straight edges.
    await lab.locator('[data-field="lens:none"]').click();
    const pinhole = await camera(page);
    expect(pinhole.lens.k1).toBe(0);
    expect(Math.abs(pinhole.d! - c.d!)).toBeGreaterThan(0.01);
    expect(pinhole.lens.rms!).toBeGreaterThan(c.lens.rms!);
    // As given: starts from the fitted value; a typed k₁ is taken, a bad one refused.
    await lab.locator('[data-field="lens:fit"]').click();
    await lab.locator('[data-field="lens:given"]').click();
    expect((await labState(page)).lens).toBeCloseTo(c.lens.k1, 5);
    const field = lab.locator('input[data-field="lens-k1"]');
    await field.fill('-0.05');
    await field.press('Enter');
    expect((await labState(page)).lens).toBe(-0.05);
    await field.fill('9');
    await field.press('Enter');
    expect((await labState(page)).lens).toBe(-0.05);
    expect(await lab.locator('[data-message-for="lens-k1"]').innerText()).toMatch(
      /^k₁: expected a number from -5 to 5/,
    );
    expect(errors).toEqual([]);
    await context.close();
  });

  it('traces a line of many points by clicks, adds and removes points from the keyboard', async () => {
    const { page, context, errors } = await openPage(browser, 'index.html?panel=camera');
    const lab = page.locator('perspective-lab');
    const svg = (await lab.locator('.camera-svg').boundingBox())!;
    const at = (fx: number, fy: number): [number, number] => [
      svg.x + svg.width * fx,
      svg.y + svg.height * fy,
    ];
    // Three clicks along an edge: the first waits, the second makes the line, the third adds.
    await page.mouse.click(...at(0.2, 0.7));
    expect(await lab.locator('[data-pending]').count()).toBe(1);
    expect((await labState(page)).lines).toHaveLength(0);
    await page.mouse.click(...at(0.8, 0.7));
    await page.mouse.click(...at(0.5, 0.72));
    let lines = (await labState(page)).lines;
    expect(lines).toHaveLength(1);
    expect(lines[0]!.dir).toBe('x');
    expect(lines[0]!.points).toHaveLength(3);
    // In order along the line: the third click went between the two ends.
    expect(lines[0]!.points[1]![0]).toBeGreaterThan(lines[0]!.points[0]![0]);
    expect(lines[0]!.points[1]![0]).toBeLessThan(lines[0]!.points[2]![0]);
    // Escape ends it: the next two clicks make a new line, of the tool's direction.
    await page.keyboard.press('Escape');
    await lab.locator('[data-field="camera-tool:y"]').click();
    await page.mouse.click(...at(0.3, 0.2));
    await page.mouse.click(...at(0.32, 0.5));
    lines = (await labState(page)).lines;
    expect(lines.map((l) => [l.dir, l.points.length])).toEqual([
      ['x', 3],
      ['y', 2],
    ]);
    // A click on a line's point goes on adding to that line.
    await lab.locator('[data-handle="0:to"]').click();
    await page.mouse.click(...at(0.65, 0.71));
    expect((await labState(page)).lines[0]!.points).toHaveLength(4);
    // Keyboard: + adds a point beside the focused one, Delete removes a point, then the line.
    await lab.locator('[data-handle="1:from"]').focus();
    await page.keyboard.press('+');
    lines = (await labState(page)).lines;
    expect(lines[1]!.points).toHaveLength(3);
    expect(
      await page.evaluate(() =>
        document
          .querySelector('perspective-lab')!
          .shadowRoot!.activeElement?.getAttribute('data-handle'),
      ),
    ).toBe('1:1');
    await page.keyboard.press('ArrowLeft');
    expect((await labState(page)).lines[1]!.points[1]![0]).toBeLessThan(lines[1]!.points[1]![0]);
    await page.keyboard.press('Delete');
    expect((await labState(page)).lines[1]!.points).toHaveLength(2);
    await lab.locator('[data-handle="1:to"]').focus();
    await page.keyboard.press('Delete');
    expect((await labState(page)).lines).toHaveLength(1);
    // The line of four points reads back from its link.
    await expect.poll(() => page.url()).toMatch(/lines=x:[-\d.e]+(,[-\d.e]+){7}(&|$)/);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('the picture panel’s export, traced as a photo (issue 28)', () => {
  it('gives back the viewer that drew it: the exported PNG’s half-width is the picture’s extent', async () => {
    const view = 'yaw=25&pitch=-15&d=1.3';
    const picture = await openPage(browser, `index.html?panel=picture&${view}`);
    const [download] = await Promise.all([
      picture.page.waitForEvent('download'),
      picture.page.locator('perspective-lab [data-download="picture-png"]').click(),
    ]);
    const png = readFileSync((await download.path())!);
    await picture.context.close();

    const { page, context, errors } = await openPage(browser, `index.html?panel=camera&${view}`);
    const lab = page.locator('perspective-lab');
    // The green box traced exactly on the group's own picture (units of Eq 1, frame ±extent).
    await lab.locator('[data-camera="trace-green"]').click();
    const own = await camera(page);
    const extent = own.halfWidth;
    expect(extent).toBeCloseTo(1.3, 12);
    const traced = (await labState(page)).lines;
    // The exported picture opened as a photo: half its width is 1 unit.
    await lab.locator('[data-camera-file]').setInputFiles({
      name: 'picture.png',
      mimeType: 'image/png',
      buffer: png,
    });
    await expect.poll(() => lab.locator('image[data-photo="picture.png"]').count()).toBe(1);
    const lines = traced.map((l) => ({
      dir: l.dir,
      points: l.points.map(([u, v]) => [u / extent, v / extent] as [number, number]),
    }));
    await setLabState(page, { lines });
    // Each line lies on the drawn edge in the photo: ink within 2 px of its middle.
    const img = decodePng(png);
    const inkNear = (u: number, v: number): boolean => {
      const x0 = Math.round(((u + 1) * img.width) / 2);
      const y0 = Math.round(img.height / 2 - (v * img.width) / 2);
      for (let y = y0 - 2; y <= y0 + 2; y++)
        for (let x = x0 - 2; x <= x0 + 2; x++) {
          const i = 4 * (y * img.width + x);
          if (Math.min(img.data[i]!, img.data[i + 1]!, img.data[i + 2]!) < 170) return true;
        }
      return false;
    };
    for (const l of lines) {
      const [a, b] = [l.points[0]!, l.points[l.points.length - 1]!];
      expect(inkNear((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)).toBe(true);
    }
    const c = await camera(page);
    expect(c.halfWidth).toBe(1);
    expect(Math.abs(c.d! * extent - 1.3) / 1.3).toBeLessThan(0.005);
    expect(Math.abs(c.fov! - 90) / 90).toBeLessThan(0.005);
    expect(c.yaw!).toBeCloseTo(25, 6);
    expect(c.pitch!).toBeCloseTo(-15, 6);
    expect(errors).toEqual([]);
    await context.close();
  });
});

/**
 * The perspective lab in a real browser: the Table 1 and Fig 7 presets show the article's
 * figures, dragging the viewer moves the picture exactly as the core says, linear ↔ Airy keeps the
 * state, and the solid views render and agree with the wireframe at sampled points.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import type { Vec3 } from '../../src/core';
import {
  PICTURE_PROJECTIONS,
  airyRadius,
  figure6Boxes,
  pictureHalfWidth,
  projectAiry,
  projectLinear,
  projector,
  toViewer,
} from '../../src/core';
import { openPage, openSettled, readoutTex, shot, useBrowser } from './browser';
import { differs, drag, labState, pixels, setLabState, waitForDraw } from './helpers';

const DEG = Math.PI / 180;
let browser: Browser;
useBrowser((b) => (browser = b));

/** Table 1's rows as shown: [label, x, y, z, u, v]. */
async function table1(page: Page): Promise<string[][]> {
  return page
    .locator('perspective-lab table.table1 tr[data-corner]')
    .evaluateAll((rows) =>
      rows.map((r) => [...r.querySelectorAll('td')].map((td) => td.textContent ?? '')),
    );
}

/** The centre of a corner marker in picture units, read back from the SVG. */
async function cornerImage(page: Page, id: string): Promise<[number, number]> {
  return page.evaluate((cid) => {
    const root = document.querySelector('perspective-lab')!.shadowRoot!;
    const c = root.querySelector(`.picture-svg circle[data-corner="${cid}"]`)!;
    return [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))] as [number, number];
  }, id);
}

describe('presets show the article’s figures (§2)', () => {
  it('table1: Table 1 (with z = 4, note 2) and the blue box’s vanishing points (W1, W2)', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=picture&preset=table1',
    );
    const rows = await table1(page);
    expect(rows.map((r) => r.slice(1).join(' '))).toEqual([
      '1.000 −1.000 4.000 0.250 −0.250',
      '1.866 −1.000 4.500 0.415 −0.222',
      '1.366 −1.000 5.366 0.255 −0.186',
      '0.500 −1.000 4.866 0.103 −0.206',
    ]);
    const vp = await readoutTex(page, 'vanishing');
    expect(vp).toContain('blue right-hand edges: (1.732,\\ 0.000)');
    expect(vp).toContain('blue left-hand edges: (-0.577,\\ 0.000)');
    expect(vp).toContain('green left-hand edges: (0.000,\\ 0.000)');
    expect(vp).toMatch(/u_g = -0\.5774,\\quad -d\^2\/u_b = -0\.5774/);
    await page.screenshot({ path: shot('picture-table1'), fullPage: true });
    expect(errors).toEqual([]);
    await context.close();
  });

  it('fig7: 3 m lower, looking up 30°: (0.381, −0.106) and the third vanishing point (0, √3) (W3)', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=picture&preset=fig7');
    const rows = await table1(page);
    // Eq 5 per corner: the scene point, the turned point, the picture point (W3).
    expect(rows[1]!.slice(1)).toEqual([
      '1.866',
      '−1.000',
      '4.500',
      '1.866',
      '−0.518',
      '4.897',
      '0.381',
      '−0.106',
    ]);
    expect(
      await page
        .locator('perspective-lab table.table1 th')
        .evaluateAll((t) => t.map((x) => x.textContent)),
    ).toEqual(['corner', 'x', 'y', 'z', 'x′', 'y′', 'z′', 'u', 'v']);
    // And for a worksheet: the same numbers as CSV and as LaTeX.
    const lab = page.locator('perspective-lab');
    const [csv] = await Promise.all([
      page.waitForEvent('download'),
      lab.locator('[data-download="table1-csv"]').click(),
    ]);
    expect(csv.suggestedFilename()).toBe('table1.csv');
    const text = readFileSync((await csv.path())!, 'utf8');
    // A UTF-8 byte-order mark (x′ reads right in a spreadsheet), and numbers with the ASCII minus.
    expect(text.split('\r\n')[0]).toBe('\uFEFFcorner,x,y,z,x′,y′,z′,u,v');
    expect(text).toContain('blue top 2,1.866,-1.000,4.500,1.866,-0.518,4.897,0.381,-0.106\r\n');
    expect(text).not.toContain('−');
    const [tex] = await Promise.all([
      page.waitForEvent('download'),
      lab.locator('[data-download="table1-latex"]').click(),
    ]);
    const latex = readFileSync((await tex.path())!, 'utf8');
    // The picture itself, as a standalone SVG file with its paint written in.
    const [svgFile] = await Promise.all([
      page.waitForEvent('download'),
      lab.locator('[data-download="picture-svg"]').click(),
    ]);
    expect(svgFile.suggestedFilename()).toBe('picture.svg');
    const svg = readFileSync((await svgFile.path())!, 'utf8');
    expect(svg).toMatch(/^<\?xml[^>]*>\n<svg [^>]*xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
    // Cut to the frame: half its width is the picture’s extent, as the camera panel assumes.
    expect(svg).toContain('viewBox="20 0 760 600"');
    expect(svg).not.toMatch(/data-|class=/);
    // Every edge of the boxes and the four corners of Table 1, drawn where the page draws them.
    const paths = await lab.locator('.picture-svg .scene-lines path').count();
    expect((svg.match(/<path /g) ?? []).length).toBeGreaterThanOrEqual(paths);
    const corner = await cornerImage(page, 'blue-2');
    expect(svg).toContain(`cx="${corner[0]}" cy="${corner[1]}"`);
    expect(svg).toMatch(/stroke="rgb\(/);
    expect(latex).toContain('\\begin{tabular}{lrrrrrrrr}');
    expect(latex).toContain(
      'blue top 2 & 1.866 & $-$1.000 & 4.500 & 1.866 & $-$0.518 & 4.897 & 0.381 & $-$0.106 \\\\',
    );
    expect(await readoutTex(page, 'vanishing')).toContain('blue verticals: (0.000,\\ 1.732)');
    await context.close();
  });
});

describe('vanishing points you can see (issue 13)', () => {
  it('labels never overlap each other or the boxes; off the picture, an arrow with coordinates; construction lines on request', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=picture&preset=table1&fov=140',
    );
    const boxes = () =>
      page.evaluate(() => {
        const root = document.querySelector('perspective-lab')!.shadowRoot!;
        const svg = root.querySelector('.picture-svg')! as SVGSVGElement;
        const r = svg.getBoundingClientRect();
        const s = 800 / r.width;
        const rect = (e: Element) => {
          const b = e.getBoundingClientRect();
          return {
            x0: (b.left - r.left) * s,
            y0: (b.top - r.top) * s,
            x1: (b.right - r.left) * s,
            y1: (b.bottom - r.top) * s,
          };
        };
        const labels = [...svg.querySelectorAll('.vp text')].map(rect);
        // Each box's outline: the extent of its edges, by colour.
        const byColour = new Map<string, { x0: number; y0: number; x1: number; y1: number }>();
        for (const p of svg.querySelectorAll('.scene-lines path')) {
          const b = rect(p);
          const c = p.getAttribute('stroke')!;
          const o = byColour.get(c);
          byColour.set(
            c,
            o
              ? {
                  x0: Math.min(o.x0, b.x0),
                  y0: Math.min(o.y0, b.y0),
                  x1: Math.max(o.x1, b.x1),
                  y1: Math.max(o.y1, b.y1),
                }
              : b,
          );
        }
        return {
          labels,
          boxes: [...byColour.values()],
          texts: [...svg.querySelectorAll('.vp text')].map((t) => t.textContent),
        };
      });
    const hit = (a: { x0: number; y0: number; x1: number; y1: number }, b: typeof a) =>
      a.x0 < b.x1 - 0.5 && b.x0 < a.x1 - 0.5 && a.y0 < b.y1 - 0.5 && b.y0 < a.y1 - 0.5;
    const wide = await boxes();
    expect(wide.labels.length).toBeGreaterThanOrEqual(3);
    for (let i = 0; i < wide.labels.length; i++) {
      for (let j = i + 1; j < wide.labels.length; j++)
        expect(hit(wide.labels[i]!, wide.labels[j]!), `${wide.texts[i]} / ${wide.texts[j]}`).toBe(
          false,
        );
      for (const b of wide.boxes)
        expect(hit(wide.labels[i]!, b), `${wide.texts[i]} on a box`).toBe(false);
    }
    // A narrow field of view puts the blue box's right-hand vanishing point (1.732, 0) off the picture.
    await setLabState(page, { fov: 60 });
    const arrow = page.locator('perspective-lab .vp.off-frame[data-vp="blue-0"]');
    await expect.poll(() => arrow.count()).toBe(1);
    expect(await arrow.locator('text tspan').allTextContents()).toEqual([
      '(1.732, 0.000)',
      'off the picture',
    ]);
    expect(await arrow.locator('path').count()).toBe(1);
    // Construction lines: each blue right-hand edge carried on to (1.732, 0).
    await page.locator('perspective-lab [data-field="construction"]').check();
    expect(
      await page.locator('perspective-lab .construction line[data-construction="blue-0"]').count(),
    ).toBe(4);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('vanishing points that coincide', () => {
  it('share one label naming their families, at least 12 px on a phone and clear of the others (issue 26, item 11)', async () => {
    for (const viewport of [
      { width: 1200, height: 900 },
      { width: 375, height: 900 },
    ]) {
      // Looking up 30°: the verticals of all three boxes meet at (0, 1.732), above the picture.
      const { page, context, errors } = await openPage(
        browser,
        'index.html?panel=picture&preset=table1&pitch=30',
        viewport,
      );
      const labels = await page.evaluate(() =>
        [
          ...document
            .querySelector('perspective-lab')!
            .shadowRoot!.querySelectorAll<SVGTextElement>('.picture-svg .vp text'),
        ].map((t) => {
          const svg = t.ownerSVGElement!;
          const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
          const r = t.getBoundingClientRect();
          return {
            lines: [...t.querySelectorAll('tspan')].map((s) => s.textContent),
            px: parseFloat(getComputedStyle(t).fontSize) * scale,
            box: { x: r.x, y: r.y, w: r.width, h: r.height },
            inside:
              r.left >= svg.getBoundingClientRect().left - 1 &&
              r.right <= svg.getBoundingClientRect().right + 1,
          };
        }),
      );
      const above = labels.filter((l) => l.lines[0]!.startsWith('(0.000, 1.732)'));
      expect(above, JSON.stringify(labels)).toHaveLength(1);
      expect(above[0]!.lines).toEqual([
        '(0.000, 1.732)',
        'off the picture',
        'green, blue, red verticals',
      ]);
      for (const l of labels) {
        expect(l.px, l.lines.join(' ')).toBeGreaterThanOrEqual(11.95);
        expect(l.inside, l.lines.join(' ')).toBe(true);
      }
      for (let i = 0; i < labels.length; i++)
        for (let j = i + 1; j < labels.length; j++) {
          const [a, b] = [labels[i]!.box, labels[j]!.box];
          const meet = a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
          expect(meet, `${labels[i]!.lines[0]} / ${labels[j]!.lines[0]}`).toBe(false);
        }
      expect(errors).toEqual([]);
      await context.close();
    }
  });
});

describe('a vanishing point off the picture', () => {
  it('is labelled beside its own arrow, never nearer another family’s point (issue 26, item 11)', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=picture&preset=table1',
      { width: 1280, height: 900 },
    );
    // Each label, its arrow or point, in screen px.
    const marks = await page.evaluate(() =>
      [
        ...document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelectorAll<SVGGElement>('.picture-svg .vp'),
      ].map((g) => {
        const mark = (g.querySelector('path') ??
          g.querySelector('circle'))!.getBoundingClientRect();
        const text = g.querySelector('text')?.getBoundingClientRect();
        return {
          id: g.dataset.vp,
          off: g.classList.contains('off-frame'),
          label: [...g.querySelectorAll('text tspan')].map((t) => t.textContent).join(' '),
          at: [mark.x + mark.width / 2, mark.y + mark.height / 2] as [number, number],
          box: text ? { x: text.x, y: text.y, w: text.width, h: text.height } : null,
        };
      }),
    );
    /** From a point to the nearest point of a box. */
    const gap = (p: readonly [number, number], b: { x: number; y: number; w: number; h: number }) =>
      Math.hypot(
        Math.max(b.x - p[0], 0, p[0] - b.x - b.w),
        Math.max(b.y - p[1], 0, p[1] - b.y - b.h),
      );
    const off = marks.filter((m) => m.off && m.box);
    expect(new Set(off.map((m) => m.label))).toEqual(
      new Set(['(−1.732, 0.000) off the picture', '(1.732, 0.000) off the picture']),
    );
    const right = off.find((m) => m.label.startsWith('(1.732'))!;
    // The blue family's point far to the right: its label ends by its arrow.
    expect(gap(right.at, right.box!)).toBeLessThan(24);
    for (const m of off)
      for (const other of marks.filter((o) => !o.off))
        expect(
          gap(m.at, m.box!),
          `${m.label}: nearer its arrow than ${other.label || other.id}`,
        ).toBeLessThan(gap(other.at, m.box!));
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('the viewer', () => {
  it('dragging the aim and the eye moves the picture exactly as the core projects it', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=lab&preset=table1',
    );
    const lab = page.locator('perspective-lab');
    const canvas = lab.locator('.scene-panel canvas');
    await canvas.scrollIntoViewIfNeeded();
    await canvas.evaluate((c) => ((c as HTMLCanvasElement).dataset.wantAnchors = ''));
    await setLabState(page, { d: 1.01 });
    await setLabState(page, { d: 1 });
    await waitForDraw(page);
    const box = (await canvas.boundingBox())!;
    const handles = JSON.parse((await canvas.getAttribute('data-handles'))!) as Record<
      string,
      [number, number]
    >;
    const before = await cornerImage(page, 'blue-2');
    await drag(
      page,
      [box.x + handles.aim![0], box.y + handles.aim![1]],
      [box.x + handles.aim![0] - 30, box.y + handles.aim![1] - 20],
      8,
    );
    await waitForDraw(page);
    const s1 = await labState(page);
    expect(s1.yaw !== 0 || s1.pitch !== 0).toBe(true);
    const handles2 = JSON.parse((await canvas.getAttribute('data-handles'))!) as Record<
      string,
      [number, number]
    >;
    await drag(
      page,
      [box.x + handles2.eye![0], box.y + handles2.eye![1]],
      [box.x + handles2.eye![0] + 25, box.y + handles2.eye![1] + 10],
      8,
    );
    await waitForDraw(page);
    const s = await labState(page);
    expect(s.eye[0] !== 0 || s.eye[2] !== 0).toBe(true);
    expect(s.eye[1]).toBe(0); // a plain drag keeps the eye's height
    // The corner's image in the SVG is where the core says it is.
    const corner = figure6Boxes().find((b) => b.name === 'blue')!.corners[1]!;
    const uv = projectLinear(toViewer(corner, s.eye as Vec3, s.yaw * DEG, s.pitch * DEG), s.d)!;
    const k = (800 / 2 - 20) / (s.d * Math.tan((Math.min(s.fov / 2, 85) * Math.PI) / 180));
    const want = [400 + k * uv[0], 300 - k * uv[1]];
    // The picture catches up with the last state (at once on screen; on a busy machine a frame
    // or two later), and then sits exactly where the core projects the corner.
    await expect
      .poll(async () => {
        const at = await cornerImage(page, 'blue-2');
        return Math.max(Math.abs(at[0]! - want[0]!), Math.abs(at[1]! - want[1]!));
      })
      .toBeLessThan(5e-7);
    const after = await cornerImage(page, 'blue-2');
    expect(after).not.toEqual(before);
    expect(after[0]).toBeCloseTo(want[0]!, 6);
    expect(after[1]).toBeCloseTo(want[1]!, 6);
    // And Table 1 follows.
    const rows = await table1(page);
    expect(rows[1]!.at(-2)).toBe(uv[0].toFixed(3).replace('-', '−'));
    expect(errors).toEqual([]);
    await context.close();
  });

  it('keyboard: W moves forward, arrows turn, [ ] change d', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=scene&preset=table1');
    const canvas = page.locator('perspective-lab .scene-panel canvas');
    await canvas.focus();
    await page.keyboard.press('w');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press(']');
    const s = await labState(page);
    expect(s.eye[2]).toBeCloseTo(0.25, 9);
    expect(s.yaw).toBe(5);
    expect(s.d).toBeCloseTo(1.1, 9);
    await context.close();
  });
});

describe('linear and Airy', () => {
  it('switching changes the picture and keeps the state', async () => {
    const { page, context } = await openSettled(
      browser,
      'index.html?panel=picture&preset=fig23&projection=linear',
    );
    const lab = page.locator('perspective-lab');
    const paths = () =>
      lab
        .locator('.picture-svg path[data-line]')
        .evaluateAll((ps) => ps.map((p) => p.getAttribute('d')));
    const linear = await paths();
    const s0 = await labState(page);
    await lab.locator('[data-field="projection:airy"]').click();
    const airy = await paths();
    const s1 = await labState(page);
    expect(s1).toEqual({ ...s0, projection: 'airy' });
    expect(airy).not.toEqual(linear);
    // Airy bends straight edges: its paths have many more points.
    const count = (ds: (string | null)[]) =>
      ds.reduce((n, d) => n + (d?.match(/L/g)?.length ?? 0), 0);
    expect(count(airy)).toBeGreaterThan(count(linear));
    await lab.locator('[data-field="projection:linear"]').click();
    expect(await paths()).toEqual(linear);
    await context.close();
  });

  it('the solid views render and agree with the wireframe at sampled points', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=picture&preset=table1&fov=120',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-field="projection:airy"]').click();
    await waitForDraw(page);
    const s = await labState(page);
    const probe = async (which: 'linear' | 'airy', p: Vec3): Promise<[number, number, number]> => {
      const canvas = lab.locator(`canvas[data-solid="${which}"]`);
      await canvas.scrollIntoViewIfNeeded();
      await waitForDraw(page);
      const half =
        which === 'linear'
          ? Math.tan(((s.fov / 2) * Math.PI) / 180)
          : airyRadius(((s.fov / 2) * Math.PI) / 180);
      const uv = which === 'linear' ? projectLinear(p)! : projectAiry(p)!;
      return canvas.evaluate(
        (c, [u, v, hw]) => {
          const el = c as HTMLCanvasElement;
          const aspect = el.width / el.height;
          const x = Math.round(((u / hw + 1) / 2) * el.width);
          const y = Math.round(((1 - v / (hw / aspect)) / 2) * el.height);
          const d = el.getContext('2d')!.getImageData(x, y, 1, 1).data;
          return [d[0]!, d[1]!, d[2]!] as [number, number, number];
        },
        [uv[0], uv[1], half] as const,
      );
    };
    const boxes = figure6Boxes();
    const faceCentre = (name: string): Vec3 => {
      const b = boxes.find((x) => x.name === name)!;
      const c = b.corners;
      // The middle of the face nearest the eye: corners 0, 1, 5, 4 (front), nudged towards the eye.
      const m = [0, 1, 5, 4]
        .map((i) => c[i]!)
        .reduce((a, p) => [a[0] + p[0] / 4, a[1] + p[1] / 4, a[2] + p[2] / 4] as Vec3, [
          0, 0, 0,
        ] as Vec3);
      return [m[0] * 0.995, m[1] * 0.995, m[2] * 0.995];
    };
    for (const which of ['linear', 'airy'] as const) {
      const green = await probe(which, faceCentre('green'));
      const blue = await probe(which, faceCentre('blue'));
      const sky = await probe(which, [0, 3, 5]);
      expect(green[1], `${which}: green box is green`).toBeGreaterThan(green[0] + 20);
      expect(green[1]).toBeGreaterThan(green[2]);
      expect(blue[2], `${which}: blue box is blue`).toBeGreaterThan(blue[0] + 40);
      expect(sky[2], `${which}: sky behind`).toBeGreaterThan(200);
    }
    await lab.locator('section:has(canvas[data-solid])').screenshot({ path: shot('solid-views') });
    expect(errors).toEqual([]);
    await context.close();
  });

  it('fields of view past 180° show Airy and say why linear cannot', async () => {
    const { page, context } = await openSettled(
      browser,
      'index.html?panel=picture&preset=fig23&fov=220',
    );
    const captions = await page
      .locator('perspective-lab .solid-views figcaption')
      .allTextContents();
    expect(captions[0]).toMatch(/cannot show 220°/);
    expect(captions[1]).toMatch(/Airy \(Eq 26\), 220°/);
    await page.screenshot({ path: shot('picture-airy-220'), fullPage: true });
    await context.close();
  });
});

describe('every map of the picture sphere (issue 29)', () => {
  /** The maps beyond the article's two (linear perspective and Airy's). */
  const MAPS = PICTURE_PROJECTIONS.filter((k) => k !== 'linear' && k !== 'airy');

  it('draws the scene through each map, wireframe and solid alike, keeping the viewer', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=picture&preset=table1&fov=120',
    );
    const lab = page.locator('perspective-lab');
    const s0 = await labState(page);
    const boxes = figure6Boxes();
    const green = boxes.find((x) => x.name === 'green')!.corners;
    // The middle of the green box's front face, nudged towards the eye.
    const face = [0, 1, 5, 4]
      .map((i) => green[i]!)
      .reduce((a, p) => [a[0] + p[0] / 4, a[1] + p[1] / 4, a[2] + p[2] / 4] as Vec3, [
        0, 0, 0,
      ] as Vec3)
      .map((x) => x * 0.995) as unknown as Vec3;
    // Each map's wireframe and solid picture, to compare: no two maps draw the same (linear's
    // wireframe too: its solid view is the left one, beside each of the others).
    const drawn = new Map<string, { svg: string; solid: Buffer | null }>();
    const wireframe = () =>
      lab
        .locator('.picture-svg .scene-lines path')
        .evaluateAll((ps) => ps.map((p) => p.getAttribute('d')).join(' '));
    drawn.set('linear', { svg: await wireframe(), solid: null });
    for (const map of [...MAPS, 'airy'] as const) {
      await lab.locator('select[data-field="projection-map"]').selectOption(map);
      const s = await labState(page);
      expect(s, map).toEqual({ ...s0, projection: map });
      expect(await lab.locator('.picture-svg .scene-lines path').count(), map).toBeGreaterThan(0);
      expect(await lab.locator('[data-readout="picture-map"]').innerText()).toMatch(/: it keeps /);
      // The solid view beside linear is this map, and shows the green box where the core's
      // projector puts it, and sky straight up ahead.
      const canvas = lab.locator(`canvas[data-solid="${map}"]`);
      await canvas.scrollIntoViewIfNeeded();
      await waitForDraw(page);
      const probe = async (p: Vec3): Promise<number[]> => {
        const view = toViewer(p, s.eye as Vec3, s.yaw * DEG, s.pitch * DEG);
        const uv = projector(map)(view)!;
        const half = pictureHalfWidth(map, (s.fov / 2) * DEG);
        return canvas.evaluate(
          (c, [u, v, hw]) => {
            const el = c as HTMLCanvasElement;
            const aspect = el.width / el.height;
            const x = Math.round(((u / hw + 1) / 2) * el.width);
            const y = Math.round(((1 - v / (hw / aspect)) / 2) * el.height);
            return [...el.getContext('2d')!.getImageData(x, y, 1, 1).data];
          },
          [uv[0], uv[1], half] as const,
        );
      };
      await expect
        .poll(
          async () => {
            const g = await probe(face);
            return g[1]! > g[0]! + 20 && g[1]! > g[2]!;
          },
          { message: `${map}: the green box is green` },
        )
        .toBe(true);
      const sky = await probe([0, 3, 5]);
      expect(sky[2], `${map}: sky`).toBeGreaterThan(200);
      drawn.set(map, { svg: await wireframe(), solid: await pixels(canvas) });
    }
    const maps = [...drawn.keys()];
    for (const [i, a] of maps.entries())
      for (const b of maps.slice(i + 1)) {
        expect(drawn.get(a)!.svg, `${a} and ${b}: the same wireframe`).not.toBe(drawn.get(b)!.svg);
        const [sa, sb] = [drawn.get(a)!.solid, drawn.get(b)!.solid];
        if (sa && sb) expect(differs(sa, sb), `${a} and ${b}: the same solid picture`).toBe(true);
      }
    await lab
      .locator('section:has(canvas[data-solid])')
      .screenshot({ path: shot('solid-pannini') });
    // A map by attribute and link; an unknown one refused, naming the family.
    await setLabState(page, { projection: 'mercator' });
    await expect.poll(() => page.url()).toContain('projection=mercator');
    const refused = await page.evaluate(() => {
      try {
        (
          document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
        ).setState({
          projection: 'fisheye',
        });
        return '';
      } catch (e) {
        return (e as Error).message;
      }
    });
    expect(refused).toMatch(
      /^projection: expected one of linear, stereographic, equidistant, equal-area, orthographic, airy, equirectangular, mercator, pannini/,
    );
    expect(errors).toEqual([]);
    await context.close();
  });

  it('draws Tissot’s indicatrices: round where the map keeps angles, stretched in linear perspective', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=picture&preset=fig23&fov=150',
    );
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-field="tissot"]').check();
    /** Each indicatrix's radial and across extent, by its place (θ, φ). */
    const shapes = (): Promise<Record<string, [number, number]>> =>
      lab.locator('.picture-svg path[data-tissot]').evaluateAll((ps) =>
        Object.fromEntries(
          ps.map((p) => {
            const b = (p as SVGPathElement).getBBox();
            return [p.getAttribute('data-tissot')!, [b.width, b.height]];
          }),
        ),
      );
    for (const map of ['stereographic', 'linear'] as const) {
      await setLabState(page, { projection: map });
      const t = await shapes();
      // The one at 60° to the right (φ = 0): radial extent is its width.
      const [w, hgt] = t['60,0']!;
      if (map === 'stereographic') expect(w / hgt).toBeCloseTo(1, 1);
      // Gnomonic: stretched radially by sec θ = 2 at 60°.
      else expect(w / hgt).toBeCloseTo(2, 0);
      expect(Object.keys(t).length).toBeGreaterThan(8);
    }
    // Equal-area: at 0° and at 90° the same area.
    await setLabState(page, { projection: 'equal-area' });
    const e = await shapes();
    const area = ([w, hgt]: [number, number]) => w * hgt;
    expect(area(e['90,0']!) / area(e['0,0']!)).toBeCloseTo(1, 1);
    await lab.locator('.picture-wrap').screenshot({ path: shot('tissot-equal-area') });
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('the glass sphere (§1, issue 29)', () => {
  it('shows the sphere round the eye in the scene, and beside it the sphere unrolled by the picture’s map', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=scene&preset=table1&fov=120',
    );
    const lab = page.locator('perspective-lab');
    const canvas = lab.locator('canvas').first();
    const before = await pixels(canvas);
    expect(await lab.locator('[data-readout="unrolled-sphere"]').isVisible()).toBe(false);
    await lab.locator('[data-field="glass-sphere"]').check();
    await waitForDraw(page);
    await expect.poll(async () => differs(before, await pixels(canvas))).toBe(true);
    const unrolled = lab.locator('[data-readout="unrolled-sphere"]');
    expect(await unrolled.isVisible()).toBe(true);
    // Linear perspective: the graticule's circles and meridians, the picture's patch (its
    // half-width tan 60° against the map's edge), and a dot for each of Table 1's corners.
    const paths = await unrolled.locator('path.graticule').count();
    expect(paths).toBeGreaterThan(10);
    expect(await unrolled.locator('circle.pierce').count()).toBeGreaterThan(3);
    const patch = (await unrolled.locator('[data-patch]').boundingBox())!;
    const figure = (await unrolled.boundingBox())!;
    expect(patch.width).toBeGreaterThan(figure.width * 0.1);
    expect(patch.width).toBeLessThan(figure.width);
    // The stereographic map unrolls the same sphere otherwise: its caption says so.
    await setLabState(page, { projection: 'stereographic' });
    await expect
      .poll(() => lab.locator('.unrolled figcaption').innerText())
      .toContain('the stereographic map');
    await lab.locator('.scene-panel').screenshot({ path: shot('glass-sphere') });
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('Table 1, circles and wheels', () => {
  it('pointing at a row of Table 1 highlights its corner in the picture', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=picture&preset=table1');
    const lab = page.locator('perspective-lab');
    await lab.locator('table.table1 tr[data-corner="blue-3"]').hover();
    expect(
      await lab.locator('.picture-svg circle[data-corner="blue-3"]').getAttribute('class'),
    ).toContain('hot');
    await lab.locator('.picture-svg circle[data-corner="blue-1"]').hover();
    expect(
      await lab.locator('table.table1 tr[data-corner="blue-1"]').getAttribute('class'),
    ).toContain('hot');
    await context.close();
    // In the whole lab the 3-D scene marks the same corner.
    const whole = await openSettled(browser, 'index.html?preset=table1');
    const all = whole.page.locator('perspective-lab');
    // The 3-D view draws only when on screen: bring it into view, then point at the row
    // (a synthetic pointer event, so that the mouse itself stays where it is).
    await all.locator('.scene-panel canvas').scrollIntoViewIfNeeded();
    await all.locator('table.table1 tr[data-corner="blue-2"]').dispatchEvent('pointerenter');
    await waitForDraw(whole.page);
    expect(await all.locator('.scene-panel canvas').getAttribute('data-hot')).toBe('blue-2');
    await whole.context.close();
  });

  it('Fig 8 step by step, with the semi-axes of §2.2 (W5)', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=picture');
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-picture-preset="Fig 8 view"]').click();
    const circle = await readoutTex(page, 'circle');
    // The first inlay: r = 2.5 at (0, −3, 10): a = 2.5/√(100 − 6.25), b = 7.5/93.75, c = −30/93.75.
    expect(circle).toContain(
      `a = \\tfrac{r d}{\\sqrt{z_0^2 - r^2}} = ${(2.5 / Math.sqrt(93.75)).toFixed(4)}`,
    );
    expect(circle).toContain(`b = \\tfrac{r |y_0| d}{z_0^2 - r^2} = ${(7.5 / 93.75).toFixed(4)}`);
    const section = lab.locator('[data-section="fig8"]');
    for (let step = 1; step <= 5; step++) {
      await lab.locator('[data-action="fig8-step"]').click();
      expect(await lab.locator(`.picture-svg [data-fig8-step="${step}"]`).count()).toBe(1);
      // The article's side diagrams and the picture follow the same step, with its caption.
      expect(await section.locator(`svg[data-fig8-step="${step}"]`).count()).toBe(3);
      expect(await section.locator('[data-readout="fig8-caption"]').textContent()).toMatch(
        new RegExp(`^Step ${step}`),
      );
    }
    // Panel A: r = 1, 1.5 below the eye, 3 ahead, d = 1: the rays cross at −1.5/2 and −1.5/4.
    const label = (p: string) =>
      section.locator(`[data-fig8-panel="${p}"]`).getAttribute('aria-label');
    expect(await label('A')).toContain('cross the picture at v = −0.750 and −0.375');
    // Panel B: the tangent OT = √(9 − 1) and a = 1/√8.
    expect(await label('B')).toContain('the tangent OT, 2.828 long, crosses it at a = 0.354');
    expect(await label('C')).toContain('the diagonals cross at C′, v = −0.500, δ = 0.063 from E');
    // Panel C draws the ellipse with a and b in the same units as its trapezium.
    const ellipse = await section.locator('[data-fig8-panel="C"] .fig8-ellipse').evaluate((e) => ({
      rx: Number(e.getAttribute('rx')),
      ry: Number(e.getAttribute('ry')),
    }));
    expect(ellipse.rx / ellipse.ry).toBeCloseTo(1 / Math.sqrt(8) / (1.5 / 8), 6);
    // r, y0, z0 are editable: z0 = 4 gives a = 1/√15, b = 1.5/15.
    await lab.locator('[data-field="fig8-z0"]').fill('4');
    await expect
      .poll(() => readoutTex(page, 'fig8-numbers'))
      .toContain(`= ${(1 / Math.sqrt(15)).toFixed(4)}`);
    expect(await readoutTex(page, 'fig8-numbers')).toContain('= 0.1000');
    // A circle not wholly in front of the eye is refused by name; the drawing stays.
    await lab.locator('[data-field="fig8-z0"]').fill('0.5');
    expect(await lab.locator('[data-message-for="fig8-z0"]').textContent()).toContain('z₀ > r');
    expect(await label('B')).toContain(`crosses it at a = ${(1 / Math.sqrt(15)).toFixed(3)}`);
    // Back one step, and round from 5 to the start. The press that takes focus from the bad
    // field must still press the button (the message's line goes only once it is released).
    await lab.locator('[data-action="fig8-back"]').click();
    expect(await section.locator('svg[data-fig8-step="4"]').count()).toBe(3);
    await lab.locator('[data-action="fig8-step"]').click();
    await lab.locator('[data-action="fig8-step"]').click();
    expect(await section.locator('svg[data-fig8-step="0"]').count()).toBe(3);
    expect(await lab.locator('.picture-svg [data-fig8-step]').count()).toBe(0);
    await context.close();
  });

  it('Wootton’s rule: exactly 90° at the centre of the picture, not to the side (W15, Fig 12, 13)', async () => {
    const { page, context } = await openSettled(browser, 'index.html?panel=picture');
    const lab = page.locator('perspective-lab');
    await lab.locator('[data-picture-preset="Wheel (Fig 12)"]').click();
    expect(await lab.locator('[data-readout="wootton"]').textContent()).toContain('is 90.00°');
    // Turning the wheel at the centre keeps 90°; moving it sideways with its own field does not.
    await lab.locator('[data-field="wheel-4"]').fill('45');
    expect(await lab.locator('[data-readout="wootton"]').textContent()).toContain('is 90.00°');
    await lab.locator('[data-field="wheel-0"]').fill('2');
    expect(await lab.locator('[data-readout="wootton"]').textContent()).not.toContain('is 90.00°');
    await lab.locator('[data-picture-preset="Wheel to the side (Fig 13)"]').click();
    const side = (await lab.locator('[data-readout="wootton"]').textContent())!;
    const angle = Number(/is ([\d.]+)°/.exec(side)![1]);
    expect(Math.abs(angle - 90)).toBeGreaterThan(1);
    await page.screenshot({ path: shot('picture-wheel-side'), fullPage: true });
    await context.close();
  });

  it('works on a phone', async () => {
    const { page, context, errors } = await openSettled(
      browser,
      'index.html?panel=picture&preset=fig23',
      {
        width: 390,
        height: 844,
      },
    );
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    await page.screenshot({ path: shot('picture-phone'), fullPage: true });
    expect(errors).toEqual([]);
    await context.close();
  });
});

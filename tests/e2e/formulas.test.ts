/**
 * Every formula the panels typeset is valid TeX: KaTeX marks a formula it cannot parse with
 * `.katex-error` (red source text). Open every panel with every preset and find none.
 */
import { describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { openPage, useBrowser, whenLoaded } from './browser';
import { settled } from './helpers';
import { PRESET_NAMES } from '../../src/state';

let browser: Browser;
useBrowser((b) => (browser = b));

/** Sets the Euler angles of the page's first panel, as the element's API does. */
const setAngles = (page: Page, angles: string): Promise<void> =>
  page.evaluate(
    (a) =>
      (
        document.querySelector('perspective-lab') as unknown as { setState(x: unknown): void }
      ).setState({ angles: a }),
    angles,
  );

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

  it('a change of numbers, or of a unary sign, is patched in place and shows what a fresh page typesets', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    // What the matrix readout shows; given angles, just after they are set and typeset (before
    // the values have been still for long).
    const read = (p: typeof page, angles?: string) =>
      p.evaluate(async (angles) => {
        const lab = document.querySelector('perspective-lab')!;
        const r = lab.shadowRoot!.querySelector('[data-readout="matrix"]')!;
        if (angles) {
          (lab as unknown as { setState(x: unknown): void }).setState({ angles });
          for (let i = 0; i < 60 && (i < 2 || r.hasAttribute('data-pending')); i++)
            await new Promise(requestAnimationFrame);
        }
        const k = r.querySelector('.katex') as (Element & { __mark?: boolean }) | null;
        return {
          marked: !!k?.__mark,
          pending: r.hasAttribute('data-pending'),
          html: r.querySelector('.katex-html')?.textContent ?? '',
          // Where each number is, from the formula's left edge (to the half pixel).
          places: (() => {
            const html = r.querySelector('.katex-html');
            const left = html?.getBoundingClientRect().left ?? 0;
            return [...(html?.querySelectorAll('[data-n]') ?? [])].map((n) => {
              const box = n.getBoundingClientRect();
              return `${Math.round((box.left - left) * 2) / 2},${Math.round(box.top * 2) / 2}`;
            });
          })(),
          mathml: r.querySelector('.katex-mathml math')?.textContent ?? '',
        };
      }, angles);
    const mark = () =>
      page.evaluate(() => {
        const k = document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelector('[data-readout="matrix"] .katex') as Element & {
          __mark?: boolean;
        };
        k.__mark = true;
      });
    const set = (angles: string) => setAngles(page, angles);
    const fresh = async (angles: string) => {
      const other = await context.newPage();
      await other.goto(page.url().replace(/angles=[^&]*/, `angles=${angles}`));
      // Loaded, shown whole (its first typesetting done and measured), with KaTeX's fonts.
      await whenLoaded(other);
      await other.evaluate(() => document.fonts.ready.then(() => undefined));
      await other.waitForFunction(
        () =>
          !!document
            .querySelector('perspective-lab')
            ?.shadowRoot?.querySelector('[data-readout="matrix"] .katex'),
      );
      const got = await read(other);
      await other.close();
      return got;
    };
    // Once KaTeX's fonts are in (their arrival typesets every formula again, to measure it).
    await page.evaluate(() => document.fonts.ready.then(() => undefined));
    await settled(page);
    await mark();
    // 18° → 19° about x: the same signs and digit counts, so the numbers are patched.
    await set('45,30,19');
    await expect.poll(async () => (await read(page)).pending).toBe(false);
    const patched = await read(page);
    expect(patched.marked).toBe(true);
    expect(patched.html).toContain('19');
    await expect.poll(() => new URL(page.url()).searchParams.get('angles')).toBe('45,30,19');
    const expected = await fresh('45,30,19');
    expect(patched.html).toBe(expected.html);
    // The MathML (for screen readers) follows once the numbers are still.
    await expect.poll(async () => (await read(page)).mathml).toContain('0.326'); // sin 19°
    expect((await read(page)).mathml).toBe(expected.mathml);
    // 19° → 19.5°: more digits, the same structure: patched too, and laid out as a fresh page.
    await set('45,30,19.5');
    await expect.poll(async () => (await read(page)).pending).toBe(false);
    const longer = await read(page);
    expect(longer.marked).toBe(true);
    expect(longer.html).toContain('19.5');
    const expectedLonger = await fresh('45,30,19.5');
    expect(longer.html).toBe(expectedLonger.html);
    await expect.poll(async () => (await read(page)).mathml).toBe(expectedLonger.mathml);
    // Every number where a fresh typesetting puts it: the longer angle moved what follows it.
    expect(longer.places.length).toBeGreaterThan(20);
    expect(longer.places).toEqual(expectedLonger.places);
    expect(longer.places).not.toEqual(patched.places);
    // Values one after another, as in a drag: patched each time, and once they are still the
    // MathML a screen reader reads is a fresh page's.
    for (let k = 1; k <= 8; k++) await set(`45,30,${(20 + k / 10).toFixed(1)}`);
    await expect.poll(async () => (await read(page)).pending).toBe(false);
    const dragged = await fresh('45,30,20.8');
    await expect.poll(async () => (await read(page)).mathml).toBe(dragged.mathml);
    const still = await read(page);
    expect(still.marked).toBe(true);
    expect(still.html).toBe(dragged.html);
    // −45° about z: signs change. Where a minus is unary (a matrix entry, an angle after a
    // bracket) it is put in or taken out in place, and what follows moves as a fresh page has it.
    await settled(page);
    const signed = await read(page, '-45,30,20.8');
    expect(signed.marked).toBe(true);
    const expectedSigned = await fresh('-45,30,20.8');
    expect(signed.html).toContain('−45');
    expect(signed.html).toBe(expectedSigned.html);
    expect(signed.places).toEqual(expectedSigned.places);
    // The MathML writes a sign as a structure of its own: once still, typeset again.
    await expect.poll(async () => (await read(page)).marked).toBe(false);
    const resigned = await read(page);
    expect(resigned.mathml).toBe(expectedSigned.mathml);
    expect(resigned.html).toBe(expectedSigned.html);
    expect(resigned.places).toEqual(expectedSigned.places);
    expect(errors).toEqual([]);
    await context.close();
  });
  it('a formula that grows past its box while values change takes its next form after the frame, and its widest that fits once still, as a fresh typesetting would', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=rotation&angles=10,20,30',
    );
    await page.evaluate(() => document.fonts.ready.then(() => undefined));
    // The form's structure: the TeX with its numbers and signs left out.
    const structure = (tex: string): string => tex.replace(/-?\d+(\.\d+)?/g, '#');
    const read = () =>
      page.evaluate(() => {
        const r = document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelector('[data-readout="matrix"]') as HTMLElement;
        return {
          tex: r.querySelector('.katex-mathml annotation')?.textContent ?? '',
          overflows: r.scrollWidth > r.clientWidth + 1,
          pending: r.hasAttribute('data-pending'),
        };
      });
    const set = (angles: string) => setAngles(page, angles);
    // Typeset, and measured after the frame that shows it.
    const settle = async () => {
      await expect.poll(async () => (await read()).pending).toBe(false);
      await settled(page);
    };
    let switched = 0;
    for (const width of [680, 690, 700, 710, 720, 730]) {
      await set('10,20,30');
      await page.setViewportSize({ width, height: 900 });
      await settle();
      const short = await read();
      // Signs change (typeset again, in the form shown) and the angles take more digits.
      await set('-123.457,-67.891,-45.678');
      await settle();
      const live = await read();
      // Short numbers again: once the values are still, the widest form that fits comes back.
      await set('10,20,30');
      await settle();
      expect(structure((await read()).tex), `back at ${width} px`).toBe(structure(short.tex));
      await set('-123.457,-67.891,-45.678');
      await settle();
      const still = await read();
      // A change of width chooses from the widest form again: what a fresh page shows.
      await page.setViewportSize({ width: width + 1, height: 900 });
      await settle();
      const chosen = await read();
      expect(live.tex).toContain('-123.457');
      expect(structure(live.tex), `at ${width} px`).toBe(structure(chosen.tex));
      expect(live.overflows, `at ${width} px`).toBe(chosen.overflows);
      expect(structure(still.tex), `still at ${width} px`).toBe(structure(chosen.tex));
      if (structure(live.tex) !== structure(short.tex)) switched++;
    }
    // At one width at least, the short angles fit the wide form and the long ones did not.
    expect(switched).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    await context.close();
  });
  it('when frames are slow, fields and readouts keep six frames between writes, and show the last values once the changes stop', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.katex'),
    );
    // Changes every 40 ms (25 frames a second, a busy laptop without a GPU), as a drag sends
    // them; the times at which the matrix readout and the first angle's field were written.
    const run = await page.evaluate(
      () =>
        new Promise<{ readout: number[]; field: number[]; ms: number; changes: number }>(
          (resolve) => {
            const el = document.querySelector('perspective-lab') as unknown as HTMLElement & {
              setState(x: unknown): void;
            };
            const root = el.shadowRoot!;
            const math = root.querySelector('.math[data-readout="matrix"]')!;
            const input = root.querySelector<HTMLInputElement>('input[data-field="angles-0"]')!;
            const readout: number[] = [];
            const field: number[] = [];
            new MutationObserver(() => readout.push(performance.now())).observe(math, {
              subtree: true,
              childList: true,
              characterData: true,
            });
            const u = [1, 2, 3].map((x) => x / Math.sqrt(14));
            const start = performance.now();
            let shown = input.value;
            let i = 0;
            const tick = (): void => {
              if (input.value !== shown) {
                shown = input.value;
                field.push(performance.now());
              }
              if (++i > 60) {
                resolve({ readout, field, ms: performance.now() - start, changes: i - 1 });
                return;
              }
              const a = 0.3 + (i * Math.PI) / 360;
              el.setState({ quat: [Math.cos(a), ...u.map((x) => x * Math.sin(a))] });
              setTimeout(tick, 40);
            };
            tick();
          },
        ),
    );
    // Each write is one burst of mutations: count the bursts (a frame's writes come together).
    const bursts = (times: readonly number[]): number[] =>
      times.filter((t, k) => k === 0 || t - times[k - 1]! > 30);
    const readoutWrites = bursts(run.readout);
    // Counted in time alone (a beat of 150 ms) there would be a write every 150 ms; six frames
    // of 40 ms or more keep them at least 240 ms apart, on the beats: every 300 ms.
    expect(readoutWrites.length).toBeGreaterThanOrEqual(3);
    expect(readoutWrites.length).toBeLessThanOrEqual(run.ms / 200 + 1);
    expect(run.field.length).toBeGreaterThanOrEqual(3);
    expect(run.field.length).toBeLessThanOrEqual(run.ms / 200 + 1);
    // Once the changes stop, the field and the readout show the last value, within a beat or two.
    const last = await page.evaluate(() => {
      const el = document.querySelector('perspective-lab') as unknown as {
        state: { angles: readonly number[] };
      };
      return String(Number(el.state.angles[0]!.toFixed(6)));
    });
    await expect
      .poll(() =>
        page.evaluate(
          () =>
            document
              .querySelector('perspective-lab')!
              .shadowRoot!.querySelector<HTMLInputElement>('input[data-field="angles-0"]')!.value,
        ),
      )
      .toBe(last);
    // The readout's TeX is a fresh page's for the same angles.
    const angles = await page.evaluate(() =>
      (
        document.querySelector('perspective-lab') as unknown as {
          state: { angles: readonly number[] };
        }
      ).state.angles.join(','),
    );
    const tex = (p: Page): Promise<string | null> =>
      p.evaluate(
        () =>
          document
            .querySelector('perspective-lab')
            ?.shadowRoot?.querySelector('.math[data-readout="matrix"] annotation')?.textContent ??
          null,
      );
    const other = await openPage(browser, `index.html?panel=rotation&angles=${angles}`);
    await other.page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.katex'),
    );
    const expected = await tex(other.page);
    expect(expected).toContain('R_');
    await expect.poll(() => tex(page)).toBe(expected);
    await other.context.close();
    expect(errors).toEqual([]);
    await context.close();
  });

  it('a drag writes the fields and the readouts in the same frames', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=rotation&preset=eq9',
    );
    await page.waitForFunction(
      () => !!document.querySelector('perspective-lab')?.shadowRoot?.querySelector('.katex'),
    );
    const canvas = page.locator('perspective-lab .rotation-view canvas');
    const box = (await canvas.boundingBox())!;
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2]; // on the t, for eq9
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let i = 0; i < 10; i++) await page.mouse.move(cx + 3 * i, cy + i);
    // From here on: when each frame began, and when a field's value or a readout's number was
    // written (each write belongs to the last frame begun before it).
    await page.evaluate(() => {
      const w = window as unknown as { __writes: [number, string][]; __frames: number[] };
      w.__writes = [];
      w.__frames = [];
      const value = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value')!;
      Object.defineProperty(HTMLInputElement.prototype, 'value', {
        ...value,
        set(this: HTMLInputElement, v: string) {
          w.__writes.push([performance.now(), 'field']);
          value.set!.call(this, v);
        },
      });
      const text = Object.getOwnPropertyDescriptor(Node.prototype, 'nodeValue')!;
      Object.defineProperty(Node.prototype, 'nodeValue', {
        ...text,
        set(this: Node, v: string) {
          if (this.parentElement?.closest('.math')) w.__writes.push([performance.now(), 'readout']);
          text.set!.call(this, v);
        },
      });
      const frame = (t: number): void => {
        w.__frames.push(t);
        requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    });
    for (let i = 0; i < 120; i++)
      await page.mouse.move(cx + 30 + 60 * Math.sin(i / 10), cy + 10 + 40 * Math.cos(i / 13));
    const { writes, frames } = await page.evaluate(() => {
      const w = window as unknown as { __writes: [number, string][]; __frames: number[] };
      return { writes: w.__writes.slice(), frames: w.__frames.slice() };
    });
    await page.mouse.up();
    const inFrame = new Map<number, Set<string>>();
    for (const [t, what] of writes) {
      let k = -1;
      while (k + 1 < frames.length && frames[k + 1]! <= t) k++;
      if (k < 0 || k >= frames.length - 1) continue; // before the first frame seen, or in the last
      if (!inFrame.has(k)) inFrame.set(k, new Set());
      inFrame.get(k)!.add(what);
    }
    const both = [...inFrame.values()].filter((s) => s.size === 2).length;
    const alone = [...inFrame.values()].filter((s) => s.size === 1).length;
    // A beat every 150 ms or more: several in the drag, each one frame with both.
    expect(both).toBeGreaterThanOrEqual(3);
    // A readout beyond the frame's time budget may follow a frame later, once.
    expect(alone).toBeLessThanOrEqual(1);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('fields and labels a teacher reads from afar (issue 26, item 14)', () => {
  it('an angle field shows its whole value, its ° sits beside it, and r(1)’s label is clear of the curves', async () => {
    const { page, context, errors } = await openPage(
      browser,
      'index.html?panel=rotation&mode=axis&axis=1,2,3&angle=-110.68297',
    );
    await whenLoaded(page);
    const psi = page.locator('perspective-lab input[data-field="angle"]');
    expect(await psi.inputValue()).toBe('-110.68297');
    // The value is wholly inside its box: its text, in the field's font, is no wider than the
    // field's content box. (scrollWidth is no measure: Chromium 150 gives an empty field placed
    // at a fraction of a pixel a scrollWidth one more than its clientWidth.)
    const room = (el: HTMLInputElement): number => {
      const cs = getComputedStyle(el);
      const context = document.createElement('canvas').getContext('2d')!;
      context.font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
      const box =
        el.getBoundingClientRect().width -
        ['paddingLeft', 'paddingRight', 'borderLeftWidth', 'borderRightWidth']
          .map((k) => parseFloat(cs[k as 'paddingLeft']))
          .reduce((a, b) => a + b, 0);
      return box - context.measureText(el.value).width;
    };
    expect(await psi.evaluate(room)).toBeGreaterThanOrEqual(0);
    // Every Euler angle field, at its longest (-105.212319 here), too.
    for (const f of await page.locator('perspective-lab .field input.angle').all()) {
      expect(await f.inputValue()).toMatch(/^-?\d+\.\d+$/);
      expect(await f.evaluate(room)).toBeGreaterThanOrEqual(0);
    }
    // The sudoku's fields: each ° right after its field, not at the far end of the row.
    await page.evaluate(() => {
      const root = document.querySelector('perspective-lab')!.shadowRoot!;
      root.querySelector<HTMLDetailsElement>('details.figures')!.open = true;
      root.querySelector<HTMLButtonElement>('[data-figure="sudoku"]')!.click();
    });
    const gaps = await page.evaluate(() =>
      [
        ...document
          .querySelector('perspective-lab')!
          .shadowRoot!.querySelectorAll('.sudoku .field:has(.unit)'),
      ].map((f) => {
        const input = f.querySelector('input')!.getBoundingClientRect();
        return f.querySelector('.unit')!.getBoundingClientRect().left - input.right;
      }),
    );
    expect(gaps).toHaveLength(3);
    for (const gap of gaps) expect(gap).toBeLessThan(14);

    // Fig 22's marker labels: no point of a curve under either.
    await page.goto(page.url().replace(/\?.*$/, '?panel=airy&preset=table2'));
    await whenLoaded(page);
    const under = await page.evaluate(() => {
      const svg = document
        .querySelector('perspective-lab')!
        .shadowRoot!.querySelector('.airy-panel figure.plot svg')!;
      const labels = [...svg.querySelectorAll<SVGTextElement>('.marker-label')].map((t) => ({
        text: t.textContent,
        box: t.getBBox(),
      }));
      const found: string[] = [];
      for (const path of svg.querySelectorAll<SVGPathElement>('path[data-series]')) {
        const length = path.getTotalLength();
        for (let s = 0; s <= length; s += 2) {
          const p = path.getPointAtLength(s);
          for (const { text, box } of labels)
            if (p.x > box.x && p.x < box.x + box.width && p.y > box.y && p.y < box.y + box.height)
              found.push(`${text} over ${path.dataset.series}`);
        }
      }
      return { labels: labels.map((l) => l.text), found: [...new Set(found)] };
    });
    expect(under.labels).toEqual(['r(1) = 1.0244', 'r = 1 at θ = 0.9774']);
    expect(under.found).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});

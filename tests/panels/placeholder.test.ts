import { describe, expect, it } from 'vitest';
import { expectedHeight } from '../../src/panels/placeholder';
import { PLACEHOLDERS } from '../../src/panels/placeholderTable';

describe('expectedHeight: a loading panel’s height from the measured table', () => {
  it('gives the measured heights back at the measured widths, and holds them beyond the ends', () => {
    for (const [kind, t] of Object.entries(PLACEHOLDERS)) {
      t.widths.forEach((w, i) => expect(expectedHeight(kind, w, false)).toBe(t.heights[i]));
      expect(expectedHeight(kind, 100, false)).toBe(t.heights[0]);
      expect(expectedHeight(kind, 5000, false)).toBe(t.heights[t.heights.length - 1]);
    }
  });

  it('interpolates between two measured widths', () => {
    const t = PLACEHOLDERS.rotation!;
    const [w0, w1] = [t.widths[0]!, t.widths[1]!];
    const [h0, h1] = [t.heights[0]!, t.heights[1]!];
    const mid = (w0 + w1) / 2;
    expect(expectedHeight('rotation', mid, false)).toBe(Math.round((h0 + h1) / 2));
  });

  it('on a touch screen, every kind is measured again, and its 44 px controls make it taller', () => {
    for (const [kind, t] of Object.entries(PLACEHOLDERS)) {
      expect(t.coarse, kind).toBeDefined();
      for (const w of [360, 720, 1000]) {
        const fine = expectedHeight(kind, w, false)!;
        const touch = expectedHeight(kind, w, true)!;
        expect(touch, `${kind} at ${w} px`).toBeGreaterThanOrEqual(fine);
      }
    }
  });

  it('knows no height for a kind it does not know, or a width that is not one', () => {
    expect(expectedHeight('nonsense', 500, false)).toBeNull();
    expect(expectedHeight('rotation', 0, false)).toBeNull();
    expect(expectedHeight('rotation', Number.NaN, true)).toBeNull();
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Degrees, Radians } from '../../src/core';
import { DEG, degrees, radians, rotationX } from '../../src/core';

describe('angles carry their unit (core/units.ts)', () => {
  it('converts both ways exactly where it can, and round trips to within an ulp or two', () => {
    expect(radians(180)).toBe(Math.PI);
    expect(radians(90)).toBe(Math.PI / 2);
    expect(degrees(Math.PI)).toBe(180);
    expect(DEG).toBe(Math.PI / 180);
    expect(Number.isNaN(radians(NaN))).toBe(true);
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (d) => {
        expect(degrees(radians(d))).toBeCloseTo(d, 6);
      }),
    );
  });

  it('a plain number is either unit; radians are not degrees', () => {
    // Plain numbers pass, as every caller of the core passes them.
    expect(rotationX(0.5)[1]![1]).toBeCloseTo(Math.cos(0.5), 15);
    const d: Degrees = 30;
    // @ts-expect-error: degrees handed to the core unconverted
    rotationX(d);
    const r: Radians = radians(d);
    // @ts-expect-error: radians are not degrees either
    const back: Degrees = r;
    expect(back).toBeCloseTo(Math.PI / 6, 15);
  });
});

/**
 * derived.comparison (the airy panel, shared/embed-api.md "The picture sphere"): every azimuthal
 * map on Airy's measure at the panel's θmax, with note 12's numbers.
 */
import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE, derive } from '../../src/state';
import type { LabState } from '../../src/state';

const at = (thetaMax: number, balance = 0) =>
  derive({ ...DEFAULT_STATE, thetaMax, balance } as LabState).comparison;
const total = (rows: ReturnType<typeof at>, name: string) =>
  rows.find((r) => r.projection === name)!.total;

describe('derived.comparison', () => {
  it('lists every azimuthal map and Airy balanced over the cap, in the contract’s order', () => {
    expect(at(57.29577951308232).map((r) => r.projection)).toEqual([
      'linear',
      'stereographic',
      'equidistant',
      'equal-area',
      'orthographic',
      'airy',
      'airy-balanced',
    ]);
  });

  it('gives note 12’s table at θmax = 1 rad: Eq 26 loses to the equidistant and equal-area maps', () => {
    const rows = at(180 / Math.PI);
    expect(total(rows, 'airy')).toBeCloseTo(0.00726, 5);
    expect(total(rows, 'equidistant')).toBeCloseTo(0.00488, 5);
    expect(total(rows, 'equal-area')).toBeCloseTo(0.00492, 5);
    expect(total(rows, 'airy-balanced')).toBeCloseTo(0.002604, 6);
    const best = Math.min(...rows.map((r) => r.total ?? Infinity));
    expect(best).toBe(total(rows, 'airy-balanced'));
  });

  it('is null where a map cannot show the cap: linear at 90° and beyond, orthographic beyond 90°', () => {
    expect(total(at(90), 'linear')).toBeNull();
    expect(total(at(90), 'orthographic')).not.toBeNull();
    expect(total(at(135), 'orthographic')).toBeNull();
    expect(total(at(135), 'stereographic')).toBeGreaterThan(0);
  });

  it('the airy row follows the panel’s balance radius', () => {
    expect(total(at(90, 90), 'airy')).toBeCloseTo(total(at(90), 'airy-balanced')!, 12);
    expect(total(at(90, 30), 'airy')).toBeLessThan(total(at(90), 'airy')!);
  });
});

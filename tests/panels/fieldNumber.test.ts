/**
 * One-number fields: a decimal comma reads as a decimal point, and messages name the field.
 */
import { describe, expect, it } from 'vitest';
import { fieldMessage, fieldNumber } from '../../src/panels/controls';

describe('fieldNumber', () => {
  it('reads a decimal point or a decimal comma, a sign, exponents and the Unicode minus', () => {
    expect(fieldNumber('3.5', 'a')).toBe(3.5);
    expect(fieldNumber(' 3,5 ', 'a')).toBe(3.5);
    expect(fieldNumber('-0,25', 'a')).toBe(-0.25);
    expect(fieldNumber('−12', 'a')).toBe(-12);
    expect(fieldNumber(',5', 'a')).toBe(0.5);
    expect(fieldNumber('1e3', 'a')).toBe(1000);
  });
  it('refuses what is not one number, naming the field and what was typed', () => {
    for (const bad of ['', 'abc', '1,000.5', '3,5,30', '1e999', 'NaN', '--3'])
      expect(() => fieldNumber(bad, '1st: about z'), bad).toThrow(
        new RangeError(`1st: about z: expected a number, got "${bad.trim()}"`),
      );
  });
});

describe('fieldMessage', () => {
  it('says a state key’s message of the field typed in', () => {
    expect(fieldMessage('axis z', 'axis: must not be all zeros')).toBe(
      'axis z: must not be all zeros',
    );
    expect(fieldMessage('1st: about z', '1st: about z: expected a number, got "x"')).toBe(
      '1st: about z: expected a number, got "x"',
    );
    expect(fieldMessage('w', 'quat: must not be all zeros')).toBe('w: must not be all zeros');
  });
});

/**
 * The pieces every state key's parser is made of: a number as a person writes it, a list of
 * them, a choice among names; each throws a RangeError that names the key and shows, safely
 * and briefly, what it got.
 */
import { withoutNegativeZero } from '../core';

/** Largest magnitude accepted for a coordinate or an angle: beyond it nothing is drawable. */
export const MAX_MAGNITUDE = 1e6;

export function fail(key: string, what: string, got: unknown): never {
  throw new RangeError(`${key}: ${what}, got ${show(got)}`);
}

/** A safe, short rendering of a bad value for a message (shown as text, never as markup). */
export function show(value: unknown, depth = 0): string {
  if (typeof value === 'string') {
    const s = value.length > 32 ? `${value.slice(0, 32)}…` : value;
    return `"${s}"`;
  }
  // Nested arrays shown two deep at most: an array that holds itself is shown, not recursed into.
  if (Array.isArray(value))
    return depth >= 2
      ? '[…]'
      : `[${value
          .slice(0, 5)
          .map((x) => show(x, depth + 1))
          .join(', ')}${value.length > 5 ? ', …' : ''}]`;
  if (typeof value === 'number') return String(withoutNegativeZero(value));
  if (value === null || value === undefined) return String(value);
  return typeof value;
}

/** Parses one number written by a person: "45", " -1.5 ", "1e-3"; not "", "1,5" or "0x1". */
export function parseNumber(key: string, text: string): number {
  const t = text.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) fail(key, 'expected a number', text);
  return Number(t);
}

export function checkNumber(
  key: string,
  value: unknown,
  min = -MAX_MAGNITUDE,
  max = MAX_MAGNITUDE,
): number {
  if (typeof value !== 'number' || !Number.isFinite(value))
    fail(key, 'expected a finite number', value);
  if (value < min || value > max) fail(key, `expected a number from ${min} to ${max}`, value);
  return withoutNegativeZero(value);
}

export function numbers(key: string, value: unknown, count: number): number[] {
  let list: unknown[];
  if (typeof value === 'string') {
    const parts = value.split(',');
    if (parts.length !== count) fail(key, `expected ${count} numbers separated by commas`, value);
    list = parts.map((p) => parseNumber(key, p));
  } else if (Array.isArray(value)) {
    if (value.length !== count) fail(key, `expected ${count} numbers`, value);
    list = value;
  } else {
    fail(key, `expected ${count} numbers`, value);
  }
  return list.map((x) => checkNumber(key, x));
}

export function one(key: string, value: unknown, min?: number, max?: number): number {
  const x = typeof value === 'string' ? parseNumber(key, value) : value;
  return checkNumber(key, x, min, max);
}

export function choice<T extends string>(key: string, value: unknown, options: readonly T[]): T {
  const v = typeof value === 'string' ? value.trim() : value;
  if (typeof v !== 'string' || !(options as readonly string[]).includes(v)) {
    fail(key, `expected one of ${options.join(', ')}`, value);
  }
  return v as T;
}

export function nonZero(key: string, v: number[]): number[] {
  if (v.every((x) => x === 0)) fail(key, 'must not be all zeros', v.join(','));
  const n = Math.hypot(...v);
  if (!(n > 1e-12)) fail(key, 'is too short to give a direction', v.join(','));
  return v;
}

/**
 * The message of an expected error — a RangeError, which is how validation says no — for a
 * field or a status line. Anything else is a bug: it is thrown on, to the page's error handler
 * and the tests, never turned into a message.
 */
export function rangeMessage(e: unknown): string {
  if (e instanceof RangeError) return e.message;
  throw e;
}

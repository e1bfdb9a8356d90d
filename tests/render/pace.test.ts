import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { BEAT_MS, waitToWrite } from '../../src/render/pace';

const beat = (t: number): number => Math.floor(t / BEAT_MS);

describe('the pace of text that follows a drag', () => {
  it('writes a first change at once, and later ones at the start of a beat', () => {
    expect(waitToWrite(-Infinity, 1234.5, 100)).toBe(0);
    // Last written 20 ms into a beat: the next write waits for the next beat.
    expect(waitToWrite(320, 340, 100)).toBe(450 - 340);
    // A new beat, long enough after: now.
    expect(waitToWrite(320, 451, 100)).toBe(0);
    // A new beat, but too soon after (written at the end of the last one): the beat after.
    expect(waitToWrite(440, 455, 100)).toBe(600 - 455);
    // Rounding in the times never costs a beat (a counterexample fast-check once found).
    expect(waitToWrite(1.4210854715202007e-14, 1.4210854715202007e-14, 150)).toBeCloseTo(150, 9);
  });

  it('never writes within the gap, always at the start of a beat, and waits no longer than needed', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1e7, noNaN: true }),
        fc.double({ min: 0, max: 2000, noNaN: true }),
        fc.constantFrom(0, 50, 100, 150, 220),
        (last, since, gap) => {
          const now = last + since;
          const wait = waitToWrite(last, now, gap);
          expect(wait).toBeGreaterThanOrEqual(0);
          const at = now + wait;
          expect(at - last).toBeGreaterThanOrEqual(gap - 2e-6);
          if (wait === 0) {
            expect(beat(now)).toBeGreaterThan(beat(last));
          } else {
            // The start of a beat (to rounding), later than the last write's beat.
            expect(Math.abs(at / BEAT_MS - Math.round(at / BEAT_MS))).toBeLessThan(1e-6);
            expect(Math.round(at / BEAT_MS)).toBeGreaterThan(beat(last));
            // The beat before it would have been too soon, or already past.
            const earlier = at - BEAT_MS;
            expect(earlier - last < gap || earlier <= now + 1e-6).toBe(true);
          }
        },
      ),
    );
  });
});

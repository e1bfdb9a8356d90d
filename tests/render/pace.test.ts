import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import {
  BEAT_MS,
  FRAMES_PER_WRITE,
  FramePace,
  noteChange,
  pace,
  waitToWrite,
} from '../../src/render/pace';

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

describe('the pace counted in frames', () => {
  /** A pace that has seen changes every `frameMs` until `until`. */
  const paced = (frameMs: number, until: number): FramePace => {
    const p = new FramePace();
    for (let t = until - 120 * frameMs; t <= until + 1e-9; t += frameMs) p.note(t);
    return p;
  };

  it('measures the frame time of the changes that flow, and not the pauses between drags', () => {
    const p = paced(40, 10_000);
    expect(p.frameMs).toBeCloseTo(40, 6);
    // A pause of two seconds, then frames of 40 ms again: still 40.
    p.note(12_000);
    p.note(12_040);
    expect(p.frameMs).toBeCloseTo(40, 6);
    // Until changes come, a frame is a 60th of a second.
    expect(new FramePace().frameMs).toBeCloseTo(1000 / 60, 9);
  });

  it('at 60 frames a second keeps the gap in time: a write at each beat', () => {
    const p = paced(1000 / 60, 3000);
    expect(p.flowing(3000)).toBe(true);
    // Written 5 ms into a beat: next at the next beat, as waitToWrite says for 100 ms.
    expect(p.wait(3005, 3010, 100)).toBe(waitToWrite(3005, 3010, 100));
    expect(p.wait(3005, 3010, 100)).toBeCloseTo(3150 - 3010, 9);
  });

  it('at 30 frames a second waits FRAMES_PER_WRITE frames while changes flow', () => {
    const p = paced(1000 / 30, 3000);
    // 6 frames of 33.3 ms = 200 ms: the beat at 3150 is too soon after 3005, so 3300.
    expect(FRAMES_PER_WRITE * p.frameMs).toBeCloseTo(200, 6);
    expect(p.wait(3005, 3010, 100)).toBeCloseTo(3300 - 3010, 9);
    // Once the changes stop (nothing for more than two frames), the last value goes out at the
    // next beat that keeps the gap in time.
    expect(p.flowing(3100)).toBe(false);
    expect(p.wait(3005, 3150, 100)).toBe(0);
  });

  it('while changes flow, never writes within FRAMES_PER_WRITE frames, and always on a beat', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 8, max: 100, noNaN: true }),
        fc.double({ min: 1000, max: 1e6, noNaN: true }),
        fc.double({ min: 0, max: 400, noNaN: true }),
        (frameMs, last, since) => {
          const now = last + since;
          const p = paced(frameMs, now);
          const wait = p.wait(last, now, 100);
          const at = now + wait;
          expect(at - last).toBeGreaterThanOrEqual(
            Math.max(100, FRAMES_PER_WRITE * p.frameMs) - 2e-6,
          );
          if (wait > 0)
            expect(Math.abs(at / BEAT_MS - Math.round(at / BEAT_MS))).toBeLessThan(1e-6);
        },
      ),
    );
  });

  it('counts the fields and readouts that follow one change as one frame', async () => {
    const note = vi.spyOn(pace, 'note');
    noteChange();
    noteChange();
    noteChange();
    expect(note).toHaveBeenCalledTimes(1);
    await Promise.resolve();
    noteChange();
    expect(note).toHaveBeenCalledTimes(2);
    note.mockRestore();
  });
});

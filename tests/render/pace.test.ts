import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import {
  BEAT_MS,
  FRAMES_PER_WRITE,
  FramePace,
  inNextFrame,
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

describe('writes that wait for the next frame', () => {
  it('run together in one animation frame, each once, however often asked for', () => {
    vi.useFakeTimers();
    const frames: FrameRequestCallback[] = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
    vi.stubGlobal('cancelAnimationFrame', () => {});
    try {
      const ran: string[] = [];
      const field = (): void => void ran.push('field');
      const other = (): void => void ran.push('other');
      inNextFrame(field);
      inNextFrame(other);
      inNextFrame(field);
      expect(frames.length).toBe(1); // one callback for all
      expect(ran).toEqual([]);
      frames.shift()!(0);
      expect(ran).toEqual(['field', 'other']);
      // A job that asks again from inside the frame runs in the next one, not twice in this.
      const again = (): void => {
        ran.push('again');
        if (ran.length < 4) inNextFrame(again);
      };
      inNextFrame(again);
      frames.shift()!(16);
      expect(ran).toEqual(['field', 'other', 'again']);
      frames.shift()!(32);
      expect(ran).toEqual(['field', 'other', 'again', 'again']);
      // The frame ran them: the timer for a page without frames finds nothing left.
      vi.advanceTimersByTime(10 * BEAT_MS);
      expect(ran.length).toBe(4);
    } finally {
      vi.unstubAllGlobals();
      vi.useRealTimers();
    }
  });

  it('run from a timer when no frame comes (a hidden tab)', () => {
    vi.useFakeTimers();
    vi.stubGlobal('requestAnimationFrame', () => 1); // never called back
    vi.stubGlobal('cancelAnimationFrame', () => {});
    try {
      let ran = 0;
      inNextFrame(() => ran++);
      vi.advanceTimersByTime(2 * BEAT_MS - 1);
      expect(ran).toBe(0);
      vi.advanceTimersByTime(1);
      expect(ran).toBe(1);
      vi.advanceTimersByTime(10 * BEAT_MS);
      expect(ran).toBe(1);
    } finally {
      vi.unstubAllGlobals();
      vi.useRealTimers();
    }
  });
});

describe('texts written in one frame stay in one frame', () => {
  it('at 25 ms frames, two texts written 8 ms apart in one frame are next due in the same frame', () => {
    const p = new FramePace();
    // A drag at 40 frames a second: six frames are 150 ms, a whole beat.
    let t = 10 * BEAT_MS;
    for (let i = 0; i < 20; i++) p.note((t += 25));
    // Both texts written in the frame at `t`: the field at once, the readout 8 ms later.
    const field = t;
    p.wrote(field);
    const readout = t + 8;
    p.wrote(readout);
    // The frames that follow, while the drag goes on: each text writes in the first frame its
    // wait allows.
    const firstDue = (last: number): number => {
      let f = t;
      for (;;) {
        f += 25;
        p.note(f);
        if (p.wait(last, f, 100) === 0) return f;
      }
    };
    const fieldDue = firstDue(field);
    // Counted from its own write alone, the readout would be a frame late (the gap is a beat).
    expect(waitToWrite(readout, fieldDue, 150)).toBeGreaterThan(0);
    // Counted from the frame's first write, as `wait` does, it is due in the same frame …
    expect(p.wait(readout, fieldDue, 100)).toBe(0);
    // … and once the field has written in it, the readout joins that frame.
    p.wrote(fieldDue);
    expect(p.wait(readout, fieldDue + 5, 100)).toBe(0);
    // A text that wrote in this frame already does not write again in it.
    expect(p.wait(fieldDue, fieldDue + 5, 100)).toBeGreaterThan(0);
    // Nor does any in the next frame.
    expect(p.wait(readout, fieldDue + 25, 100)).toBeGreaterThan(0);
  });
});

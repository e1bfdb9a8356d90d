/**
 * The pace of the text that follows a drag: fields and readouts are written in the same frames.
 * While values keep changing, each is written at the start of a beat of `BEAT_MS`, and never
 * twice within its own shortest gap. Every write of text makes the browser lay out, paint and
 * rasterise again, and without a GPU the compositor then redraws everything between the view
 * and the texts that changed; a field written in one frame and a readout in the next cost two
 * such frames, the same writes together one.
 *
 * The gap is counted in frames too (`FramePace`): a gap in time alone costs more of each frame
 * as the frames get slower.
 */

/** The beat: about seven writes a second, which the eye can still read. */
export const BEAT_MS = 150;

/** Times closer than this (a nanosecond) are the same time: sums of doubles are not exact. */
const SAME_MS = 1e-6;

/**
 * How long to wait before writing again something last written at `last`, at `now` (both
 * performance.now() ms), never within `gap` ms of the last write: 0 to write now (a first
 * change after a pause, or the first frame of a new beat), else the time to the start of the
 * first beat that is at least `gap` after `last` (to within `SAME_MS`, so that rounding in
 * `last + gap` never costs a whole beat). `gap` ≤ 0 only aligns to beats.
 */
export function waitToWrite(last: number, now: number, gap: number): number {
  if (!Number.isFinite(last)) return 0;
  const beat = Math.floor(now / BEAT_MS);
  if (now - last >= gap - SAME_MS && beat > Math.floor(last / BEAT_MS)) return 0;
  let start = (beat + 1) * BEAT_MS;
  if (start - last < gap - SAME_MS) start += Math.ceil((gap - (start - last)) / BEAT_MS) * BEAT_MS;
  return start - now;
}

/** How long until the next beat starts, from `now` (ms): a check of whether to write then. */
export function toNextBeat(now: number): number {
  return BEAT_MS - (now % BEAT_MS);
}

/**
 * The fewest frames of a drag between two writes of one text. Seven writes a second are one
 * frame in nine at 60 frames a second, but one in four at 30 (a busy machine, a school laptop
 * without a GPU), where each write's layout, paint and raster then take that much more of the
 * frames the view needs. Counted in frames, the text's share of the work stays the same.
 */
export const FRAMES_PER_WRITE = 6;

/** Changes further apart than this are a pause, not frames of a drag. */
const PAUSE_MS = 100;

/**
 * The frame time of the changes that flow (a drag, an animation), from the times between them:
 * a running mean, which a pause does not disturb.
 */
export class FramePace {
  #last = -Infinity;
  #frameMs = 1000 / 60;

  /** Notes a change at `now` (performance.now() ms); a pause before it is not counted. */
  note(now: number): void {
    const dt = now - this.#last;
    this.#last = now;
    if (!(dt > 0 && dt <= PAUSE_MS)) return;
    this.#frameMs += (dt - this.#frameMs) * 0.25;
  }

  /** The mean frame time so far (ms); 1000/60 until two changes have been noted. */
  get frameMs(): number {
    return this.#frameMs;
  }

  /** Whether changes still flow at `now`: the last one came within two frames. */
  flowing(now: number): boolean {
    return now - this.#last <= 2 * this.#frameMs;
  }

  /**
   * How long to wait before writing again what was last written at `last` (as `waitToWrite`):
   * at least `gap` ms after it, and, while changes still flow, at least `FRAMES_PER_WRITE`
   * frames. Once they stop, the gap in time alone: the last values are written at the next
   * beat, as promptly as at any frame time.
   */
  wait(last: number, now: number, gap: number): number {
    const frames = this.flowing(now) ? FRAMES_PER_WRITE * this.#frameMs : 0;
    return waitToWrite(last, now, Math.max(gap, frames));
  }
}

/** The page's pace, which the fields and the readouts keep alike. */
export const pace = new FramePace();
let noted = false;

/**
 * Notes that values changed now: once per task, however many fields and readouts follow the
 * change, so that their writes in one update count as one frame.
 */
export function noteChange(): void {
  if (noted) return;
  noted = true;
  pace.note(performance.now());
  queueMicrotask(() => {
    noted = false;
  });
}

/**
 * The pace of the text that follows a drag: fields and readouts are written in the same frames.
 * While values keep changing, each is written at the start of a beat of `BEAT_MS`, and never
 * twice within its own shortest gap. Every write of text makes the browser lay out, paint and
 * rasterise again, and without a GPU the compositor then redraws everything between the view
 * and the texts that changed; a field written in one frame and a readout in the next cost two
 * such frames, the same writes together one.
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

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
import { trackDue } from './settle';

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
  /** When the texts were last written: the start of the last frame's writing that any began. */
  #written = -Infinity;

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
    // Once the changes stop (a field left, a value typed), each text counts from its own write.
    if (!this.flowing(now)) return waitToWrite(last, now, gap);
    const shared = this.#written;
    const join = JOIN_FRAMES * this.#frameMs;
    // Another text began to be written in this frame, and this one was not: it joins it.
    if (last < shared && now - shared < join) return 0;
    // Written in that frame too, or before it: due with the others, counted from its start.
    const from = last < shared + join ? shared : last;
    return waitToWrite(from, now, Math.max(gap, FRAMES_PER_WRITE * this.#frameMs));
  }

  /**
   * Notes that a text was written at `now`, as `wait` allowed. While changes flow, every text
   * counts its wait from the first write of the last frame that wrote any, so all are due in the
   * same frame: counted
   * each from its own last write, two texts a frame apart stayed a frame apart, beat after beat,
   * whenever the gap came to a whole beat (six frames of 25 ms), the later one always a frame
   * short in the first frame of the next. Writes within `JOIN_FRAMES` frames of that first one
   * belong to its frame.
   */
  wrote(now: number): void {
    if (!(now - this.#written < JOIN_FRAMES * this.#frameMs)) this.#written = now;
  }
}

/**
 * How long after the first write of a frame, in frames, another text's write still belongs to
 * that frame (the input handler and the animation callbacks of one frame, typesetting between).
 */
const JOIN_FRAMES = 0.75;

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

/**
 * Jobs waiting for the next animation frame, all run in one callback: a field that waits for
 * its beat looks again there, in the frames in which the readouts are written too (katex.ts),
 * so that what one beat writes changes in one frame. A timer written for it between frames ran
 * after the frame whose animation callbacks had written the readouts, one frame late. When no
 * frame comes (a hidden tab), a timer runs them every `IDLE_MS`.
 */
const jobs = new Set<() => void>();
let frame = 0;
let idle: ReturnType<typeof setTimeout> | 0 = 0;
const IDLE_MS = 2 * BEAT_MS;
// A field waiting for its beat is work due (settle.ts).
trackDue(() => jobs.size > 0);

/** Runs `job` in the next animation frame (once, however often it is asked for before then). */
export function inNextFrame(job: () => void): void {
  jobs.add(job);
  if (!frame && typeof requestAnimationFrame === 'function') frame = requestAnimationFrame(runJobs);
  idle ||= setTimeout(runJobs, IDLE_MS);
}

function runJobs(): void {
  if (frame && typeof cancelAnimationFrame === 'function') cancelAnimationFrame(frame);
  frame = 0;
  clearTimeout(idle);
  idle = 0;
  const due = [...jobs];
  jobs.clear();
  for (const job of due) job();
}

/**
 * The fine redraw of a view drawn by a software rasteriser, which has no multisampling: once a
 * view has been still for `FINE_DELAY_MS` it is drawn once more at twice the resolution, which
 * the browser scales down — smooth edges at rest, at no cost to the frames of a drag.
 */

/** How long a view is still before it is drawn again at twice the resolution. */
export const FINE_DELAY_MS = 200;

export class FineRedraw {
  readonly #ask: () => void;
  #next = false;
  #timer: ReturnType<typeof setTimeout> | undefined;
  /** When the view last drew at its everyday resolution (performance.now()). */
  #lastDraw = 0;

  /** `ask`: asks the view for a draw (its next one is fine). */
  constructor(ask: () => void) {
    this.#ask = ask;
  }

  /** Whether a fine redraw is on its way (the timer is armed). */
  get armed(): boolean {
    return this.#timer !== undefined;
  }

  /** Whether the next draw is to be the fine one. */
  get next(): boolean {
    return this.#next;
  }

  /** Takes the next draw's resolution: true once, for the fine draw asked for. */
  take(): boolean {
    const fine = this.#next;
    this.#next = false;
    return fine;
  }

  /**
   * Notes a draw at the everyday resolution: the fine one follows once the view has not drawn
   * for FINE_DELAY_MS — one timer, which a drag's frames move on by writing the time of their
   * draw, not by setting it again.
   */
  drewEveryday(): void {
    this.#lastDraw = performance.now();
    if (this.#timer === undefined) this.#arm(FINE_DELAY_MS);
  }

  #arm(ms: number): void {
    this.#timer = setTimeout(() => {
      const still = performance.now() - this.#lastDraw;
      if (still < FINE_DELAY_MS) {
        this.#arm(FINE_DELAY_MS - still);
        return;
      }
      this.#timer = undefined;
      this.#next = true;
      this.#ask();
    }, ms);
  }

  dispose(): void {
    clearTimeout(this.#timer);
    this.#timer = undefined;
  }
}

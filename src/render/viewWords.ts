/**
 * A 3-D view in words, for a screen reader: its name, its role (a picture, or an application
 * with keys of its own), the help for its keys, and what it shows now — written once the view
 * has been still for a moment, since a screen reader reads it on demand and a write every frame
 * of a drag would cost a layout pass each.
 */
import { TOUCH_WORDS, showTouchHint } from './touchHint';

/** How long a view is still before what it shows is written out in words. */
const DESCRIBE_DELAY_MS = 250;

let viewIds = 0;

export class ViewWords {
  /** What the view now shows (visually hidden; the canvas is described by it). */
  readonly #now: HTMLParagraphElement;
  #said: string | (() => string) = '';
  #describing: ReturnType<typeof setTimeout> | undefined;
  readonly #hideHint: () => void;

  /**
   * Names `canvas` by `label` and adds its words to `box`. With `keys` (what its keys do), the
   * canvas is a tab stop with role `application` (a screen reader in browse mode lets its keys
   * through), the help is linked to it, and a touch hint is shown; without, it is a picture.
   */
  constructor(box: HTMLElement, canvas: HTMLCanvasElement, label: string, keys?: string) {
    canvas.setAttribute('aria-label', label);
    this.#now = document.createElement('p');
    this.#now.className = 'visually-hidden';
    this.#now.id = `view-now-${++viewIds}`;
    const described = [this.#now.id];
    box.append(this.#now);
    if (keys) {
      canvas.tabIndex = 0;
      canvas.setAttribute('role', 'application');
      canvas.setAttribute('aria-roledescription', '3-D view');
      const help = document.createElement('p');
      help.className = 'visually-hidden';
      help.id = `view-keys-${viewIds}`;
      help.textContent = `${keys} ${TOUCH_WORDS}`;
      box.append(help);
      described.push(help.id);
    } else {
      canvas.setAttribute('role', 'img');
    }
    canvas.setAttribute('aria-describedby', described.join(' '));
    this.#hideHint = keys ? showTouchHint(box) : () => {};
  }

  /** Whether words are waiting to be written (the view has not been still long enough). */
  get due(): boolean {
    return this.#describing !== undefined;
  }

  /**
   * Says what the view now shows: the words, or a function that makes them, called only once
   * the view has been still for `DESCRIBE_DELAY_MS`.
   */
  describe(text: string | (() => string)): void {
    this.#said = text;
    clearTimeout(this.#describing);
    this.#describing = setTimeout(() => {
      this.#describing = undefined;
      const said = typeof this.#said === 'string' ? this.#said : this.#said();
      if (this.#now.textContent !== said) this.#now.textContent = said;
    }, DESCRIBE_DELAY_MS);
  }

  dispose(): void {
    clearTimeout(this.#describing);
    this.#describing = undefined;
    this.#hideHint();
  }
}

/**
 * A slider under the finger contract (render/fingers.ts). A browser's own range input takes a
 * finger the moment it lands: a reader's scroll that starts on its track sets the value to
 * wherever the finger was. On a touch screen (`any-pointer: coarse`, styles.css) the input lets
 * pointers through to its wrapper, which moves it only when meant:
 *
 * - a drag that starts on the thumb (within a fingertip of it) and goes sideways moves it;
 * - a tap on the track sets the value there;
 * - a steep swipe scrolls the page and leaves the value alone; a cancelled drag puts it back.
 *
 * A mouse on such a screen drags from wherever it presses, as a browser's slider does. The input
 * itself stays what the keyboard and a screen reader use; every change reaches its listeners as
 * `input` and `change` events.
 */
import { fingerGestures, grabRadius } from '../render/fingers';

/** The thumb's width, CSS px (styles.css sizes it). */
const THUMB_PX = 20;

/** Wraps `input` (a range input) so that fingers move it only when they mean to. */
export function touchSlider(input: HTMLInputElement): HTMLSpanElement {
  const wrap = document.createElement('span');
  wrap.className = 'slider-wrap';
  wrap.append(input);
  const min = (): number => Number(input.min || 0);
  const max = (): number => Number(input.max || 100);
  const box = (): DOMRect => input.getBoundingClientRect();
  const thumbX = (): number => {
    const r = box();
    const span = max() - min();
    const f = span > 0 ? (Number(input.value) - min()) / span : 0;
    return r.left + THUMB_PX / 2 + f * (r.width - THUMB_PX);
  };
  const valueAt = (x: number): number => {
    const r = box();
    const f = Math.max(
      0,
      Math.min(1, (x - r.left - THUMB_PX / 2) / Math.max(1, r.width - THUMB_PX)),
    );
    return min() + f * (max() - min());
  };
  const set = (v: number): void => {
    const before = input.value;
    input.value = String(v); // the input snaps it to its step and range
    if (input.value !== before) input.dispatchEvent(new Event('input', { bubbles: true }));
  };
  let grip = 0;
  let was = '';
  /** Whether the input lets pointers through to the wrapper (a touch screen's styles). */
  const ours = (): boolean => getComputedStyle(input).pointerEvents === 'none';
  fingerGestures(wrap, {
    begin(down) {
      if (!ours()) return false;
      was = input.value;
      if (down.pointerType !== 'touch') {
        input.focus({ preventScroll: true });
        grip = 0;
        set(valueAt(down.clientX));
        return true;
      }
      grip = down.clientX - thumbX();
      return Math.abs(grip) <= grabRadius(down);
    },
    move(e) {
      set(valueAt(e.clientX - grip));
    },
    end() {
      input.dispatchEvent(new Event('change', { bubbles: true }));
    },
    cancel() {
      set(Number(was));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    },
    tap(e) {
      if (!ours()) return;
      was = input.value;
      set(valueAt(e.clientX));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    },
  });
  return wrap;
}

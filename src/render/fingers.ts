/**
 * The contract between a finger and the page, the same on every view and plot (docs/embed-api.md,
 * "Touch"). A touch is nobody's until it has moved `TOUCH_SLOP_PX`:
 *
 * - steeper than 45° it is the page's: it scrolls, and nothing in the panel changes;
 * - sideways (45° or flatter) it is the panel's, for the rest of the gesture, in every direction;
 * - held still for `HOLD_MS` it is the panel's in every direction, up and down too (the page does
 *   not scroll under it): the way to do what a steep drag would;
 * - a second finger makes it a pinch (the view zooms, or the page does), and undoes what the first
 *   finger had changed;
 * - one that lifts before it moved is a tap.
 *
 * The element the gesture starts on has `touch-action: pan-y` (CSS), so the browser scrolls the
 * steep ones itself and lets the flat ones through. Should the browser take a gesture the panel
 * has already taken (it sends `pointercancel`), the panel undoes it: a scroll never changes the
 * state. A mouse or a pen drags at once, as always.
 */

/** How far a finger moves before its gesture is decided, CSS px. */
export const TOUCH_SLOP_PX = 10;

/** A touch that lifts sooner than this, without having moved, is a tap. */
export const TAP_MS = 450;

/** A touch held still this long is a press-and-hold: the panel's, in every direction. */
export const HOLD_MS = 450;

export interface FingerHandlers {
  /**
   * A drag begins, from the pointer's press (for a touch, once it proved sideways, or was held:
   * `held`). Return false to decline it (a touch then goes to the page).
   */
  begin(down: PointerEvent, held: boolean): boolean;
  move(e: PointerEvent): void;
  /** The drag ended as the person meant it. */
  end(): void;
  /** The drag was not meant (the page took it, or a second finger came): undo what it did. */
  cancel(): void;
  /** A touch lifted where it landed. */
  tap?(e: PointerEvent): void;
  /** Two fingers moved apart (scale > 1) or together since the last call. */
  pinch?(scale: number): void;
}

export interface FingerOptions {
  /** Only touches: a mouse and a pen are someone else's (three.js's orbit controls, say). */
  readonly touchOnly?: boolean;
  /** Listen in the capture phase and keep touches from the element's descendants' listeners. */
  readonly capture?: boolean;
}

type Phase = 'idle' | 'pending' | 'drag' | 'pinch' | 'done';

/** What a gesture is, decided from how it moved since it landed (pure: the rule itself). */
export function classifyTouch(dx: number, dy: number): 'pending' | 'page' | 'panel' {
  if (Math.hypot(dx, dy) < TOUCH_SLOP_PX) return 'pending';
  return Math.abs(dy) > Math.abs(dx) ? 'page' : 'panel';
}

/**
 * Listens to `target`'s pointers under the finger contract. Returns the function that stops
 * listening (a drag under way is ended first).
 */
export function fingerGestures(
  target: Element,
  handlers: FingerHandlers,
  options: FingerOptions = {},
): () => void {
  const touches = new Map<number, { x: number; y: number }>();
  let phase: Phase = 'idle';
  let down: PointerEvent | null = null;
  let downAt = 0;
  let mouse: number | null = null;
  let spread = 0;
  let hold: ReturnType<typeof setTimeout> | undefined;
  /** A held touch is the panel's: its moves are kept from scrolling the page. */
  let owned = false;

  const distance = (): number => {
    const [a, b] = [...touches.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  };
  const finish = (how: 'end' | 'cancel'): void => {
    if (phase === 'drag') handlers[how]();
  };

  const onDown = (e: Event): void => {
    const p = e as PointerEvent;
    if (p.pointerType !== 'touch') {
      if (options.touchOnly || p.button !== 0 || mouse !== null) return;
      if (handlers.begin(p, false)) {
        mouse = p.pointerId;
        (target as HTMLElement).setPointerCapture?.(p.pointerId);
      }
      return;
    }
    if (options.capture) e.stopPropagation();
    touches.set(p.pointerId, { x: p.clientX, y: p.clientY });
    if (touches.size === 1) {
      phase = 'pending';
      down = p;
      downAt = performance.now();
      clearTimeout(hold);
      hold = setTimeout(() => {
        if (phase !== 'pending' || !down) return;
        if (handlers.begin(down, true)) {
          phase = 'drag';
          owned = true;
          target.classList.add('held');
        }
      }, HOLD_MS);
    } else if (touches.size === 2 && phase !== 'done') {
      clearTimeout(hold);
      finish('cancel');
      phase = 'pinch';
      spread = distance();
    } else {
      if (phase === 'pinch') phase = 'done';
    }
  };

  const onMove = (e: Event): void => {
    const p = e as PointerEvent;
    if (p.pointerType !== 'touch') {
      if (p.pointerId === mouse) handlers.move(p);
      return;
    }
    const t = touches.get(p.pointerId);
    if (!t) return;
    if (options.capture) e.stopPropagation();
    t.x = p.clientX;
    t.y = p.clientY;
    if (phase === 'pending' && down) {
      const verdict = classifyTouch(p.clientX - down.clientX, p.clientY - down.clientY);
      if (verdict === 'page') {
        clearTimeout(hold);
        phase = 'done';
      } else if (verdict === 'panel') {
        clearTimeout(hold);
        if (handlers.begin(down, false)) {
          phase = 'drag';
          handlers.move(p);
        } else phase = 'done';
      }
    } else if (phase === 'drag') {
      handlers.move(p);
    } else if (phase === 'pinch') {
      const now = distance();
      if (spread > 0 && now > 0) handlers.pinch?.(now / spread);
      spread = now;
    }
  };

  const onUp = (e: Event): void => {
    const p = e as PointerEvent;
    const cancelled = e.type === 'pointercancel';
    if (p.pointerType !== 'touch') {
      if (p.pointerId !== mouse) return;
      mouse = null;
      if (cancelled) handlers.cancel();
      else handlers.end();
      return;
    }
    if (!touches.delete(p.pointerId)) return;
    if (options.capture) e.stopPropagation();
    clearTimeout(hold);
    if (phase === 'pending' && !cancelled && performance.now() - downAt < TAP_MS) {
      phase = 'done';
      handlers.tap?.(p);
    }
    finish(cancelled ? 'cancel' : 'end');
    phase = touches.size === 0 ? 'idle' : 'done';
    if (phase === 'idle') {
      down = null;
      owned = false;
      target.classList.remove('held');
    }
  };
  // Only a held touch is kept from the page's scroll; every other one scrolls as it would.
  const onTouchMove = (e: Event): void => {
    if (owned && e.cancelable) e.preventDefault();
  };

  const listen = { capture: options.capture ?? false };
  target.addEventListener('pointerdown', onDown, listen);
  target.addEventListener('pointermove', onMove, listen);
  target.addEventListener('pointerup', onUp, listen);
  target.addEventListener('pointercancel', onUp, listen);
  target.addEventListener('touchmove', onTouchMove, { passive: false });
  return () => {
    clearTimeout(hold);
    target.removeEventListener('touchmove', onTouchMove);
    if (mouse !== null) handlers.end();
    else finish('end');
    target.removeEventListener('pointerdown', onDown, listen);
    target.removeEventListener('pointermove', onMove, listen);
    target.removeEventListener('pointerup', onUp, listen);
    target.removeEventListener('pointercancel', onUp, listen);
  };
}

/**
 * How far from a handle's centre a press still grabs it, in CSS px: a fingertip's half-width for
 * a touch (a 44 px target), a generous cursor's for a mouse or a pen.
 */
export function grabRadius(e: PointerEvent): number {
  return e.pointerType === 'touch' ? 22 : 12;
}

/**
 * Points about (x, y) to hit-test, nearest first: the point itself, then rings at a third, two
 * thirds and the whole of `radius`, eight directions each. A handle under any of them is grabbed.
 */
export function probeOffsets(radius: number): ReadonlyArray<readonly [number, number]> {
  const out: Array<readonly [number, number]> = [[0, 0]];
  for (const f of [1 / 3, 2 / 3, 1]) {
    for (let k = 0; k < 8; k++) {
      const a = (k * Math.PI) / 4;
      out.push([Math.cos(a) * radius * f, Math.sin(a) * radius * f]);
    }
  }
  return out;
}

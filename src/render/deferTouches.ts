/**
 * The finger contract (fingers.ts) for a surface whose own pointer listeners were written for a
 * mouse: a touch is kept from them until it is decided. A sideways or held drag then reaches them
 * as if it had just landed (a copy of its `pointerdown`, then its moves); a tap reaches them as a
 * press and a release; a steep swipe never does (the page scrolls). Should the browser or a
 * second finger take a drag they were given, they get a `pointercancel` and `undo` puts back what
 * they changed. Mice and pens pass untouched.
 */
import { HOLD_MS, TAP_MS, classifyTouch } from './fingers';

/** Copies a pointer event, for the listeners that were kept from the real one. */
function copy(type: string, e: PointerEvent): PointerEvent {
  return new PointerEvent(type, {
    bubbles: true,
    cancelable: true,
    composed: true,
    pointerId: e.pointerId,
    pointerType: e.pointerType,
    isPrimary: e.isPrimary,
    clientX: e.clientX,
    clientY: e.clientY,
    screenX: e.screenX,
    screenY: e.screenY,
    button: type === 'pointermove' ? -1 : 0,
    buttons: type === 'pointerup' || type === 'pointercancel' ? 0 : 1,
    width: e.width,
    height: e.height,
  });
}

/**
 * Holds `surface`'s touches back from its listeners until the contract decides them. `save` is
 * called as a drag is handed over and returns the function that undoes it. Returns the function
 * that stops.
 */
export function deferTouches(surface: Element, save: () => () => void): () => void {
  let phase: 'idle' | 'pending' | 'passing' | 'done' = 'idle';
  let down: PointerEvent | null = null;
  let target: EventTarget | null = null;
  let downAt = 0;
  let undo: (() => void) | null = null;
  let hold: ReturnType<typeof setTimeout> | undefined;
  let held = false;
  const fingers = new Set<number>();
  /** Our own copies go through; only real touches are held back. */
  let replaying = false;

  const handOver = (): void => {
    if (!down || !target) return;
    clearTimeout(hold);
    undo = save();
    phase = 'passing';
    replaying = true;
    try {
      target.dispatchEvent(copy('pointerdown', down));
    } finally {
      replaying = false;
    }
  };
  const takeBack = (): void => {
    if (phase === 'passing' && down && target) {
      replaying = true;
      try {
        target.dispatchEvent(copy('pointercancel', down));
      } finally {
        replaying = false;
      }
      undo?.();
    }
    undo = null;
    phase = 'done';
  };

  const onDown = (e: Event): void => {
    const p = e as PointerEvent;
    if (replaying || p.pointerType !== 'touch') return;
    fingers.add(p.pointerId);
    e.stopImmediatePropagation();
    if (fingers.size > 1) {
      clearTimeout(hold);
      takeBack();
      return;
    }
    phase = 'pending';
    down = p;
    target = e.target;
    downAt = performance.now();
    hold = setTimeout(() => {
      if (phase !== 'pending') return;
      held = true;
      handOver();
    }, HOLD_MS);
  };
  const onMove = (e: Event): void => {
    const p = e as PointerEvent;
    if (replaying || p.pointerType !== 'touch' || !fingers.has(p.pointerId)) return;
    if (phase === 'pending' && down) {
      const verdict = classifyTouch(p.clientX - down.clientX, p.clientY - down.clientY);
      if (verdict === 'page') {
        clearTimeout(hold);
        phase = 'done';
      } else if (verdict === 'panel') handOver();
    }
    if (phase !== 'passing') e.stopImmediatePropagation();
  };
  const onUp = (e: Event): void => {
    const p = e as PointerEvent;
    if (replaying || p.pointerType !== 'touch' || !fingers.delete(p.pointerId)) return;
    clearTimeout(hold);
    const cancelled = e.type === 'pointercancel';
    if (phase === 'pending' && !cancelled && performance.now() - downAt < TAP_MS) handOver();
    if (phase !== 'passing') e.stopImmediatePropagation();
    else if (cancelled) {
      // After the listeners have seen the cancel: put back what the drag changed.
      const u = undo;
      queueMicrotask(() => u?.());
    }
    undo = null;
    if (fingers.size === 0) {
      phase = 'idle';
      down = null;
      target = null;
      held = false;
    } else phase = 'done';
  };
  const onTouchMove = (e: Event): void => {
    if (held && phase === 'passing' && e.cancelable) e.preventDefault();
  };

  surface.addEventListener('pointerdown', onDown, true);
  surface.addEventListener('pointermove', onMove, true);
  surface.addEventListener('pointerup', onUp, true);
  surface.addEventListener('pointercancel', onUp, true);
  surface.addEventListener('touchmove', onTouchMove, { passive: false });
  return () => {
    clearTimeout(hold);
    surface.removeEventListener('pointerdown', onDown, true);
    surface.removeEventListener('pointermove', onMove, true);
    surface.removeEventListener('pointerup', onUp, true);
    surface.removeEventListener('pointercancel', onUp, true);
    surface.removeEventListener('touchmove', onTouchMove);
  };
}

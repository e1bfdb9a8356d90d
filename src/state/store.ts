/**
 * One store per panel group (embed-api.md): the state, its validation and its listeners.
 * Panels never mutate the state: they call `setState`, and redraw when notified.
 */
import type { LabState, Mode, StateInput, StateKey } from './keys';
import { DEFAULT_STATE, PARSERS, REPRESENTATION_OF, isStateKey, rangeMessage, show } from './keys';
import { PRESETS } from './presets';
import { reconcile } from './rotation';
import type { Q8Element } from '../core';
import { q8Quat } from '../core';
import type { Derived } from './derived';
import { derive } from './derived';

export type Listener = (state: LabState) => void;

/** Parses and validates a change; throws a RangeError naming the first bad key. */
export function parseInput(input: StateInput): Partial<LabState> {
  if (input === null || typeof input !== 'object') {
    throw new RangeError(`setState expects an object of state keys, got ${show(input)}`);
  }
  const out: Record<string, unknown> = {};
  const entries = Object.entries(input);
  const preset = entries.find(([k]) => k === 'preset');
  if (preset) {
    const name = typeof preset[1] === 'string' ? preset[1].trim() : preset[1];
    if (typeof name !== 'string' || !Object.prototype.hasOwnProperty.call(PRESETS, name)) {
      throw new RangeError(
        `preset: expected one of ${Object.keys(PRESETS).join(', ')}, got ${show(preset[1])}`,
      );
    }
    Object.assign(out, PRESETS[name]!.state);
  }
  let lastRepresentation: Mode | undefined;
  for (const [key, value] of entries) {
    if (key === 'preset') continue;
    if (!isStateKey(key)) throw new RangeError(`${show(key)} is not a state key`);
    if (value === undefined) continue;
    out[key] = PARSERS[key](value);
    lastRepresentation = REPRESENTATION_OF[key] ?? lastRepresentation;
  }
  // Choosing an element of Q8 turns the t by it, as the q8 panel's buttons do (from an
  // attribute, a link or setState alike), unless the same change says how to turn it.
  // Own keys only: a host page's `Object.prototype.element` is not a change (nor `mode` below).
  if (Object.hasOwn(input, 'element') && input.element !== undefined && !lastRepresentation) {
    out.quat = [...q8Quat(out.element as Q8Element)];
    lastRepresentation = 'quat';
  }
  // Keys of one representation without `mode` make that representation the mode.
  if (!Object.hasOwn(input, 'mode') && lastRepresentation) out.mode = lastRepresentation;
  return out as Partial<LabState>;
}

function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b))
    return (
      a.length === b.length &&
      a.every(
        (x, i) =>
          x === b[i] || (typeof x === 'object' && JSON.stringify(x) === JSON.stringify(b[i])),
      )
    );
  return a === b;
}

function freezeState(s: LabState): LabState {
  for (const value of Object.values(s)) if (Array.isArray(value)) Object.freeze(value);
  return Object.freeze(s);
}

export class LabStore {
  #state: LabState;
  #derived: Derived | undefined;
  readonly #listeners = new Set<Listener>();
  /** Changes made while listeners are being told of an earlier one, told after it, in order. */
  readonly #queue: LabState[] = [];
  #notifying = false;

  constructor(initial: StateInput = {}) {
    this.#state = freezeState(reconcile({ ...DEFAULT_STATE, ...parseInput(initial) }));
  }

  /** The current state: a frozen plain object. */
  get state(): LabState {
    return this.#state;
  }

  /** What the panels display, computed from the state (cached until the next change). */
  get derived(): Derived {
    return (this.#derived ??= derive(this.#state, this.#cameraHalfWidth));
  }

  /**
   * Validates and applies a change. On bad input it throws a RangeError naming the key and
   * changes nothing. Returns true if the state changed (listeners are told only then).
   */
  setState(input: StateInput): boolean {
    const change = parseInput(input);
    const next = freezeState(reconcile({ ...this.#state, ...change }));
    const changed = (Object.keys(next) as StateKey[]).some(
      (k) => !sameValue(next[k], this.#state[k]),
    );
    if (!changed) return false;
    this.#state = next;
    this.#derived = undefined;
    this.#notify(next);
    return true;
  }

  /**
   * Tells every listener of a change. A listener that changes the state again (a host's
   * `statechange` handler calling `setState`) has its change told after this one has reached
   * every listener, so that each sees the changes in the order they were made.
   */
  #notify(state: LabState): void {
    this.#queue.push(state);
    if (this.#notifying) return;
    this.#notifying = true;
    try {
      for (let s = this.#queue.shift(); s; s = this.#queue.shift())
        for (const listener of [...this.#listeners]) listener(s);
    } finally {
      this.#notifying = false;
      this.#queue.length = 0;
    }
  }

  /**
   * Applies what it can of a change from text that may be bad (attributes, URLs): the preset
   * first, then each key on its own. Returns the messages of what was refused; never throws.
   */
  applyLenient(input: Readonly<Record<string, string>>): string[] {
    const errors: string[] = [];
    const tryApply = (part: StateInput): void => {
      try {
        this.setState(part);
      } catch (e) {
        errors.push(rangeMessage(e));
      }
    };
    const { preset, ...rest } = input;
    const keys = Object.keys(rest);
    if (preset !== undefined) {
      // A preset with its overrides, if they are all good, is one change.
      try {
        this.setState({ preset, ...rest } as StateInput);
        return errors;
      } catch (e) {
        rangeMessage(e);
        tryApply({ preset });
      }
    } else {
      try {
        this.setState(rest as StateInput);
        return errors;
      } catch (e) {
        // A refused key: fall through to one key at a time.
        rangeMessage(e);
      }
    }
    // Mode last, so that the representation's keys are in place when it switches.
    keys.sort((a, b) => (a === 'mode' ? 1 : 0) - (b === 'mode' ? 1 : 0));
    for (const key of keys) tryApply({ [key]: rest[key] } as StateInput);
    return errors;
  }

  /** Calls `listener` after every change; returns the function that stops it. */
  subscribe(listener: Listener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  #hover: string | null = null;
  readonly #hoverListeners = new Set<(id: string | null) => void>();

  /**
   * What the learner points at (a corner of Table 1, say), shared by the panels of the group so
   * that it is highlighted in all of them. Transient: not part of the state or the URL.
   */
  get hover(): string | null {
    return this.#hover;
  }

  setHover(id: string | null): void {
    if (id === this.#hover) return;
    this.#hover = id;
    for (const fn of [...this.#hoverListeners]) fn(id);
  }

  onHover(fn: (id: string | null) => void): () => void {
    this.#hoverListeners.add(fn);
    return () => this.#hoverListeners.delete(fn);
  }

  #cameraHalfWidth: number | null = null;

  /**
   * The half-width, in picture units, of the frame the camera panel's lines are drawn in: 1 for
   * a photo (its half-width is the unit), null for the group's own picture. Transient: a photo
   * never goes into the state or the URL.
   */
  get cameraHalfWidth(): number | null {
    return this.#cameraHalfWidth;
  }

  setCameraHalfWidth(halfWidth: number | null): void {
    if (halfWidth === this.#cameraHalfWidth) return;
    this.#cameraHalfWidth = halfWidth;
    this.#derived = undefined;
  }

  #boards = 0;
  readonly #boardListeners = new Set<() => void>();

  /**
   * Whether a projective panel of the group shows its board, so that the scene panel stands it
   * in its 3-D world too (§1). Transient, like `hover`: `showBoard` returns the function that
   * takes the panel's claim back.
   */
  get boardShown(): boolean {
    return this.#boards > 0;
  }

  showBoard(): () => void {
    this.#boards++;
    if (this.#boards === 1) for (const fn of [...this.#boardListeners]) fn();
    let shown = true;
    return () => {
      if (!shown) return;
      shown = false;
      this.#boards--;
      if (this.#boards === 0) for (const fn of [...this.#boardListeners]) fn();
    };
  }

  onBoard(fn: () => void): () => void {
    this.#boardListeners.add(fn);
    return () => this.#boardListeners.delete(fn);
  }

  /** How many listeners are attached (for leak tests). */
  get listenerCount(): number {
    return this.#listeners.size + this.#hoverListeners.size + this.#boardListeners.size;
  }
}

import { describe, expect, it } from 'vitest';
import type { Derived, LabState, StateKey } from '../../src/state';
import { DEFAULT_STATE, LabStore, STATE_KEYS } from '../../src/state';
import { INPUTS, inputValues } from '../../src/state/inputs';

/** The keys of the state a turn of the t is made of (what `derived.quat` is computed from). */
const TURN_KEYS: readonly StateKey[] = [
  'mode',
  'order',
  'frame',
  'angles',
  'axis',
  'angle',
  'quat',
];

/** The state keys each input reads, found by reading it through a state that records reads. */
function keysRead(name: keyof typeof INPUTS): Set<StateKey> {
  const read = new Set<StateKey>();
  const state = new Proxy({ ...DEFAULT_STATE, scene: 't' } as LabState, {
    get(target, key) {
      read.add(key as StateKey);
      return target[key as StateKey];
    },
  });
  const store = new LabStore();
  const derived = new Proxy(store.derived, {
    get(target, key) {
      if (key === 'quat') TURN_KEYS.forEach((k) => read.add(k));
      return target[key as keyof Derived];
    },
  });
  INPUTS[name](state, derived);
  return read;
}

describe('what drawings are drawn from (state/inputs.ts)', () => {
  it('names every state key in some input, so that a part showing it redraws when it changes', () => {
    const named = new Set(
      Object.keys(INPUTS).flatMap((n) => [...keysRead(n as keyof typeof INPUTS)]),
    );
    expect(STATE_KEYS.filter((k) => !named.has(k))).toEqual([]);
  });

  it('changes its values when a key it reads changes, and not otherwise', () => {
    const store = new LabStore();
    const before = inputValues(store.state, store.derived, ['world', 'viewer']);
    store.setState({ yaw: 10 });
    const turned = inputValues(store.state, store.derived, ['world', 'viewer']);
    expect(JSON.stringify(turned)).not.toBe(JSON.stringify(before));
    // A turn of the t is not part of the boxes' world...
    store.setState({ angles: [10, 20, 30] });
    expect(JSON.stringify(inputValues(store.state, store.derived, ['world', 'viewer']))).toBe(
      JSON.stringify(turned),
    );
    // ...but is of the t's, whichever way it is given.
    store.setState({ scene: 't' });
    const t = JSON.stringify(inputValues(store.state, store.derived, ['world']));
    store.setState({ mode: 'axis', axis: [0, 0, 1], angle: 40 });
    expect(JSON.stringify(inputValues(store.state, store.derived, ['world']))).not.toBe(t);
    expect(keysRead('viewer')).toEqual(new Set(['eye', 'yaw', 'pitch', 'd', 'fov']));
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { rotationError } from './support';
import {
  DEFAULT_STATE,
  LabStore,
  PRESET_NAMES,
  acquireStore,
  groupCount,
  queryFromState,
  readQuery,
  releaseStore,
} from '../../src/state';
import { EULER_FRAMES, EULER_ORDERS, quatToMatrix, eulerToMatrix } from '../../src/core';

const DEG = Math.PI / 180;

describe('LabStore', () => {
  it('starts at the Eq 9 rotation with every representation in agreement', () => {
    const s = new LabStore();
    expect(s.state.angles).toEqual([45, 30, 18]);
    expect(s.derived.axisAngle.axis.map((x) => x.toFixed(3))).toEqual(['0.475', '0.357', '0.805']);
    expect(s.derived.axisAngle.angle.toFixed(3)).toBe('60.025');
    expect(rotationError(s.state)).toBeLessThan(1e-12);
  });

  it('the edited representation keeps exactly what was given; the others follow', () => {
    const s = new LabStore();
    s.setState({ axis: [0, 0, 2], angle: 250 });
    expect(s.state.mode).toBe('axis');
    expect(s.state.axis).toEqual([0, 0, 2]);
    expect(s.state.angle).toBe(250);
    expect(rotationError(s.state)).toBeLessThan(1e-12);
    s.setState({ quat: [2, 0, 0, 0] });
    expect(s.state.mode).toBe('quat');
    expect(s.state.quat).toEqual([2, 0, 0, 0]);
    expect(s.state.angles).toEqual([0, 0, 0]);
    s.setState({ angles: '10, 20, 30' });
    expect(s.state.mode).toBe('euler');
    expect(s.state.angles).toEqual([10, 20, 30]);
  });

  it('keeps Euler angles exactly as typed even past ±180 and at gimbal lock', () => {
    const s = new LabStore();
    s.setState({ angles: [200, 90, -370], order: 'XYZ' });
    expect(s.state.angles).toEqual([200, 90, -370]);
    expect(s.derived.euler.gimbalLock).toBe(true);
    expect(s.derived.gimbalLockMeasure).toBeLessThan(1e-12);
  });

  it('all representations agree after any change, for every order and frame', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_ORDERS),
        fc.constantFrom(...EULER_FRAMES),
        fc.tuple(
          fc.double({ min: -360, max: 360, noNaN: true }),
          fc.double({ min: -360, max: 360, noNaN: true }),
          fc.double({ min: -360, max: 360, noNaN: true }),
        ),
        fc.constantFrom('euler', 'axis', 'quat'),
        (order, frame, a, mode) => {
          const s = new LabStore();
          s.setState({ order, frame, angles: a });
          if (mode !== 'euler') s.setState({ mode } as never);
          // In gimbal lock the Euler triple (third angle 0) carries the rotation only to the
          // contract's tolerance; elsewhere all representations agree to rounding.
          expect(rotationError(s.state)).toBeLessThan(
            s.derived.euler.gimbalLock && mode !== 'euler' ? 1e-6 : 1e-9,
          );
          // derived.euler lists solutions of the same matrix.
          for (const sol of s.derived.euler.solutions) {
            const m = eulerToMatrix([sol[0] * DEG, sol[1] * DEG, sol[2] * DEG], order, frame);
            const diff = Math.max(
              ...m.flat().map((x, i) => Math.abs(x - quatToMatrix(s.derived.quat).flat()[i]!)),
            );
            expect(diff).toBeLessThan(1e-6);
          }
        },
      ),
      {
        numRuns: 200,
        // A case that once failed: deep in gimbal lock for a proper Euler order (see the core's euler tests).
        examples: [['XZX', 'extrinsic', [0, -2.8647889756541162e-8, 0], 'quat']],
      },
    );
  });

  it('rejects bad input with a RangeError naming the key, and changes nothing', () => {
    const s = new LabStore();
    const before = s.state;
    const bad: [object, RegExp][] = [
      [{ angles: '1,2' }, /^angles: expected 3 numbers/],
      [{ angles: [1, NaN, 3] }, /^angles: expected a finite number/],
      [{ axis: '0,0,0' }, /^axis: must not be all zeros/],
      [{ quat: [0, 0, 0, 0] }, /^quat: must not be all zeros/],
      [{ order: 'XXZ' }, /^order: expected one of/],
      [{ frame: 'global' }, /^frame: expected one of extrinsic, intrinsic/],
      [{ d: 0 }, /^d: expected a number greater than 0/],
      [{ d: '-1' }, /^d: expected a number from 0/],
      [{ balance: 180 }, /^balance: expected a number in \[0, 180\)/],
      [{ fov: '360' }, /^fov: /],
      [{ thetaMax: 0 }, /^thetaMax: /],
      [{ perturb: '0.1,1.5' }, /^perturb: expected a whole number/],
      [{ angle: '1e999' }, /^angle: expected a finite number/],
      [{ angle: '12abc' }, /^angle: expected a number/],
      [{ yaw: '' }, /^yaw: expected a number/],
      [{ pitch: 91 }, /^pitch: expected a number from -90 to 90/],
      [{ preset: 'nope' }, /^preset: expected one of/],
      [{ colour: 'red' }, /"colour" is not a state key/],
      [{ angles: [1, 2, 3], d: -5 }, /^d:/],
    ];
    for (const [input, message] of bad) {
      expect(() => s.setState(input as never)).toThrow(RangeError);
      expect(() => s.setState(input as never)).toThrow(message);
      expect(s.state).toBe(before);
    }
  });

  it('applies presets first, then explicit keys, and keeps no preset key', () => {
    const s = new LabStore();
    s.setState({ preset: 'fig7', pitch: 20 });
    expect(s.state.eye).toEqual([0, -3, 0]);
    expect(s.state.pitch).toBe(20);
    expect('preset' in s.state).toBe(false);
    for (const name of PRESET_NAMES) {
      const t = new LabStore({ preset: name });
      expect(rotationError(t.state)).toBeLessThan(1e-9);
    }
  });

  it('eq11 / eq12 / app2 presets are computed by the core (W7, W10)', () => {
    const fmt = (v: readonly number[]) => v.map((x) => x.toFixed(1)).join(', ');
    expect(fmt(new LabStore({ preset: 'eq11' }).state.angles)).toBe('67.1, 28.6, 78.6');
    expect(fmt(new LabStore({ preset: 'eq12' }).state.angles)).toBe('-41.5, -62.8, -67.6');
    const app2 = new LabStore({ preset: 'app2' }).state;
    expect(app2.axis.map((x) => x.toFixed(4))).toEqual(['0.5806', '0.4882', '0.6516']);
    expect((180 - app2.angle / 2).toFixed(1)).toBe('83.3');
  });

  it('tells listeners after every change and not when nothing changed', () => {
    const s = new LabStore();
    const seen: number[] = [];
    const stop = s.subscribe((st) => seen.push(st.angles[0]));
    s.setState({ angles: [1, 2, 3] });
    s.setState({ angles: [1, 2, 3] });
    s.setState({ angles: [5, 2, 3] });
    stop();
    s.setState({ angles: [9, 2, 3] });
    expect(seen).toEqual([1, 5]);
    expect(s.listenerCount).toBe(0);
  });

  it('applyLenient keeps the good keys and reports the bad ones', () => {
    const s = new LabStore();
    const errors = s.applyLenient({ order: 'XYZ', angles: 'ten,20,30', d: '2' });
    expect(s.state.order).toBe('XYZ');
    expect(s.state.d).toBe(2);
    expect(s.state.angles).toEqual([45, 30, 18]);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatch(/^angles:/);
  });

  it('the q8 element key turns the t by it, as its button does, unless the change turns it too', () => {
    const s = new LabStore();
    s.setState({ element: '-k' });
    // −k = (0, 0, 0, −1): a half turn about z (the t's turn, and the group's, follows).
    expect(s.state.quat).toEqual([0, 0, 0, -1]);
    expect(s.state.mode).toBe('quat');
    expect(s.derived.quat.map((x) => Math.abs(x))).toEqual([0, 0, 0, 1]);
    // From text, as an attribute or a link gives it: the article's name of the same element.
    const t = new LabStore();
    expect(t.applyLenient({ element: 'A3B' })).toEqual([]);
    expect(t.state.element).toBe('-k');
    expect(t.state.quat).toEqual([0, 0, 0, -1]);
    // Said together with a turn, the turn given stands.
    s.setState({ element: 'i', angles: [10, 20, 30] });
    expect(s.state.element).toBe('i');
    expect(s.state.angles).toEqual([10, 20, 30]);
    expect(s.state.mode).toBe('euler');
  });

  it('derived.misrepresentation is Table 2 for the state', () => {
    const s = new LabStore({ preset: 'table2' });
    expect(s.derived.misrepresentation.toFixed(5)).toBe('0.13325');
    s.setState({ perturb: [0.005, 2] });
    expect(s.derived.misrepresentation.toFixed(5)).toBe('0.13349');
    s.setState({ perturb: [0, 2], balance: 90 });
    expect(s.derived.misrepresentation.toPrecision(4)).toBe('0.03909');
  });

  it('state and derived are frozen', () => {
    const s = new LabStore();
    expect(Object.isFrozen(s.state)).toBe(true);
    expect(Object.isFrozen(s.state.angles)).toBe(true);
    expect(Object.isFrozen(s.derived)).toBe(true);
    expect(Object.isFrozen(s.derived.matrix[0])).toBe(true);
  });
});

describe('groups', () => {
  it('share one store per group name, drop it with its last holder, and keep ungrouped stores apart', () => {
    const before = groupCount();
    const a = acquireStore('g1');
    const b = acquireStore('g1');
    expect(a).toBe(b);
    expect(acquireStore(null)).not.toBe(acquireStore(null));
    expect(groupCount()).toBe(before + 1);
    releaseStore('g1');
    expect(groupCount()).toBe(before + 1);
    releaseStore('g1');
    expect(groupCount()).toBe(before);
  });
});

describe('URL', () => {
  it('round trips the state through the query string', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...PRESET_NAMES),
        fc.constantFrom('lab', 'rotation', 'picture'),
        (preset, panel) => {
          const s = new LabStore({ preset });
          const query = queryFromState(s.state, panel);
          const read = readQuery(query);
          expect(read.panel).toBe(panel);
          const t = new LabStore();
          expect(t.applyLenient(read.input)).toEqual([]);
          expect(rotationError(t.state)).toBeLessThan(1e-9);
          for (const k of ['mode', 'order', 'frame', 'scene', 'projection', 'd', 'fov'] as const)
            expect(t.state[k]).toEqual(s.state[k]);
          const qa = t.derived.quat;
          const qb = s.derived.quat;
          const dot = Math.abs(qa.reduce((acc, x, i) => acc + x * qb[i]!, 0));
          expect(dot).toBeCloseTo(1, 9);
        },
      ),
    );
  });

  it('writes the representation being edited and only non-default other keys', () => {
    const q = queryFromState(DEFAULT_STATE, 'lab');
    expect(q).toBe('mode=euler&order=ZYX&frame=extrinsic&angles=45,30,18');
    expect(readQuery('?panel=gimbal&angles=1,2,3&bogus=1').unknown).toEqual(['bogus']);
  });
});

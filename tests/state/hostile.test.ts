import { afterEach, describe, expect, it } from 'vitest';
import { LabStore, originOf, readQuery } from '../../src/state';

// What a hostile-input pass found (issue 42): each of these failed before its fix.
describe('hostile input to a store', () => {
  afterEach(() => {
    delete (Object.prototype as Record<string, unknown>).element;
    delete (Object.prototype as Record<string, unknown>).mode;
  });

  it('a cyclic array is a RangeError naming its key, and the state is kept', () => {
    const s = new LabStore();
    const c: unknown[] = [1, 2];
    c.push(c);
    expect(() => s.setState({ eye: c as never })).toThrow(RangeError);
    expect(() => s.setState({ eye: c as never })).toThrow(/^eye: /);
    const deep: unknown[] = [];
    deep.push([deep, deep], 1, 2);
    expect(() => s.setState({ angles: deep as never })).toThrow(/^angles: /);
    expect(s.state.eye).toEqual([0, 0, 0]);
  });

  it('a polluted Object.prototype changes nothing: only own keys count', () => {
    (Object.prototype as Record<string, unknown>).element = 'i';
    (Object.prototype as Record<string, unknown>).mode = 'quat';
    const s = new LabStore();
    const quat = s.state.quat;
    s.setState({ yaw: 9 });
    expect(s.state.yaw).toBe(9);
    expect(s.state.quat).toEqual(quat);
    expect(s.state.mode).toBe('euler');
    expect(s.state.element).toBe('i'); // the default, not the prototype's doing
  });

  it('listeners see the changes in the order they were made, even when one changes the state', () => {
    const s = new LabStore();
    const first: number[] = [];
    const second: number[] = [];
    s.subscribe((state) => {
      first.push(state.yaw);
      if (state.yaw === 80) s.setState({ yaw: 30 });
    });
    s.subscribe((state) => second.push(state.yaw));
    s.setState({ yaw: 80 });
    expect(first).toEqual([80, 30]);
    expect(second).toEqual([80, 30]);
    expect(s.state.yaw).toBe(30);
  });

  it('a listener that throws leaves the store working', () => {
    const s = new LabStore();
    const off = s.subscribe(() => {
      throw new Error('host bug');
    });
    expect(() => s.setState({ yaw: 1 })).toThrow('host bug');
    off();
    const seen: number[] = [];
    s.subscribe((state) => seen.push(state.yaw));
    s.setState({ yaw: 2 });
    expect(seen).toEqual([2]);
  });
});

describe('the link', () => {
  it('says which keys were given more than once, and uses the last', () => {
    const q = readQuery('?yaw=oops&yaw=20&pitch=1&bogus=1&bogus=2');
    expect(q.input.yaw).toBe('20');
    expect(q.repeated).toEqual(['yaw=20']);
    expect(q.unknown).toEqual(['bogus']);
  });

  it('reads the parent’s origin, and only an origin', () => {
    expect(readQuery('?panel=rotation&parent=https://blog.example').parent).toBe(
      'https://blog.example',
    );
    expect(originOf('https://blog.example')).toBe('https://blog.example');
    expect(originOf('https://blog.example/')).toBe('https://blog.example');
    expect(originOf('https://blog.example/post')).toBeNull();
    expect(originOf('javascript:alert(1)')).toBeNull();
    expect(originOf('*')).toBeNull();
  });
});

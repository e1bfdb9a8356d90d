import { afterEach, describe, expect, it, vi } from 'vitest';
import { beginWork, trackDue, whenSettled, working } from '../../src/render/settle';

/** Whether `p` has resolved after the fake clock has run `ms` on. */
async function resolvedAfter(p: Promise<unknown>, ms: number): Promise<boolean> {
  let done = false;
  void p.then(() => (done = true));
  await vi.advanceTimersByTimeAsync(ms);
  return done;
}

describe('what the page still has due (settle.ts)', () => {
  afterEach(() => vi.useRealTimers());

  it('settles only after two quiet frames once marked work and due work are over', async () => {
    vi.useFakeTimers();
    // Without animation frames (Node), a "frame" is the 100 ms fallback.
    let due = true;
    const untrack = trackDue(() => due);
    const done = beginWork();
    expect(working()).toBe(true);
    const settled = whenSettled();
    expect(await resolvedAfter(settled, 500)).toBe(false);
    done();
    expect(working()).toBe(true); // still due
    expect(await resolvedAfter(settled, 500)).toBe(false);
    due = false;
    expect(working()).toBe(false);
    // One quiet frame is not enough: an observer's report may still be on its way.
    expect(await resolvedAfter(settled, 100)).toBe(false);
    expect(await resolvedAfter(settled, 100)).toBe(true);
    untrack();
  });

  it('starts counting quiet frames again when work comes back between them', async () => {
    vi.useFakeTimers();
    let due = false;
    const untrack = trackDue(() => due);
    const settled = whenSettled();
    expect(await resolvedAfter(settled, 100)).toBe(false);
    due = true;
    expect(await resolvedAfter(settled, 100)).toBe(false);
    due = false;
    expect(await resolvedAfter(settled, 100)).toBe(false);
    expect(await resolvedAfter(settled, 100)).toBe(true);
    untrack();
  });

  it('gives up after its timeout, and an untracked source no longer counts', async () => {
    vi.useFakeTimers();
    const untrack = trackDue(() => true);
    expect(await resolvedAfter(whenSettled(450), 600)).toBe(true);
    expect(working()).toBe(true);
    untrack();
    expect(working()).toBe(false);
    // Marking work done twice ends it once.
    const done = beginWork();
    const other = beginWork();
    done();
    done();
    expect(working()).toBe(true);
    other();
    expect(working()).toBe(false);
  });
});

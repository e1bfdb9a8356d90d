import { afterEach, describe, expect, it, vi } from 'vitest';
import { onPageEvent, pageEventUsers, usePageEvents } from '../../src/render/pageEvents';

describe('page events are attached by elements, not by importing (pageEvents.ts)', () => {
  afterEach(() => vi.unstubAllGlobals());

  it('follows an event only while some element uses the page, and stops after the last', () => {
    const page = new EventTarget();
    vi.stubGlobal('window', page);
    let heard = 0;
    onPageEvent('window', 'beforeprint', () => heard++);
    page.dispatchEvent(new Event('beforeprint'));
    expect(heard).toBe(0); // registered, not attached
    const first = usePageEvents();
    const second = usePageEvents();
    expect(pageEventUsers()).toBe(2);
    page.dispatchEvent(new Event('beforeprint'));
    expect(heard).toBe(1); // attached once, however many elements
    first();
    first(); // released twice: counted once
    page.dispatchEvent(new Event('beforeprint'));
    expect(heard).toBe(2);
    second();
    expect(pageEventUsers()).toBe(0);
    page.dispatchEvent(new Event('beforeprint'));
    expect(heard).toBe(2);
    // Registered while in use: attached at once.
    const again = usePageEvents();
    let late = 0;
    onPageEvent('window', 'afterprint', () => late++);
    page.dispatchEvent(new Event('afterprint'));
    expect(late).toBe(1);
    again();
  });
});

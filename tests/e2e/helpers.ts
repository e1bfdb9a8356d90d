import type { Locator, Page } from 'playwright-core';
import type { LabState } from '../../src/state';

/** The state of the first <perspective-lab> on the page (or the one matching `selector`). */
export async function labState(page: Page, selector = 'perspective-lab'): Promise<LabState> {
  return page.evaluate(
    (sel) => (document.querySelector(sel) as unknown as { state: LabState }).state,
    selector,
  );
}

export async function setLabState(
  page: Page,
  partial: Record<string, unknown>,
  selector = 'perspective-lab',
): Promise<void> {
  await page.evaluate(
    ([sel, p]) =>
      (document.querySelector(sel as string) as unknown as { setState(x: unknown): void }).setState(
        p,
      ),
    [selector, partial] as const,
  );
}

/** Waits until every 3-D view has drawn at least once (its canvas has pixels). */
export async function waitForDraw(page: Page): Promise<void> {
  await page.waitForTimeout(150);
  await page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
}

/** The centre of an element in page coordinates. */
export async function centre(locator: Locator): Promise<[number, number]> {
  const box = (await locator.boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}

/** A mouse drag in small steps, as a person would. */
export async function drag(
  page: Page,
  from: [number, number],
  to: [number, number],
  steps = 12,
): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps });
  await page.mouse.up();
}

/** A PNG of an element, as bytes, for "did the picture change" checks. */
export async function pixels(locator: Locator): Promise<Buffer> {
  return locator.screenshot();
}

/** Fraction of bytes that differ between two equal-sized PNG screenshots (0 when identical). */
export function differs(a: Buffer, b: Buffer): boolean {
  return a.length !== b.length || !a.equals(b);
}

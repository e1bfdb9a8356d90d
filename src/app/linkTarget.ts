/**
 * Links that open where they point (index.html): a link with a preset opens at the part of the
 * lab the preset is about, and the address bar's link names the part on screen (`#part=NAME`),
 * so that a link copied from it opens there too. A `#tour=` step points at its own target.
 */
import type { PerspectiveLabElement } from '../embed/element';
import type { PanelName } from '../state';
import { PRESETS } from '../state';

type Part = Exclude<PanelName, 'lab'>;

/** The part of the lab a preset is about, from the keys it sets. */
export function partOfPreset(name: string): Part | null {
  const state = PRESETS[name]?.state;
  if (!state) return null;
  if ('p' in state || 'q' in state) return 'compose';
  if ('thetaMax' in state || 'perturb' in state) return 'airy';
  if ('angles' in state || 'axis' in state || 'quat' in state) return 'rotation';
  if ('scene' in state || 'eye' in state || 'yaw' in state || 'fov' in state) return 'picture';
  return null;
}

const PART_HASH = /(?:^#|&)part=([a-z0-9]+)/;

/** The part a link's hash names, if any. */
export function partOfHash(hash: string): string | null {
  return PART_HASH.exec(hash)?.[1] ?? null;
}

function slot(el: PerspectiveLabElement, part: string): HTMLElement | null {
  return el.shadowRoot?.querySelector<HTMLElement>(`.part[data-part="${part}"]`) ?? null;
}

/**
 * Scrolls to the part the link is about (its `#part=`, else its preset's part), unless a tour
 * step points elsewhere; then keeps `#part=` of the address bar on the part on screen.
 */
export function followLinkTargets(
  el: PerspectiveLabElement,
  preset: string | undefined,
  writeHash: (hash: string) => void,
): void {
  const tour = /tour=[\w-]+/.test(location.hash);
  const wanted = partOfHash(location.hash) ?? (preset ? partOfPreset(preset) : null);
  if (!tour && wanted) {
    // Every part holds its final height before it loads (placeholder.ts): the place is right.
    requestAnimationFrame(() => slot(el, wanted)?.scrollIntoView({ block: 'start' }));
  }
  let timer = 0;
  const note = (): void => {
    clearTimeout(timer);
    timer = window.setTimeout(() => {
      if (/tour=[\w-]+/.test(location.hash)) return;
      const parts = [...(el.shadowRoot?.querySelectorAll<HTMLElement>('.part') ?? [])];
      // The part across a third of the way down the screen.
      const y = innerHeight / 3;
      const on = parts.find((p) => {
        const r = p.getBoundingClientRect();
        return r.top <= y && r.bottom > y;
      });
      const name = on?.dataset.part;
      const first = parts[0]?.dataset.part;
      const hash = name && name !== first ? `#part=${name}` : '';
      if (hash !== location.hash && (hash || partOfHash(location.hash))) writeHash(hash);
    }, 250);
  };
  addEventListener('scroll', note, { passive: true });
}

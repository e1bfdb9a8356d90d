/**
 * `<perspective-lab>` in Svelte 5 markup, for svelte-check (opt in:
 * `import type {} from 'perspective-lab/svelte'`). Attributes are the element's own and every
 * state key as text, so `panel="nonsense"` is an error; `onstatechange` receives the state as
 * the event's detail.
 */
import type { HTMLAttributes } from 'svelte/elements';
import type { LabState, PerspectiveLabAttributes, PerspectiveLabElement } from '../embed/index.js';

declare module 'svelte/elements' {
  interface SvelteHTMLElements {
    'perspective-lab': Omit<HTMLAttributes<PerspectiveLabElement>, keyof PerspectiveLabAttributes> &
      PerspectiveLabAttributes & {
        /** After every change of state from any source, and once with the initial state. */
        onstatechange?: (event: CustomEvent<LabState>) => void;
      };
  }
}

/**
 * `<perspective-lab>` in React 19's JSX (opt in: `import type {} from 'perspective-lab/react'`,
 * or "types": ["perspective-lab/react"] in tsconfig.json). Attributes are the element's own and
 * every state key as text; React 19 listens for the custom event by its exact, lowercase name,
 * `onstatechange` (an `onStateChange` would never fire, so it is not offered).
 */
import type { HTMLAttributes, Ref } from 'react';
import type { LabState, PerspectiveLabAttributes, PerspectiveLabElement } from '../embed/index.js';

type PerspectiveLabJsx = Omit<
  HTMLAttributes<PerspectiveLabElement>,
  keyof PerspectiveLabAttributes
> &
  PerspectiveLabAttributes & {
    ref?: Ref<PerspectiveLabElement>;
    /** After every change of state from any source, and once with the initial state. */
    onstatechange?: (event: CustomEvent<LabState>) => void;
  };

declare module 'react' {
  namespace JSX {
    interface IntrinsicElements {
      'perspective-lab': PerspectiveLabJsx;
    }
  }
}

/**
 * `<perspective-lab>` in Vue 3 templates, for vue-tsc with strictTemplates (opt in:
 * `import type {} from 'perspective-lab/vue'`). Attributes are the element's own and every state
 * key as text; `@statechange` receives the state as the event's detail. Vue must also be told
 * the tag is a custom element (compilerOptions.isCustomElement; docs/frameworks.md).
 */
import type { DefineComponent } from 'vue';
import type { LabState, PerspectiveLabAttributes } from '../embed/index.js';

declare module 'vue' {
  interface GlobalComponents {
    'perspective-lab': DefineComponent<
      PerspectiveLabAttributes & {
        /** After every change of state from any source, and once with the initial state. */
        onStatechange?: (event: CustomEvent<LabState>) => void;
      }
    >;
  }
}

/**
 * The embed entry point, built as dist/perspective-lab.js (and the package's main export): a
 * small module that defines `<perspective-lab>`; each panel's code loads on first use. An
 * article page adds one script tag and any number of elements.
 */
import type { PanelName, StateKey } from '../state';
import type { Theme } from './element';
import { definePerspectiveLab } from './element';

export { PerspectiveLabElement, definePerspectiveLab } from './element';
export { setAssetPath } from '../render/assetPath';
export type { Theme } from './element';
export type { Derived, LabState, PanelName, StateInput, StateKey } from '../state';

/**
 * The element's attributes, as a framework's JSX or a template checker sees them: the element's
 * own, then every state key as text (docs/embed-api.md).
 */
export type PerspectiveLabAttributes = {
  panel?: PanelName;
  group?: string;
  aspect?: string;
  theme?: Theme;
  present?: boolean | '';
  preset?: string;
} & { [K in StateKey]?: string };

definePerspectiveLab();

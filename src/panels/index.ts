/**
 * The panels by name (embed-api.md). `lab` is every panel, linked.
 */
import type { PanelName } from '../state';
import type { Panel, PanelContext, PanelFactory } from './panel';
import { h } from './panel';
import { createRotationPanel } from './rotation/rotationPanel';
import { createGimbalPanel } from './gimbal/gimbalPanel';
import { createComposePanel } from './compose/composePanel';
import { createAiryPanel } from './airy/airyPanel';

export type { Panel, PanelContext, PanelFactory } from './panel';
export { default as panelCss } from './styles.css?inline';

/** A panel that is named in the contract but not built yet says so plainly. */
function notYet(title: string): PanelFactory {
  return ({ container }: PanelContext): Panel => {
    const el = h(
      'div',
      { class: 'placeholder', 'data-placeholder': title },
      `${title}: this panel is not built yet.`,
    );
    container.append(el);
    return { update() {}, destroy: () => el.remove() };
  };
}

function lab(context: PanelContext): Panel {
  const parts = [
    createRotationPanel(context),
    createGimbalPanel(context),
    createComposePanel(context),
  ];
  return {
    update: () => parts.forEach((p) => p.update()),
    destroy: () => parts.forEach((p) => p.destroy()),
  };
}

export const PANELS: Readonly<Record<PanelName, PanelFactory>> = {
  lab,
  rotation: createRotationPanel,
  gimbal: createGimbalPanel,
  compose: createComposePanel,
  scene: notYet('The 3-D scene (§2, Fig 5)'),
  picture: notYet('The picture plane (§2, §4)'),
  airy: createAiryPanel,
};

/**
 * The panels by name (embed-api.md). `lab` is every panel, linked.
 */
import type { PanelName } from '../state';
import type { Panel, PanelContext, PanelFactory } from './panel';
import { createRotationPanel } from './rotation/rotationPanel';
import { createGimbalPanel } from './gimbal/gimbalPanel';
import { createComposePanel } from './compose/composePanel';
import { createAiryPanel } from './airy/airyPanel';
import { createPicturePanel } from './picture/picturePanel';
import { createScenePanel } from './scene/scenePanel';

export type { Panel, PanelContext, PanelFactory } from './panel';
export { default as panelCss } from './styles.css?inline';

function lab(context: PanelContext): Panel {
  // §3 (rotations), then §2 (the scene and its picture), then §4 (Airy's analysis).
  const parts = [
    createRotationPanel(context),
    createGimbalPanel(context),
    createComposePanel(context),
    createScenePanel(context),
    createPicturePanel(context),
    createAiryPanel(context),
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
  scene: createScenePanel,
  picture: createPicturePanel,
  airy: createAiryPanel,
};

/**
 * The panels by name (embed-api.md). `lab` is every panel, linked.
 */
import type { PanelName } from '../state';
import type { Panel, PanelContext, PanelFactory } from './panel';
import { whileVisible } from './panel';
import { createRotationPanel } from './rotation/rotationPanel';
import { createGimbalPanel } from './gimbal/gimbalPanel';
import { createComposePanel } from './compose/composePanel';
import { createAiryPanel } from './airy/airyPanel';
import { createPicturePanel } from './picture/picturePanel';
import { createScenePanel } from './scene/scenePanel';

export type { Panel, PanelContext, PanelFactory } from './panel';
export { default as panelCss } from './styles.css?inline';

/** The panel of `factory`, updating only while near the screen (see `whileVisible`). */
const visibleOnly =
  (factory: PanelFactory): PanelFactory =>
  (context) => {
    const before = context.container.lastElementChild;
    const panel = factory(context);
    const root = context.container.lastElementChild;
    return root && root !== before ? whileVisible(panel, root) : panel;
  };

function lab(context: PanelContext): Panel {
  // §3 (rotations), then §2 (the scene and its picture), then §4 (Airy's analysis).
  const parts = [
    createRotationPanel,
    createGimbalPanel,
    createComposePanel,
    createScenePanel,
    createPicturePanel,
    createAiryPanel,
  ].map((factory) => visibleOnly(factory)(context));
  return {
    update: () => parts.forEach((p) => p.update()),
    destroy: () => parts.forEach((p) => p.destroy()),
  };
}

export const PANELS: Readonly<Record<PanelName, PanelFactory>> = {
  lab,
  rotation: visibleOnly(createRotationPanel),
  gimbal: visibleOnly(createGimbalPanel),
  compose: visibleOnly(createComposePanel),
  scene: visibleOnly(createScenePanel),
  picture: visibleOnly(createPicturePanel),
  airy: visibleOnly(createAiryPanel),
};

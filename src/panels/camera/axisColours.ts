/** The colour of each scene direction's lines (as the `.swatch.axis-*` rules in styles.css). */
import type { SceneAxis } from '../../state';

export const AXIS_COLOURS: Readonly<Record<SceneAxis, string>> = {
  x: '#d1432f',
  y: '#2e9d4a',
  z: '#2f6fd6',
};

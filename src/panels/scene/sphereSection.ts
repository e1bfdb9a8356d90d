/**
 * The scene panel's glass sphere (§1, issue 29), on request: the sphere round the eye in the 3-D
 * view (render/glassSphere.ts) and, beside it, the sphere unrolled by the picture's map
 * (unrolledSphere.ts), with a checkbox and a few words.
 */
import type { Vec3 } from '../../core';
import type { LabState, LabStore } from '../../state';
import { worldOf } from '../../state';
import type { Group } from 'three';
import { createGlassSphere } from '../../render/glassSphere';
import { checkField } from '../controls';
import { h } from '../panel';
import { pictureExtent } from '../picture/svg';
import { createUnrolledSphere } from './unrolledSphere';
import { DEG } from '../../core/units';

export interface SphereSection {
  readonly field: HTMLElement;
  readonly section: HTMLElement;
  /** The 3-D sphere, for the view's scene (hidden until asked for). */
  readonly group: Group;
  /** Before the view draws: the sphere where the eye is. */
  beforeDraw(s: LabState, world: ReturnType<typeof worldOf>): void;
  /** On a change of state: the unrolled sphere again. */
  update(s: LabState): void;
  dispose(): void;
}

export function createSphereSection(store: LabStore, redraw: () => void): SphereSection {
  const sphere = createGlassSphere();
  sphere.group.visible = false;
  const unrolled = createUnrolledSphere();
  const { element: field, input: box } = checkField({
    label: 'The glass sphere (§1): the rays pierce it, the picture is a map of it',
    name: 'glass-sphere',
  });
  const note = h(
    'p',
    { class: 'readout-text', 'data-readout': 'glass-sphere' },
    '§1 sets the painter inside a sphere of glass: every ray from the scene to the eye pierces it at one point, so a picture is a map of the sphere, and every way of drawing is a way of ironing the sphere flat. Here it has the picture plane’s radius d, so the flat picture touches it on the line of sight; the blue outline is the patch the picture shows (through the picture’s own map), and the red dots are where Table 1’s corners’ rays pierce it.',
  );
  const section = h('div', { class: 'glass-sphere', hidden: '' }, note, unrolled.element);
  const drawUnrolled = (s: LabState): void => unrolled.draw(s, worldOf(s, store.derived.quat));
  box.addEventListener('change', () => {
    sphere.group.visible = box.checked;
    section.hidden = !box.checked;
    if (box.checked) drawUnrolled(store.state);
    redraw();
  });
  return {
    field,
    section,
    group: sphere.group,
    beforeDraw(s, world) {
      if (!box.checked) return;
      const extent = pictureExtent(s);
      sphere.update({
        eye: s.eye as Vec3,
        yaw: s.yaw * DEG,
        pitch: s.pitch * DEG,
        d: s.d,
        projection: s.projection,
        balance: s.balance * DEG,
        halfWidth: extent,
        halfHeight: (extent * 3) / 4,
        points: world.corners.map((c) => c.p),
      });
    },
    update(s) {
      if (box.checked) drawUnrolled(s);
    },
    dispose() {
      sphere.dispose();
    },
  };
}

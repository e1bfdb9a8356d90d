import { describe, expect, it } from 'vitest';
import { LabStore, rotationKeys } from '../../src/state';
import { EULER_FRAMES, EULER_ORDERS } from '../../src/core';

// A drag undone (render/viewDrags.ts, `cancel`) puts the rotation back with rotationKeys.
describe('rotationKeys: a rotation put back exactly', () => {
  it('in Euler mode, for all 12 orders in both frames', () => {
    for (const order of EULER_ORDERS) {
      for (const frame of EULER_FRAMES) {
        const store = new LabStore({ mode: 'euler', order, frame, angles: [45, 30, 18] });
        const was = store.state;
        const keys = rotationKeys(was);
        store.setState({ angles: [-120, 80, 33.3] });
        store.setState({
          order: order === 'XYZ' ? 'ZXZ' : 'XYZ',
          frame: frame === 'extrinsic' ? 'intrinsic' : 'extrinsic',
        });
        expect(store.state).not.toEqual(was);
        store.setState(keys);
        expect(store.state).toEqual(was);
      }
    }
  });

  it('in axis-and-angle and quaternion mode, after a drag moved to another mode', () => {
    for (const initial of [
      { mode: 'axis', axis: [0.2, -0.4, 0.9], angle: 250 },
      { mode: 'quat', quat: [0.1, -0.7, 0.2, 0.5] },
    ] as const) {
      const store = new LabStore(initial);
      const was = store.state;
      const keys = rotationKeys(was);
      store.setState({ mode: 'euler', angles: [10, 20, 30] });
      store.setState(keys);
      expect(store.state).toEqual(was);
    }
  });
});

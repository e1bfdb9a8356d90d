import { describe, expect, it } from 'vitest';
import { DEG, radians, rotationX } from '../../src/core';
import type { LabState } from '../../src/state';
import { DEFAULT_STATE } from '../../src/state';

describe('the state’s angles are typed in degrees', () => {
  it('refuses them where the core asks for radians, until converted', () => {
    const state: LabState = { ...DEFAULT_STATE, angle: 30, angles: [10, 20, 30] };
    // @ts-expect-error: the state's angle is in degrees, rotationX wants radians
    rotationX(state.angle);
    // @ts-expect-error: an Euler angle from the state, unconverted
    rotationX(state.angles[0]);
    // @ts-expect-error: the field of view too
    rotationX(state.fov);
    expect(rotationX(radians(state.angle))).toEqual(rotationX(30 * DEG));
    expect(radians(state.angles[2])).toBe(Math.PI / 6);
  });
});

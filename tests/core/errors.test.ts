import { describe, expect, it } from 'vitest';
import * as core from '../../src/core';
import type { EulerFrame, EulerOrder, Mat3, Quat, Vec3 } from '../../src/core';

const R: Mat3 = core.rotationZ(0.3);
const v: Vec3 = [1, 2, 3];
const q: Quat = [1, 0, 0, 0];
const notRotation: Mat3 = [
  [2, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
const bad = <T>(x: unknown) => x as T;

/** [description, call, the message must match]. Every call must throw a RangeError. */
const cases: [string, () => unknown, RegExp][] = [
  // not finite
  ['rotationX(NaN)', () => core.rotationX(NaN), /angle must be a finite number, got NaN/],
  ['rotationY(Infinity)', () => core.rotationY(Infinity), /angle must be a finite number/],
  ['rotationZ("1")', () => core.rotationZ(bad('1')), /angle must be a finite number, got "1"/],
  [
    'multiply with NaN',
    () =>
      core.multiply(R, [
        [NaN, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    /b\[0\]\[0\] must be a finite/,
  ],
  [
    'multiply with 2 rows',
    () =>
      core.multiply(
        bad([
          [1, 0, 0],
          [0, 1, 0],
        ]),
        R,
      ),
    /a must be a 3×3 matrix/,
  ],
  [
    'transform with short v',
    () => core.transform(R, bad([1, 2])),
    /v must be an array of 3 numbers/,
  ],
  ['transpose(null)', () => core.transpose(bad(null)), /m must be a 3×3 matrix/],
  [
    'determinant with Infinity',
    () =>
      core.determinant([
        [1, 0, 0],
        [0, Infinity, 0],
        [0, 0, 1],
      ]),
    /m\[1\]\[1\]/,
  ],
  ['dot with NaN', () => core.dot([NaN, 0, 0], v), /a\[0\] must be a finite/],
  ['cross with undefined', () => core.cross(v, bad(undefined)), /b must be an array of 3/],
  // zero length
  ['normalize(0)', () => core.normalize([0, 0, 0]), /v must have non-zero length/],
  [
    'axisAngleToMatrix zero axis',
    () => core.axisAngleToMatrix([0, 0, 0], 1),
    /axis must have non-zero length/,
  ],
  [
    'quatFromAxisAngle zero axis',
    () => core.quatFromAxisAngle([0, 0, 0], 1),
    /axis must have non-zero length/,
  ],
  [
    'composeAxisAngle zero first axis',
    () => core.composeAxisAngle({ axis: [0, 0, 0], angle: 1 }, { axis: v, angle: 1 }),
    /first\.axis must have non-zero length/,
  ],
  [
    'composeAxisAngle NaN second angle',
    () => core.composeAxisAngle({ axis: v, angle: 1 }, { axis: v, angle: NaN }),
    /second\.angle must be a finite/,
  ],
  [
    'vanishingPoint zero direction',
    () => core.vanishingPoint([0, 0, 0]),
    /direction must have non-zero length/,
  ],
  ['quatNormalize(0)', () => core.quatNormalize([0, 0, 0, 0]), /q must have non-zero length/],
  ['quatInverse(0)', () => core.quatInverse([0, 0, 0, 0]), /q must have non-zero length/],
  ['quatRotate zero q', () => core.quatRotate([0, 0, 0, 0], v), /q must have non-zero length/],
  ['quatToMatrix zero q', () => core.quatToMatrix([0, 0, 0, 0]), /q must have non-zero length/],
  [
    'quatToAxisAngle zero q',
    () => core.quatToAxisAngle([0, 0, 0, 0]),
    /q must have non-zero length/,
  ],
  ['quatSlerp zero b', () => core.quatSlerp(q, [0, 0, 0, 0], 0.5), /b must have non-zero length/],
  ['quatMultiply NaN', () => core.quatMultiply(q, [NaN, 0, 0, 0]), /b\[0\] must be a finite/],
  ['quatNorm 3 numbers', () => core.quatNorm(bad([1, 2, 3])), /q must be an array of 4 numbers/],
  ['quatConjugate Infinity', () => core.quatConjugate([Infinity, 0, 0, 0]), /q\[0\]/],
  [
    'quatNormalize overflow',
    () => core.quatNormalize([1e308, 1e308, 1e308, 1e308]),
    /q is too long/,
  ],
  // order and frame
  [
    'eulerToMatrix bad order',
    () => core.eulerToMatrix(v, bad<EulerOrder>('XXY'), 'extrinsic'),
    /order must be one of XYZ/,
  ],
  [
    'eulerToMatrix lower-case order',
    () => core.eulerToMatrix(v, bad<EulerOrder>('xyz'), 'extrinsic'),
    /order must be one of/,
  ],
  [
    'eulerToMatrix bad frame',
    () => core.eulerToMatrix(v, 'XYZ', bad<EulerFrame>('global')),
    /frame must be 'extrinsic' or 'intrinsic', got "global"/,
  ],
  [
    'eulerToMatrix NaN angle',
    () => core.eulerToMatrix([0, NaN, 0], 'XYZ', 'extrinsic'),
    /angles\[1\] must be a finite/,
  ],
  [
    'matrixToEuler bad order',
    () => core.matrixToEuler(R, bad<EulerOrder>('ABC'), 'extrinsic'),
    /order must be one of/,
  ],
  [
    'matrixToEuler bad frame',
    () => core.matrixToEuler(R, 'XYZ', bad<EulerFrame>('')),
    /frame must be/,
  ],
  [
    'gimbalAxes bad order',
    () => core.gimbalAxes(v, bad<EulerOrder>(3), 'intrinsic'),
    /order must be one of/,
  ],
  [
    'gimbalLockMeasure bad frame',
    () => core.gimbalLockMeasure(v, 'ZXZ', bad<EulerFrame>(null)),
    /frame must be/,
  ],
  [
    'quatFromEuler bad order',
    () => core.quatFromEuler(v, bad<EulerOrder>('XY'), 'extrinsic'),
    /order must be one of/,
  ],
  // domain
  [
    'matrixToEuler not a rotation',
    () => core.matrixToEuler(notRotation, 'XYZ', 'extrinsic'),
    /m must be a rotation matrix/,
  ],
  [
    'matrixToAxisAngle not a rotation',
    () => core.matrixToAxisAngle(notRotation),
    /m must be a rotation matrix/,
  ],
  [
    'quatFromMatrix reflection',
    () =>
      core.quatFromMatrix([
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, -1],
      ]),
    /m must be a rotation matrix/,
  ],
  ['quatSlerp t > 1', () => core.quatSlerp(q, q, 1.5), /t must be in \[0, 1\]/],
  ['quatSlerp t < 0', () => core.quatSlerp(q, q, -1e-9), /t must be in \[0, 1\]/],
  ['projectLinear d = 0', () => core.projectLinear(v, 0), /d must be greater than 0/],
  ['projectLinear d < 0', () => core.projectLinear(v, -1), /d must be greater than 0/],
  ['projectLinear NaN point', () => core.projectLinear([0, 0, NaN]), /p\[2\] must be a finite/],
  ['vanishingPoint d NaN', () => core.vanishingPoint(v, NaN), /d must be a finite/],
  ['lookUp NaN h', () => core.lookUp(v, NaN, 0), /h must be a finite/],
  ['lookUp Infinity theta', () => core.lookUp(v, 0, -Infinity), /theta must be a finite/],
  ['circleImage r = 0', () => core.circleImage(0, 1, 5), /r must be greater than 0/],
  ['circleImage z0 ≤ r', () => core.circleImage(2, 1, 2), /z0 must be greater than r/],
  ['circleImage d = 0', () => core.circleImage(1, 1, 5, 0), /d must be greater than 0/],
  ['coneHalfAngle z0 ≤ b', () => core.coneHalfAngle(1, 2, 1), /z0 must be greater than b/],
  ['airyRadius θ < 0', () => core.airyRadius(-0.1), /theta must be in \[0, π\)/],
  ['airyRadius θ = π', () => core.airyRadius(Math.PI), /theta must be in \[0, π\)/],
  ['airyRadius NaN', () => core.airyRadius(NaN), /theta must be a finite/],
  ['airyRadius β = π', () => core.airyRadius(1, Math.PI), /balanceRadius must be in \[0, π\)/],
  ['airyRadius β < 0', () => core.airyRadius(1, -1), /balanceRadius must be in/],
  ['airyInverse r < 0', () => core.airyInverse(-1), /r must be ≥ 0/],
  ['airyInverse r = Infinity', () => core.airyInverse(Infinity), /r must be a finite/],
  ['projectAiry NaN', () => core.projectAiry([NaN, 0, 1]), /p\[0\] must be a finite/],
  ['projectAiry bad β', () => core.projectAiry(v, 4), /balanceRadius must be in/],
  [
    'airyMisrepresentation θmax = 0',
    () => core.airyMisrepresentation(0),
    /thetaMax must be in \(0, π\)/,
  ],
  [
    'airyMisrepresentation θmax = π',
    () => core.airyMisrepresentation(Math.PI),
    /thetaMax must be in \(0, π\)/,
  ],
  [
    'airyMisrepresentation h(0) ≠ 0',
    () => core.airyMisrepresentation(1, { perturbation: (t) => 1 + t }),
    /perturbation must vanish at θ = 0/,
  ],
  [
    'airyMisrepresentation h not a function',
    () => core.airyMisrepresentation(1, { perturbation: bad(3) }),
    /perturbation must be a function/,
  ],
  [
    'airyMisrepresentation bad β',
    () => core.airyMisrepresentation(1, { balanceRadius: NaN }),
    /balanceRadius must be a finite/,
  ],
  [
    'rotationsFromDirectionCosines c11 > 1',
    () => core.rotationsFromDirectionCosines(1.5, 0, 0),
    /c11 must be in \[−1, 1\]/,
  ],
  [
    'rotationsFromDirectionCosines c31 = 1',
    () => core.rotationsFromDirectionCosines(0, 1, 0),
    /c31 must not be ±1/,
  ],
];

describe('every RangeError rule of the contract', () => {
  it.each(cases)('%s', (_name, call, message) => {
    let error: unknown;
    try {
      call();
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(RangeError);
    expect((error as Error).message).toMatch(message);
  });

  it('valid degenerate inputs return what the contract says instead of throwing', () => {
    expect(core.projectLinear([1, 1, 0])).toBeNull();
    expect(core.vanishingPoint([1, 0, 0])).toBeNull();
    expect(core.projectAiry([0, 0, 0])).toBeNull();
    expect(core.matrixToAxisAngle(R).angle).toBeCloseTo(0.3, 15);
    expect(core.rotationsFromDirectionCosines(0.9, 0.9, 0)).toEqual([]);
    // A matrix off by 1e-7 is still a rotation (tolerance 1e-6).
    const nearly: Mat3 = [
      [1 + 1e-7, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ];
    expect(core.matrixToEuler(nearly, 'XYZ', 'extrinsic').solutions.length).toBeGreaterThan(0);
  });

  it('no exported function hands out NaN for finite input near its singularities', () => {
    const outputs: unknown[] = [
      core.matrixToEuler(
        core.eulerToMatrix([0.1, Math.PI / 2, 0.2], 'XYZ', 'extrinsic'),
        'XYZ',
        'extrinsic',
      ),
      core.matrixToAxisAngle(core.axisAngleToMatrix([1, 1, 0], Math.PI)),
      core.quatSlerp([1, 0, 0, 0], [-1, 0, 0, 0], 0.5),
      core.airyRadius(Math.PI - 1e-15),
      core.airyRadius(5e-324),
      core.airyInverse(1e308),
      core.projectAiry([1e-300, 0, -1]),
      core.normalize([1e-300, 0, 0]),
      core.normalize([1e300, 1e300, 1e300]),
      core.circleImage(1, 1e300, 2),
    ];
    const flat = JSON.stringify(outputs, (_k, x: unknown) =>
      typeof x === 'number' && !Number.isFinite(x) ? 'NONFINITE' : x,
    );
    expect(flat).not.toContain('NONFINITE');
  });
});

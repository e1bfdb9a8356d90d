/**
 * The math core's public entry point: the contract of docs/core-api.md, plus a few
 * documented additions. Pure functions over readonly tuples; radians throughout; no DOM, no
 * three.js, no globals.
 */
export type {
  Axis,
  AxisAngle,
  EulerFrame,
  EulerOrder,
  EulerSolutions,
  Mat3,
  ProperEulerOrder,
  Quat,
  TaitBryanOrder,
  Vec2,
  Vec3,
} from './types';
export { EULER_FRAMES, EULER_ORDERS } from './types';
export type { Degrees, Radians } from './units';
export { DEG, degrees, radians, withoutNegativeZero } from './units';

export { cross, dot, length, normalize } from './vec3';
export {
  determinant,
  IDENTITY,
  multiply,
  rotationX,
  rotationY,
  rotationZ,
  transform,
  transpose,
} from './mat3';
export {
  eulerFactors,
  eulerToMatrix,
  gimbalAxes,
  gimbalLockMeasure,
  isProperEuler,
  matrixToEuler,
  orderAxes,
  wrapAngle,
} from './euler';
export type { Box } from './scenes';
export type { Polyline, SceneCircle } from './scenes';
export { archesScene, circlePoints, figure6Boxes, tOutlinePoints, wheelScene } from './scenes';
export { rotationsFromDirectionCosines } from './directionCosines';
export { gimbalLostAxis } from './gimbal';
export { directionFromViewer, directionToViewer, toViewer } from './viewer';
export type { PictureBox, PictureProjection, Projector } from './picture';
export { clipPolylines, projectPolyline, projector } from './picture';
export type { CylindricalProjection } from './pictureMaps';
export {
  CYLINDRICAL_PROJECTIONS,
  PICTURE_PROJECTIONS,
  inverseProjection,
  isCylindrical,
  pictureHalfWidth,
  projectionLimit,
} from './pictureMaps';
export type { ConicImage, ConicKind } from './conic';
export { axleAngle, conicImage, ellipseOfConic } from './conic';
export { axisAngleToMatrix, composeAxisAngle, matrixToAxisAngle } from './axisAngle';
export {
  quatConjugate,
  quatFromAxisAngle,
  quatFromEuler,
  quatFromMatrix,
  quatInverse,
  quatMultiply,
  quatNorm,
  quatNormalize,
  quatRotate,
  quatRotateAll,
  quatSlerp,
  quatToAxisAngle,
  quatToMatrix,
} from './quat';
export type { CircleImage, EllipticalCone } from './perspective';
export {
  circleImage,
  coneHalfAngle,
  ellipticalCone,
  lookUp,
  projectLinear,
  vanishingPoint,
} from './perspective';
export type { RadialDistortionFit } from './lens';
export {
  FILM_35MM_DIAGONAL,
  distortPoint,
  fitLine,
  fitRadialDistortion,
  fovFrom35mm,
  undistortPoint,
  undistortRadius,
} from './lens';
export type { AzimuthalProjection } from './azimuthalMaps';
export {
  AZIMUTHAL_PROJECTIONS,
  azimuthalScaleErrors,
  projectionMisrepresentation,
  projectionRadius,
} from './azimuthalMaps';
export type { AiryErrors, AiryMisrepresentationOptions } from './airy';
export {
  airyErrors,
  airyInverse,
  airyMisrepresentation,
  airyRadius,
  airyRadiusDerivative,
  balanceCoefficient,
  projectAiry,
} from './airy';
export { rotationMatrixError } from './validate';
export {
  GIMBAL_LOCK_THRESHOLD,
  PERTURBATION_AT_ZERO_TOLERANCE,
  ROTATION_MATRIX_TOLERANCE,
} from './tolerance';
export type { Complex, Complex2x2, Permutation, Q8ArticleName, Q8Element } from './q8';
export {
  PERMUTATION_A,
  PERMUTATION_B,
  Q8_ELEMENTS,
  complexMatrixMultiply,
  composePermutations,
  cycleNotation,
  q8ArticleName,
  q8FromQuat,
  q8Inverse,
  q8Matrix,
  q8Multiply,
  q8Order,
  q8Parse,
  q8Permutation,
  q8Quat,
  q8Rotation,
  quatToComplexMatrix,
} from './q8';
export type { RecoveredViewer } from './viewerRecovery';
export {
  PARALLEL_CONDITION,
  directionToRolledViewer,
  vanishingPointOfLines,
  viewerFromVanishingPoints,
} from './viewerRecovery';
export type { ConicCoefficients } from './circleEstimate';
export { conicThroughPoints, distanceFromCircleImage } from './circleEstimate';
export {
  conicKindOf,
  conicMatrix,
  crossRatio,
  homogeneous,
  incidence,
  join,
  meet,
  polar,
} from './projective';
export type { BrianchonResult, DesarguesResult, PascalResult } from './projectiveTheorems';
export { brianchonPoint, desargues, pascalLine } from './projectiveTheorems';
export { fromRiemannSphere, toRiemannSphere } from './riemannSphere';

/**
 * Every numerical tolerance of the core, named, in one place.
 */

/**
 * How far a matrix may be from a rotation and still be taken as one: every entry of
 * MᵀM − I and det M − 1 at most this in size (the contract's "rotation matrix").
 */
export const ROTATION_MATRIX_TOLERANCE = 1e-6;

/**
 * Gimbal lock is flagged when |cos β| (Tait–Bryan) or |sin β| (proper Euler) of the middle
 * angle β, as computed from the matrix, is below this.
 */
export const GIMBAL_LOCK_THRESHOLD = 1e-7;

/**
 * Airy's perturbation h(θ) must vanish at θ = 0 within this, or ∫ Q sin θ dθ diverges
 * (Q has (h/sin θ)² in it).
 */
export const PERTURBATION_AT_ZERO_TOLERANCE = 1e-9;

/** Relative accuracy asked of the adaptive quadrature behind `airyMisrepresentation`. */
export const QUADRATURE_RELATIVE_TOLERANCE = 1e-11;

/** Below this angle (radians) slerp falls back to normalised linear interpolation. */
export const SLERP_SMALL_ANGLE = 1e-9;

// The solver's constants, in one place: the shaders receive them as pipeline constants (the
// `override` declarations of shaders/torus-quartic.wgsl and torus-search.wgsl) and the CPU twin
// of the solver (tests/oracles) reads them from here.

/** Pipeline constants of the solver's WGSL, by their names there. */
export const SOLVER_CONSTANTS = {
  /** Newton steps allowed in each piece of the full search. */
  ROOT_ITERATIONS: 24,
  /** A Newton step below STEP_TOLERANCE·rho + STEP_FLOOR is converged: 1e-4 of the tube radius... */
  STEP_TOLERANCE: 1e-4,
  /** ...or a few float32 ulps of R = 1. */
  STEP_FLOOR: 5e-7,
  /**
   * Fat tubes only: also below AXIS_TOLERANCE·s, s the distance from the axis, where the normal
   * turns by (move)/s for a move across the surface.
   */
  AXIS_TOLERANCE: 1e-3,
  /** Out of steps while marching into a near-tangent lobe: a hit only within this fraction of r. */
  GRAZING_HIT: 1e-3,
} as const;

/**
 * Steps of the straight-line march through the first convex piece, and from the end of the
 * concave piece; shaders/torus-march.wgsl writes them out (a test counts them).
 */
export const MARCH_STEPS = 4;
export const MARCH_STEPS_AFTER = 3;

/**
 * Below this r/R the searches evaluate F in its factored form from the point; above it, as the
 * depressed quartic in t, whose float32 rounding (about 1e-6) stays far below the smallest value
 * F takes on a ray that misses the tube by 0.1 % of r (about 8e-3·(r/R)²).
 */
export const FACTORED_FIELD_BELOW = 0.05;

/**
 * From this r/R on (the fattest ring tori, the horn torus and the spindles, whose tube reaches or
 * nearly reaches the axis) the searches evaluate F and F' as the product of its two circle factors
 * from the point (near the axis both are small, and the depressed quartic's rounding of about 1e-6
 * blurs them) and converge relative to the distance from the axis too (AXIS_TOLERANCE); see
 * shaders/torus-quartic.wgsl. Below it the ring tori keep the quartic's code and cost.
 */
export const FAT_TUBE_FROM = 0.9;

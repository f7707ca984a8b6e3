// CPU twin of shaders/torus-search.wgsl, the full first-root search, in double precision or in
// float32 emulation: the quartic's pieces searched left to right by monotone Newton steps
// (monotone-newton.ts), with the constants the shader gets (src/scene/solver-constants.ts).

import { FACTORED_FIELD_BELOW, SOLVER_CONSTANTS } from '../../src/scene/solver-constants';
import { FLOAT32, type Arithmetic } from './arithmetic';
import { firstRoot, type PieceFunction, type SearchLimits } from './monotone-newton';
import { quarticSlope, torusQuartic, torusSample, type TorusHit, type TraceRay } from './torus-quartic';

export interface SearchHit extends TorusHit {
  /** Newton steps taken over all pieces. */
  readonly iterations: number;
}

/** Whether the shader evaluates F in factored form for this r/R. */
export const factoredFor = (rho: number): boolean => rho < FACTORED_FIELD_BELOW;

/** Twin of searchTorus: the smallest t > ray.tMin on the torus. */
export function searchTorus(
  ray: TraceRay,
  rho: number,
  A: Arithmetic = FLOAT32,
  factored = factoredFor(rho),
  maxSteps: number = SOLVER_CONSTANTS.ROOT_ITERATIONS,
): SearchHit {
  const q = torusQuartic(ray, rho, A);
  if (!q.bounded) return { found: false, t: 0, iterations: 0 };
  const c = q.coefficients;
  const fn: PieceFunction = {
    sample(t) {
      const [value, safeStep] = torusSample(ray, t, rho, c, factored, A);
      return { value, safeStep };
    },
    slope: (t) => quarticSlope(t, c, A),
  };
  const tolerance = A.add(A.mul(A.round(SOLVER_CONSTANTS.STEP_TOLERANCE), rho), A.round(SOLVER_CONSTANTS.STEP_FLOOR));
  const limits: SearchLimits = {
    maxSteps,
    tolerance: () => tolerance,
    acceptUnconverged: (f) => Math.abs(f.safeStep) <= A.mul(A.round(SOLVER_CONSTANTS.GRAZING_HIT), rho),
  };
  // Where the bounds cut the ray, F ≥ 0: a negative F there is rounding next to a root.
  const start = fn.sample(q.lo);
  const fa = q.lo > ray.tMin ? { ...start, value: Math.max(start.value, 0) } : start;
  const search = firstRoot(
    fn,
    A,
    q.lo,
    fa,
    { ends: [q.cut0, q.cut1, q.hi], sigmas: [1, -1, 1], clampLastEnd: true },
    limits,
  );
  return { found: search.found, t: search.t, iterations: search.steps };
}

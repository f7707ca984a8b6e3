// CPU twin of shaders/torus-search.wgsl, the full first-root search, in double precision or in
// float32 emulation: the quartic's pieces searched left to right by monotone Newton steps
// (monotone-newton.ts), with the constants the shader gets (src/scene/solver-constants.ts).

import type { Vec3 } from '../../src/math/vec3';
import { SOLVER_CONSTANTS } from '../../src/scene/solver-constants';
import { FLOAT32, type Arithmetic } from './arithmetic';
import { firstRoot, type PieceFunction, type SearchLimits } from './monotone-newton';
import {
  fieldFor,
  stepTolerance,
  torusQuartic,
  torusSample,
  torusSlope,
  type TorusHit,
  type TraceRay,
} from './torus-quartic';

export interface SearchHit extends TorusHit {
  /** Newton steps taken over all pieces. */
  readonly iterations: number;
}

/** Twin of searchTorus: the smallest t > ray.tMin on the torus (on the half `keep` keeps, with the cut). */
export function searchTorus(
  ray: TraceRay,
  rho: number,
  A: Arithmetic = FLOAT32,
  keep: Vec3 | null = null,
  field = fieldFor(rho),
  maxSteps: number = SOLVER_CONSTANTS.ROOT_ITERATIONS,
): SearchHit {
  const q = torusQuartic(ray, rho, A, keep);
  if (!q.bounded) return { found: false, t: 0, iterations: 0 };
  const c = q.coefficients;
  const fn: PieceFunction = {
    sample(t) {
      const [value, safeStep] = torusSample(ray, t, rho, c, field, A);
      return { value, safeStep };
    },
    slope: (t) => torusSlope(ray, t, rho, c, field, A),
  };
  const limits: SearchLimits = {
    maxSteps,
    tolerance: (t) => stepTolerance(ray, t, rho, field, A),
    acceptUnconverged: (f) => Math.abs(f.safeStep) <= A.mul(A.round(SOLVER_CONSTANTS.GRAZING_HIT), rho),
  };
  // Where the bounds cut the ray, F ≥ 0: a negative F there is rounding next to a root.
  const start = fn.sample(q.lo);
  const fa = q.loOnBounds ? { ...start, value: Math.max(start.value, 0) } : start;
  const search = firstRoot(
    fn,
    A,
    q.lo,
    fa,
    { ends: [q.cut0, q.cut1, q.hi], sigmas: [1, -1, 1], clampLastEnd: q.hiOnBounds },
    limits,
  );
  return { found: search.found, t: search.t, iterations: search.steps };
}

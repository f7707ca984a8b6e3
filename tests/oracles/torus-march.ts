// CPU twin of shaders/torus-march.wgsl, the straight-line first-root march, statement for
// statement, in double precision or in float32 emulation: MARCH_STEPS Newton steps through the
// first convex piece, MARCH_STEPS_AFTER from the end of the concave piece, then a certificate
// (a converged root, a proven miss, or undecided).

import type { Vec3 } from '../../src/math/vec3';
import { MARCH_STEPS, MARCH_STEPS_AFTER } from '../../src/scene/solver-constants';
import { FLOAT32, type Arithmetic } from './arithmetic';
import {
  fieldFor,
  stepTolerance,
  torusQuartic,
  torusSample,
  torusSlope,
  type Field,
  type TorusHit,
  type TraceRay,
} from './torus-quartic';

export interface MarchHit extends TorusHit {
  /** False: the march did not finish, and the shader runs the full search for this ray. */
  readonly certain: boolean;
}

interface March {
  readonly x: number;
  readonly value: [number, number];
  readonly slope: number;
  readonly left: boolean;
}

interface Context {
  readonly ray: TraceRay;
  readonly rho: number;
  readonly c: Vec3;
  readonly field: Field;
  readonly A: Arithmetic;
}

function marchStep(m: March, end: number, forward: boolean, { ray, rho, c, field, A }: Context): March {
  const left = m.left || (forward && m.value[0] > 0 && (m.slope >= 0 || m.x >= end));
  const newton = m.slope < 0 ? A.div(-m.value[0], m.slope) : 0;
  const stride =
    field === 'factored' ? A.mul(newton >= 0 ? 1 : -1, Math.max(Math.abs(newton), Math.abs(m.value[1]))) : newton;
  const x = Math.min(A.add(m.x, stride), end);
  return { x, value: torusSample(ray, x, rho, c, field, A), slope: torusSlope(ray, x, rho, c, field, A), left };
}

/** Twin of marchEnd: the point plus the Newton step in hand, within the tolerance. */
function marchEnd(m: March, tolerance: number, A: Arithmetic): number {
  const newton = m.slope !== 0 ? A.div(-m.value[0], m.slope) : 0;
  return A.add(m.x, Math.min(Math.max(newton, -tolerance), tolerance));
}

/** Twin of marchGuess: the quadratic model at the march's point dips below zero. */
function marchGuess(m: March, c: Vec3, A: Arithmetic): boolean {
  const curvature = Math.max(A.add(A.mul(A.mul(12, m.x), m.x), A.mul(2, c[0])), 1e-30);
  return A.mul(A.mul(m.value[0], curvature), 2) <= A.mul(m.slope, m.slope);
}

const leaves = (m: March, end: number, forward: boolean) =>
  m.left || (forward && m.value[0] > 0 && (m.slope >= 0 || m.x >= end));

/** Twin of marchTorus; `keep` is the cut's normal (null: no cut). */
export function marchTorus(
  ray: TraceRay,
  rho: number,
  A: Arithmetic = FLOAT32,
  keep: Vec3 | null = null,
  field = fieldFor(rho),
): MarchHit {
  const q = torusQuartic(ray, rho, A, keep);
  const c = q.coefficients;
  const context: Context = { ray, rho, c, field, A };
  const tolerance = (m: March) => stepTolerance(ray, m.x, rho, field, A);
  const converged = (m: March) => Math.abs(m.value[0]) <= A.mul(tolerance(m), Math.abs(m.slope));

  const start = torusSample(ray, q.lo, rho, c, field, A);
  let first: March = {
    x: q.lo,
    value: [q.loOnBounds ? Math.max(start[0], 0) : start[0], start[1]],
    slope: torusSlope(ray, q.lo, rho, c, field, A),
    left: false,
  };
  for (let step = 0; step < MARCH_STEPS; step++) first = marchStep(first, q.cut0, true, context);
  const leftFirst = leaves(first, q.cut0, true);

  const atEnd = torusSample(ray, q.cut1, rho, c, field, A);
  const endValue = q.cut1 === q.hi && q.hiOnBounds ? Math.max(atEnd[0], 0) : atEnd[0];
  const concaveRoot = endValue <= 0;
  const end = concaveRoot ? q.cut1 : q.hi;
  const forward = !concaveRoot;
  let last: March = {
    x: q.cut1,
    value: [endValue, atEnd[1]],
    slope: torusSlope(ray, q.cut1, rho, c, field, A),
    left: false,
  };
  for (let step = 0; step < MARCH_STEPS_AFTER; step++) last = marchStep(last, end, forward, context);
  const leftLast = leaves(last, end, forward);

  const doneFirst = converged(first) || first.value[0] <= 0;
  const doneLast = converged(last) || (forward && last.value[0] <= 0);
  const inFirst = !leftFirst;
  const decided = inFirst ? doneFirst : leftLast || doneLast;
  const guess = inFirst ? marchGuess(first, c, A) : !forward || marchGuess(last, c, A);
  const found = q.bounded && (inFirst || !leftLast) && (decided || guess);
  const inside = start[0] < 0 && !q.loOnBounds;
  return {
    found,
    t: inFirst ? marchEnd(first, tolerance(first), A) : marchEnd(last, tolerance(last), A),
    certain: !q.bounded || (decided && !inside),
  };
}

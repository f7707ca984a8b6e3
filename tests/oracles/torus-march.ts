// CPU twin of shaders/torus-march.wgsl, the straight-line first-root march, statement for
// statement, in double precision or in float32 emulation: MARCH_STEPS Newton steps through the
// quartic's pieces, then a certificate (a converged root, a proven miss, or undecided).

import { MARCH_STEPS, SOLVER_CONSTANTS } from '../../src/scene/solver-constants';
import { FLOAT32, type Arithmetic } from './arithmetic';
import { factoredFor } from './torus-search';
import { quarticSlope, torusQuartic, torusSample, type TorusHit, type TraceRay } from './torus-quartic';
import type { Vec3 } from '../../src/math/vec3';

export interface MarchHit extends TorusHit {
  /** False: the march did not finish, and the shader runs the full search for this ray. */
  readonly certain: boolean;
}

interface March {
  readonly x: number;
  readonly value: [number, number];
  readonly slope: number;
  readonly end: number;
  readonly first: boolean;
  readonly backward: boolean;
  readonly missed: boolean;
}

function marchStep(
  m: March,
  second: March,
  ray: TraceRay,
  rho: number,
  c: Vec3,
  factored: boolean,
  A: Arithmetic,
): March {
  const leave = m.value[0] > 0 && (m.slope >= 0 || m.x >= m.end);
  const jump = leave && m.first;
  const x = jump ? second.x : m.x;
  const value = jump ? second.value : m.value;
  const slope = jump ? second.slope : m.slope;
  const end = jump ? second.end : m.end;
  const newton = slope < 0 ? A.div(-value[0], slope) : 0;
  const stride = A.mul(newton >= 0 ? 1 : -1, Math.max(Math.abs(newton), Math.abs(value[1])));
  const next = Math.min(A.add(x, stride), end);
  return {
    x: next,
    value: torusSample(ray, next, rho, c, factored, A),
    slope: quarticSlope(next, c, A),
    end,
    first: m.first && !leave,
    backward: jump ? second.backward : m.backward,
    missed: m.missed || (leave && !m.first),
  };
}

/** Twin of marchTorus. */
export function marchTorus(ray: TraceRay, rho: number, A: Arithmetic = FLOAT32, factored = factoredFor(rho)): MarchHit {
  const q = torusQuartic(ray, rho, A);
  const c = q.coefficients;
  const start = torusSample(ray, q.lo, rho, c, factored, A);
  const clamped: [number, number] = [q.lo > ray.tMin ? Math.max(start[0], 0) : start[0], start[1]];
  const end1 = torusSample(ray, q.cut1, rho, c, factored, A);
  const atEnd: [number, number] = [q.cut1 === q.hi ? Math.max(end1[0], 0) : end1[0], end1[1]];
  const concaveRoot = atEnd[0] <= 0;
  const second: March = {
    x: q.cut1,
    value: atEnd,
    slope: quarticSlope(q.cut1, c, A),
    end: concaveRoot ? q.cut1 : q.hi,
    first: false,
    backward: concaveRoot,
    missed: false,
  };
  let m: March = {
    x: q.lo,
    value: clamped,
    slope: quarticSlope(q.lo, c, A),
    end: q.cut0,
    first: true,
    backward: false,
    missed: false,
  };
  for (let step = 0; step < MARCH_STEPS; step++) m = marchStep(m, second, ray, rho, c, factored, A);

  const leave = m.value[0] > 0 && (m.slope >= 0 || m.x >= m.end);
  const missed = m.missed || (leave && !m.first);
  const tolerance = A.add(A.mul(A.round(SOLVER_CONSTANTS.STEP_TOLERANCE), rho), A.round(SOLVER_CONSTANTS.STEP_FLOOR));
  const converged = Math.abs(m.value[0]) <= A.mul(tolerance, Math.abs(m.slope)) || m.value[0] === 0;
  const reached = !m.backward && m.value[0] <= 0;
  const found = q.bounded && !missed && !leave && (converged || reached);
  const inside = start[0] < 0 && q.lo <= ray.tMin;
  const certain = !q.bounded || ((missed || found) && !inside);
  return { found, t: m.x, certain };
}

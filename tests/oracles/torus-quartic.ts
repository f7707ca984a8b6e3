// CPU twin of shaders/camera-ray.wgsl (primaryRay, rayFromPoint) and shaders/torus-quartic.wgsl,
// statement for statement, in double precision or in float32 emulation. Torus frame: R = 1,
// tube radius rho, axis +Y; along a ray re-origined at its closest approach to the centre, F is
// the depressed quartic t⁴ + A t² + B t + C, cut by its inflection points into convex, concave
// and convex pieces.

import type { Vec3 } from '../../src/math/vec3';
import { FACTORED_FIELD_BELOW, FAT_TUBE_FROM, SOLVER_CONSTANTS } from '../../src/scene/solver-constants';
import { FLOAT32, type Arithmetic } from './arithmetic';

export interface TraceRay {
  /** Closest approach to the centre (origin ⊥ dir up to rounding). */
  readonly origin: Vec3;
  /** Unit length. */
  readonly dir: Vec3;
  /** Hits need t > tMin. */
  readonly tMin: number;
}

export interface TorusHit {
  readonly found: boolean;
  readonly t: number;
}

export interface TorusQuartic {
  /** (A, B, C). */
  readonly coefficients: Vec3;
  readonly lo: number;
  readonly hi: number;
  readonly cut0: number;
  readonly cut1: number;
  readonly bounded: boolean;
  /** lo (hi) is where the bounds cut the ray, so F ≥ 0 there: not the eye, not the cut. */
  readonly loOnBounds: boolean;
  readonly hiOnBounds: boolean;
}

/** How the searches evaluate F: the depressed quartic, the thin tube's factored form, or the fat tube's circle factors. */
export type Field = 'quartic' | 'factored' | 'product';

/** The field the shader's variant uses for this r/R (src/scene/shader-variant.ts). */
export const fieldFor = (rho: number): Field =>
  rho < FACTORED_FIELD_BELOW ? 'factored' : rho >= FAT_TUBE_FROM ? 'product' : 'quartic';

export function dot3(A: Arithmetic, a: Vec3, b: Vec3): number {
  return A.add(A.add(A.mul(a[0], b[0]), A.mul(a[1], b[1])), A.mul(a[2], b[2]));
}

/** s·x + y. */
export function axpy(A: Arithmetic, s: number, x: Vec3, y: Vec3): Vec3 {
  return [A.add(A.mul(s, x[0]), y[0]), A.add(A.mul(s, x[1]), y[1]), A.add(A.mul(s, x[2]), y[2])];
}

/** Twin of primaryRay: pixel centre in framebuffer coordinates (y down); inputs as stored in the uniforms. */
export function primaryRay(
  pixel: readonly [number, number],
  viewport: readonly [number, number],
  tanHalfFov: readonly [number, number],
  right: Vec3,
  up: Vec3,
  forward: Vec3,
  centre: Vec3,
  A: Arithmetic = FLOAT32,
): TraceRay {
  const sx = A.mul(A.sub(A.div(A.mul(2, pixel[0]), viewport[0]), 1), tanHalfFov[0]);
  const sy = A.mul(A.sub(1, A.div(A.mul(2, pixel[1]), viewport[1])), tanHalfFov[1]);
  const unnormalised = axpy(A, sy, up, axpy(A, sx, right, forward));
  const stretch = A.sqrt(dot3(A, unnormalised, unnormalised));
  const dir: Vec3 = [A.div(unnormalised[0], stretch), A.div(unnormalised[1], stretch), A.div(unnormalised[2], stretch)];
  const a = A.sub(A.mul(centre[0], sx), centre[1]);
  const b = A.sub(A.mul(centre[0], sy), centre[2]);
  const planePoint: Vec3 = [
    A.add(A.mul(a, right[0]), A.mul(b, up[0])),
    A.add(A.mul(a, right[1]), A.mul(b, up[1])),
    A.add(A.mul(a, right[2]), A.mul(b, up[2])),
  ];
  const along = dot3(A, planePoint, dir);
  return { origin: axpy(A, -along, dir, planePoint), dir, tMin: A.sub(along, A.mul(centre[0], stretch)) };
}

/** Twin of rayFromPoint: the ray from `start` along unit `dir`, re-origined. */
export function rayFromPoint(start: Vec3, dir: Vec3, A: Arithmetic = FLOAT32): TraceRay {
  const along = dot3(A, start, dir);
  return { origin: axpy(A, -along, dir, start), dir, tMin: along };
}

/** F(t) = ((t² + A)·t + B)·t + C. */
export function quarticValue(t: number, c: Vec3, A: Arithmetic): number {
  return A.add(A.mul(A.add(A.mul(A.add(A.mul(t, t), c[0]), t), c[1]), t), c[2]);
}

/** F'(t) = (4t² + 2A)·t + B. */
export function quarticSlope(t: number, c: Vec3, A: Arithmetic): number {
  return A.add(A.mul(A.add(A.mul(A.mul(4, t), t), A.mul(2, c[0])), t), c[1]);
}

/** (F, h) at p: F in factored form, h = distance to the core circle minus rho. */
export function torusField(p: Vec3, rho: number, A: Arithmetic = FLOAT32): [number, number] {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const e = A.sub(s, 1);
  const coreDistance = A.sqrt(A.add(A.mul(e, e), A.mul(p[1], p[1])));
  const g = A.mul(A.sub(coreDistance, rho), A.add(coreDistance, rho));
  return [A.mul(g, A.add(g, A.mul(4, s))), A.sub(coreDistance, rho)];
}

/** Twin of circleFactors: (g_out, g_lemon) = |p|² ∓ 2s + (1 - rho)(1 + rho). */
export function circleFactors(p: Vec3, rho: number, A: Arithmetic = FLOAT32): [number, number] {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const m = A.add(dot3(A, p, p), A.mul(A.sub(1, rho), A.add(1, rho)));
  return [A.sub(m, A.mul(2, s)), A.add(m, A.mul(2, s))];
}

/** Twin of circleFactorsSlope: F' along unit dir at p from the circle factors. */
export function circleFactorsSlope(p: Vec3, dir: Vec3, rho: number, A: Arithmetic = FLOAT32): number {
  const [gOut, gLemon] = circleFactors(p, rho, A);
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const acrossDot = A.add(A.mul(p[0], dir[0]), A.mul(p[2], dir[2]));
  const across = Math.min(Math.max(A.div(acrossDot, s === 0 ? 1 : s), -1), 1);
  const along = dot3(A, p, dir);
  return A.mul(2, A.add(A.mul(A.sub(along, across), gLemon), A.mul(A.add(along, across), gOut)));
}

/** (F, safe step) at t: factored F and |h| from the point, the circle factors' product and 0, or the quartic and 0. */
export function torusSample(
  ray: TraceRay,
  t: number,
  rho: number,
  c: Vec3,
  field: Field,
  A: Arithmetic,
): [number, number] {
  if (field === 'factored') return torusField(axpy(A, t, ray.dir, ray.origin), rho, A);
  if (field === 'product') {
    const [gOut, gLemon] = circleFactors(axpy(A, t, ray.dir, ray.origin), rho, A);
    return [A.mul(gOut, gLemon), 0];
  }
  return [quarticValue(t, c, A), 0];
}

/** Twin of stepTolerance: the step below which a Newton step at t is converged. */
export function stepTolerance(ray: TraceRay, t: number, rho: number, field: Field, A: Arithmetic): number {
  const tolerance = A.add(A.mul(A.round(SOLVER_CONSTANTS.STEP_TOLERANCE), rho), A.round(SOLVER_CONSTANTS.STEP_FLOOR));
  if (field !== 'product') return tolerance;
  const p = axpy(A, t, ray.dir, ray.origin);
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  return Math.min(
    tolerance,
    A.add(A.mul(A.round(SOLVER_CONSTANTS.AXIS_TOLERANCE), s), A.round(SOLVER_CONSTANTS.STEP_FLOOR)),
  );
}

/** Twin of torusSlope: F'(t) from the circle factors for fat tubes, else the quartic's. */
export function torusSlope(ray: TraceRay, t: number, rho: number, c: Vec3, field: Field, A: Arithmetic): number {
  if (field === 'product') return circleFactorsSlope(axpy(A, t, ray.dir, ray.origin), ray.dir, rho, A);
  return quarticSlope(t, c, A);
}

/** Twin of keptSpan (shaders/torus-cut.wgsl): the span of t inside the half dot(p, keep) ≤ 0. */
export function keptSpan(origin: Vec3, dir: Vec3, keep: Vec3, A: Arithmetic = FLOAT32): [number, number] {
  const height = dot3(A, origin, keep);
  const rate = dot3(A, dir, keep);
  const far = 3.4e38;
  if (rate === 0) return height <= 0 ? [-far, far] : [1, -1];
  const crossing = A.div(-height, rate);
  return rate > 0 ? [-far, crossing] : [crossing, far];
}

const lesser = (a: number, b: number) => Math.min(a, b);
const greater = (a: number, b: number) => Math.max(a, b);

/** Twin of torusQuartic: the span inside the bounds and the quartic's pieces within it. */
export function torusQuartic(
  ray: TraceRay,
  rho: number,
  A: Arithmetic = FLOAT32,
  keep: Vec3 | null = null,
): TorusQuartic {
  const { origin, dir } = ray;
  const outer = A.add(1, rho);
  const m = dot3(A, origin, origin);
  const chordSquared = A.sub(A.mul(outer, outer), m);
  const w = A.sqrt(greater(chordSquared, 0));
  const levelTolerance = A.mul(1e-4, rho);
  const level = A.mul(Math.abs(dir[1]), w) <= levelTolerance;
  const inverse = A.div(1, level ? 1 : dir[1]);
  const enter = A.mul(A.sub(-rho, origin[1]), inverse);
  const leave = A.mul(A.sub(rho, origin[1]), inverse);
  const withinSlab = A.sub(Math.abs(origin[1]), levelTolerance) <= rho;
  const slabLo = level ? (withinSlab ? -w : w) : lesser(enter, leave);
  const slabHi = level ? (withinSlab ? w : -w) : greater(enter, leave);
  let lo = greater(greater(-w, ray.tMin), slabLo);
  let hi = lesser(w, slabHi);
  let loOnBounds = lo > ray.tMin;
  let hiOnBounds = true;
  if (keep) {
    const kept = keptSpan(origin, dir, keep, A);
    loOnBounds = loOnBounds && lo > kept[0];
    hiOnBounds = hi < kept[1];
    lo = greater(lo, kept[0]);
    hi = lesser(hi, kept[1]);
  }
  const k = A.sub(A.add(m, 1), A.mul(rho, rho));
  const alpha = A.add(A.mul(dir[0], dir[0]), A.mul(dir[2], dir[2]));
  const beta = A.add(A.mul(origin[0], dir[0]), A.mul(origin[2], dir[2]));
  const gamma = A.add(A.mul(origin[0], origin[0]), A.mul(origin[2], origin[2]));
  const c: Vec3 = [A.sub(A.mul(2, k), A.mul(4, alpha)), A.mul(-8, beta), A.sub(A.mul(k, k), A.mul(4, gamma))];
  const inflection = A.sqrt(greater(A.mul(c[0], A.round(-1 / 6)), 0));
  const curved = c[0] < 0;
  const clamp = (x: number) => lesser(greater(x, lo), hi);
  return {
    coefficients: c,
    lo,
    hi,
    cut0: curved ? clamp(-inflection) : hi,
    cut1: curved ? clamp(inflection) : hi,
    bounded: chordSquared > 0 && lo < hi,
    loOnBounds,
    hiOnBounds,
  };
}

// CPU twin of shaders/camera-ray.wgsl (primaryRay, rayFromPoint) and shaders/torus-quartic.wgsl,
// statement for statement, in double precision or in float32 emulation. Torus frame: R = 1,
// tube radius rho, axis +Y; along a ray re-origined at its closest approach to the centre, F is
// the depressed quartic t⁴ + A t² + B t + C, cut by its inflection points into convex, concave
// and convex pieces.

import type { Vec3 } from '../../src/math/vec3';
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
}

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

/** (F, safe step) at t: factored F and |h| from the point, or the quartic and 0. */
export function torusSample(
  ray: TraceRay,
  t: number,
  rho: number,
  c: Vec3,
  factored: boolean,
  A: Arithmetic,
): [number, number] {
  if (factored) return torusField(axpy(A, t, ray.dir, ray.origin), rho, A);
  return [quarticValue(t, c, A), 0];
}

const lesser = (a: number, b: number) => Math.min(a, b);
const greater = (a: number, b: number) => Math.max(a, b);

/** Twin of torusQuartic: the span inside the bounds and the quartic's pieces within it. */
export function torusQuartic(ray: TraceRay, rho: number, A: Arithmetic = FLOAT32): TorusQuartic {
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
  const lo = greater(greater(-w, ray.tMin), slabLo);
  const hi = lesser(w, slabHi);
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
  };
}

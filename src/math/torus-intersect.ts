// CPU twin of shaders/camera-ray.wgsl and shaders/torus-intersect.wgsl, in double precision or in
// float32 emulation. Torus frame: R = 1, tube radius rho, axis +Y,
//   F(p) = (|p|² + 1 - rho²)² - 4(x² + z²) = g·(g + 4s),  s = |p.xz|,  g = (s - 1)² + y² - rho².
// Rays start at their closest approach to the centre, so along a ray F is the depressed quartic
// t⁴ + A t² + B t + C; its inflection points ±sqrt(-A/6) cut the bounded ray into pieces of one
// convexity, searched left to right by monotone Newton steps (monotone-newton.ts).

import { FLOAT32, type Arithmetic } from './arithmetic';
import { firstRoot, type PieceFunction, type SearchLimits } from './monotone-newton';
import type { Vec3 } from './vec3';

/** Newton steps allowed in each piece of the search. */
export const ROOT_ITERATIONS = 24;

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
  /** Newton steps taken over all pieces. */
  readonly iterations: number;
}

const MISS: TorusHit = { found: false, t: 0, iterations: 0 };

function dot3(A: Arithmetic, a: Vec3, b: Vec3): number {
  return A.add(A.add(A.mul(a[0], b[0]), A.mul(a[1], b[1])), A.mul(a[2], b[2]));
}

function axpy(A: Arithmetic, s: number, x: Vec3, y: Vec3): Vec3 {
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

/** (F, h) at p: F in factored form, h the signed distance to the surface. */
export function torusField(p: Vec3, rho: number, A: Arithmetic = FLOAT32): [number, number] {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const e = A.sub(s, 1);
  const coreDistance = A.sqrt(A.add(A.mul(e, e), A.mul(p[1], p[1])));
  const g = A.mul(A.sub(coreDistance, rho), A.add(coreDistance, rho));
  return [A.mul(g, A.add(g, A.mul(4, s))), A.sub(coreDistance, rho)];
}

/** Twin of slabInterval: where |y0 + t·dy| ≤ rho within the chord [-w, w]. */
export function slabInterval(
  y0: number,
  dy: number,
  rho: number,
  w: number,
  A: Arithmetic = FLOAT32,
): [number, number] {
  const levelTolerance = A.mul(1e-4, rho);
  if (A.mul(Math.abs(dy), w) <= levelTolerance) {
    return A.sub(Math.abs(y0), levelTolerance) <= rho ? [-w, w] : [w, -w];
  }
  const t0 = A.div(A.sub(-rho, y0), dy);
  const t1 = A.div(A.sub(rho, y0), dy);
  return [Math.min(t0, t1), Math.max(t0, t1)];
}

/**
 * Below this r/R the search evaluates F in its factored form from the point; above it, as the
 * depressed quartic in t, whose float32 rounding (about 1e-6) stays far below the smallest value
 * F takes on a ray that misses the tube by 0.1 % of r (about 8e-3·(r/R)²).
 */
export const FACTORED_FIELD_BELOW = 0.05;

/** Smallest t > ray.tMin on the torus; twin of intersectTorus. */
export function intersectTorus(
  ray: TraceRay,
  rho: number,
  A: Arithmetic = FLOAT32,
  maxSteps = ROOT_ITERATIONS,
  factored = rho < FACTORED_FIELD_BELOW,
): TorusHit {
  const { origin, dir } = ray;
  const outer = A.add(1, rho);
  const m = dot3(A, origin, origin);
  const chordSquared = A.sub(A.mul(outer, outer), m);
  const w = A.sqrt(Math.max(chordSquared, 0));
  const slab = slabInterval(origin[1], dir[1], rho, w, A);
  const lo = Math.max(Math.max(-w, ray.tMin), slab[0]);
  const hi = Math.min(w, slab[1]);
  if (!(chordSquared > 0 && lo < hi)) return MISS;

  const k = A.sub(A.add(m, 1), A.mul(rho, rho));
  const alpha = A.add(A.mul(dir[0], dir[0]), A.mul(dir[2], dir[2]));
  const beta = A.add(A.mul(origin[0], dir[0]), A.mul(origin[2], dir[2]));
  const coefficientA = A.sub(A.mul(2, k), A.mul(4, alpha));
  const coefficientB = A.mul(-8, beta);
  const coefficientC = A.sub(A.mul(k, k), A.mul(4, A.add(A.mul(origin[0], origin[0]), A.mul(origin[2], origin[2]))));
  const inflection = A.sqrt(Math.max(A.div(-coefficientA, 6), 0));
  const cut0 = coefficientA < 0 ? Math.min(Math.max(-inflection, lo), hi) : hi;
  const cut1 = coefficientA < 0 ? Math.min(Math.max(inflection, lo), hi) : hi;

  const fn: PieceFunction = {
    sample(t) {
      if (!factored) {
        const t2 = A.mul(t, t);
        return {
          value: A.add(A.add(A.mul(A.add(t2, coefficientA), t2), A.mul(coefficientB, t)), coefficientC),
          safeStep: 0,
        };
      }
      const [value, safeStep] = torusField(axpy(A, t, dir, origin), rho, A);
      return { value, safeStep };
    },
    slope: (t) => A.add(A.mul(A.add(A.mul(A.mul(4, t), t), A.mul(2, coefficientA)), t), coefficientB),
  };
  const limits: SearchLimits = {
    maxSteps,
    tolerance: () => A.add(A.mul(1e-4, rho), 5e-7),
    acceptUnconverged: (f) => Math.abs(f.safeStep) <= A.mul(1e-3, rho),
  };
  // Where the bounds cut the ray, F ≥ 0: a negative F there is rounding next to a root.
  const start = fn.sample(lo);
  const fa = lo > ray.tMin ? { ...start, value: Math.max(start.value, 0) } : start;
  const search = firstRoot(fn, A, lo, fa, { ends: [cut0, cut1, hi], sigmas: [1, -1, 1], clampLastEnd: true }, limits);
  return { found: search.found, t: search.t, iterations: search.steps };
}

/** Outward unit normal at p (twin of torusNormal). */
export function torusNormal(p: Vec3, A: Arithmetic = FLOAT32): Vec3 {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const radial = A.div(A.sub(s, 1), s);
  const n: Vec3 = [A.mul(p[0], radial), p[1], A.mul(p[2], radial)];
  const length = A.sqrt(dot3(A, n, n));
  return [A.div(n[0], length), A.div(n[1], length), A.div(n[2], length)];
}

/** Hit point of a found hit. */
export function hitPoint(ray: TraceRay, t: number, A: Arithmetic = FLOAT32): Vec3 {
  return axpy(A, t, ray.dir, ray.origin);
}

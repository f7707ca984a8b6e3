// Root search on one piece [a, b] of a function whose second derivative keeps one sign sigma
// there. Newton's method started from the end where F·F'' > 0 moves monotonically towards the
// nearest root and never past it (Fourier's condition), so no bracketing fallback is needed.
// A caller may also supply a "safe step": a distance that cannot cross a root (for the torus,
// the signed distance to the surface); each step is the longer of the two.
// CPU twin of rootInPiece in shaders/torus-intersect.wgsl.

import type { Arithmetic } from './arithmetic';

export interface PieceFunction {
  /** F(t) and a step length that cannot cross a root of F (0 if none is known). */
  sample(t: number): { value: number; safeStep: number };
  /** F'(t). */
  slope(t: number): number;
}

export interface RootSearch {
  readonly found: boolean;
  readonly t: number;
  readonly iterations: number;
}

export interface SearchLimits {
  readonly maxIterations: number;
  /** Steps at or below this are converged. */
  tolerance(t: number): number;
  /** When iterations run out approaching a near-tangent lobe: accept the point as a root? */
  acceptUnconverged(sample: { value: number; safeStep: number }): boolean;
}

type Sample = { value: number; safeStep: number };

/**
 * Newton from a, moving right; sign(F(a)) == sigma. Finds the first root before F turns back. An
 * iterate can pass b only if there is no root before b, or, by rounding, when the root is b itself.
 */
export function rootFromStart(
  fn: PieceFunction,
  A: Arithmetic,
  a: number,
  b: number,
  fa: Sample,
  fb: Sample,
  sigma: number,
  limits: SearchLimits,
): RootSearch {
  let x = a;
  let f = fa;
  for (let i = 0; i < limits.maxIterations; i++) {
    const slope = fn.slope(x);
    if (slope * sigma >= 0) return { found: false, t: x, iterations: i };
    const step = Math.max(A.div(-f.value, slope), Math.abs(f.safeStep));
    x = A.add(x, step);
    if (x >= b) return { found: fb.value * sigma <= 0, t: b, iterations: i + 1 };
    f = fn.sample(x);
    if (step <= limits.tolerance(x) || f.value * sigma <= 0) return { found: true, t: x, iterations: i + 1 };
  }
  return { found: limits.acceptUnconverged(f), t: x, iterations: limits.maxIterations };
}

/** Newton from b, moving left; the piece holds exactly one root (sign(F(a)) = -sigma = -sign(F(b))). */
export function rootFromEnd(fn: PieceFunction, A: Arithmetic, a: number, b: number, fb: Sample, sigma: number, limits: SearchLimits): RootSearch {
  let x = b;
  let f = fb;
  for (let i = 0; i < limits.maxIterations; i++) {
    const slope = fn.slope(x);
    const newton = f.value * slope > 0 ? A.div(f.value, slope) : 0;
    const step = Math.max(newton, Math.abs(f.safeStep));
    x = Math.max(A.sub(x, step), a);
    f = fn.sample(x);
    if (step <= limits.tolerance(x) || f.value * sigma <= 0 || x <= a) return { found: true, t: x, iterations: i + 1 };
  }
  return { found: true, t: x, iterations: limits.maxIterations };
}

/** First root in [a, b] given the end samples, as the shader searches a piece. */
export function firstRootInPiece(
  fn: PieceFunction,
  A: Arithmetic,
  a: number,
  b: number,
  fa: Sample,
  fb: Sample,
  sigma: number,
  limits: SearchLimits,
): RootSearch {
  if (fa.value === 0) return { found: true, t: a, iterations: 0 };
  if (fa.value * sigma > 0) return rootFromStart(fn, A, a, b, fa, fb, sigma, limits);
  if (fb.value * sigma < 0) return { found: false, t: b, iterations: 0 };
  return rootFromEnd(fn, A, a, b, fb, sigma, limits);
}

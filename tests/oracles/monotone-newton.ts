// First root of F on a run of pieces [a, e0], [e0, e1], …, each with one sign sigma of F''. In a
// piece, Newton's method started from the end where F·F'' > 0 moves monotonically towards the
// root and never past it (Fourier's condition), so no bracketing fallback is needed; pieces are
// searched left to right. Every step is at least the caller's "safe step", a distance that cannot
// cross a root (for the torus, the signed distance to the surface).
// CPU twin of the search in shaders/torus-intersect.wgsl, statement for statement.

import type { Arithmetic } from './arithmetic';

export interface Sample {
  readonly value: number;
  readonly safeStep: number;
}

export interface PieceFunction {
  /** F(t) and a step length that cannot cross a root of F (0 if none is known). */
  sample(t: number): Sample;
  /** F'(t). */
  slope(t: number): number;
}

export interface RootSearch {
  readonly found: boolean;
  readonly t: number;
  /** Newton steps taken over all pieces. */
  readonly steps: number;
}

export interface SearchLimits {
  /** Newton steps allowed in each piece. */
  readonly maxSteps: number;
  /** Steps at or below this, at point t, are converged. */
  tolerance(t: number): number;
  /** Out of steps while marching forward into a near-tangent lobe: is this a root? */
  acceptUnconverged(sample: Sample): boolean;
}

export interface PieceRun {
  /** Right ends of the pieces, ascending; the last is the end of the search. */
  readonly ends: readonly number[];
  /** Sign of F'' in each piece. */
  readonly sigmas: readonly number[];
  /** F ≥ 0 holds at the last end by construction: a negative value there is rounding. */
  readonly clampLastEnd: boolean;
}

/** Searches from `a` (where F = fa) through the pieces of `run`. */
export function firstRoot(
  fn: PieceFunction,
  A: Arithmetic,
  a0: number,
  fa0: Sample,
  run: PieceRun,
  limits: SearchLimits,
): RootSearch {
  const hi = run.ends[run.ends.length - 1] ?? a0;
  let a = a0;
  let fa = fa0;
  let steps = 0;
  for (let piece = 0; piece < run.ends.length; piece++) {
    const b = run.ends[piece] ?? hi;
    if (!(b > a)) continue;
    const rawEnd = fn.sample(b);
    const fb = b === hi && run.clampLastEnd ? { ...rawEnd, value: Math.max(rawEnd.value, 0) } : rawEnd;
    const sigma = run.sigmas[piece] ?? 1;
    if (fa.value === 0) return { found: true, t: a, steps };
    // March from a while F heads towards zero there; else from b if F crosses zero here at all.
    const dir = fa.value * sigma > 0 ? 1 : fb.value * sigma >= 0 ? -1 : 0;
    let x = dir > 0 ? a : b;
    let f = dir > 0 ? fa : fb;
    for (let i = 0; i < limits.maxSteps && dir !== 0; i++) {
      const slope = fn.slope(x);
      if (dir > 0 && slope * sigma >= 0) break;
      const newton = -dir * f.value * slope > 0 ? A.div(-dir * f.value, slope) : 0;
      const step = Math.max(newton, Math.abs(f.safeStep));
      x = A.add(x, dir * step);
      steps++;
      if (dir > 0 && x >= b) {
        if (fb.value * sigma <= 0) return { found: true, t: b, steps };
        break;
      }
      if (dir < 0) x = Math.max(x, a);
      f = fn.sample(x);
      if (step <= limits.tolerance(x) || f.value * sigma <= 0 || (dir < 0 && x <= a))
        return { found: true, t: x, steps };
      // Out of steps: marching back ends at the root; marching forward into a near-tangent lobe
      // is a hit only if the caller accepts it, and otherwise the search goes on to the next piece.
      if (i === limits.maxSteps - 1 && (dir < 0 || limits.acceptUnconverged(f))) return { found: true, t: x, steps };
    }
    a = b;
    fa = fb;
  }
  return { found: false, t: a, steps };
}

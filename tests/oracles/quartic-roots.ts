// Real roots of a monic quartic x⁴ + a3x³ + a2x² + a1x + a0 with the shader's root-finding core:
// the inflection points (roots of F'' = 12x² + 6a3x + 2a2) cut the line into pieces of one
// convexity, and monotone Newton (monotone-newton.ts) finds up to two roots in each. Used to test
// that core on the hard quartics of the literature, in double and in float32 emulation.

import type { Arithmetic } from './arithmetic';
import { firstRoot, type PieceFunction, type SearchLimits } from './monotone-newton';

export type MonicQuartic = readonly [number, number, number, number];

/** Fujiwara's bound: every root satisfies |x| ≤ 2·max(|a3|, |a2|^½, |a1|^⅓, |a0/2|^¼). */
export function rootBound(q: MonicQuartic): number {
  const [a3, a2, a1, a0] = q;
  return (
    2 * Math.max(Math.abs(a3), Math.sqrt(Math.abs(a2)), Math.cbrt(Math.abs(a1)), Math.sqrt(Math.sqrt(Math.abs(a0 / 2))))
  );
}

/** Real roots of x² + bx + c, smaller first, in the cancellation-free form. */
export function quadraticRoots(b: number, c: number, A: Arithmetic): number[] {
  const disc = A.sub(A.mul(b, b), A.mul(4, c));
  if (disc < 0) return [];
  const q = A.mul(-0.5, A.add(b, Math.sign(b || 1) * A.sqrt(disc)));
  if (q === 0) return [0, 0];
  const roots = [q, A.div(c, q)];
  return roots.sort((x, y) => x - y);
}

/**
 * Real roots, in ascending order of the pieces searched. Beyond |x| = 1 the polynomial is
 * evaluated as p(x)/x⁴ in powers of w = 1/x (its derivative likewise as p'(x)/x⁴): the same
 * signs and the same Newton steps, with nothing that can overflow.
 */
export function quarticRoots(q: MonicQuartic, A: Arithmetic, maxIterations = 5000): number[] {
  const [a3, a2, a1, a0] = q.map(A.round) as unknown as MonicQuartic;
  const fn: PieceFunction = {
    sample(x) {
      if (Math.abs(x) <= 1) {
        return { value: A.add(A.mul(A.add(A.mul(A.add(A.mul(A.add(x, a3), x), a2), x), a1), x), a0), safeStep: 0 };
      }
      const w = A.div(1, x);
      return {
        value: A.add(A.mul(A.add(A.mul(A.add(A.mul(A.add(A.mul(a0, w), a1), w), a2), w), a3), w), 1),
        safeStep: 0,
      };
    },
    slope(x) {
      if (Math.abs(x) <= 1) return A.add(A.mul(A.add(A.mul(A.add(A.mul(4, x), A.mul(3, a3)), x), A.mul(2, a2)), x), a1);
      const w = A.div(1, x);
      return A.mul(A.add(A.mul(A.add(A.mul(A.add(A.mul(a1, w), A.mul(2, a2)), w), A.mul(3, a3)), w), 4), w);
    },
  };
  const epsilon = A.bits === 32 ? 2 ** -23 : 2 ** -52;
  const bound = A.round(rootBound(q) * 1.0625);
  if (!Number.isFinite(bound)) return [];
  const limits: SearchLimits = {
    maxSteps: maxIterations,
    // Converged at a few ulps of the root (or of the smallest normal number, near zero).
    tolerance: (t) => 4 * epsilon * Math.abs(t) + (A.bits === 32 ? 1e-37 : 1e-300),
    acceptUnconverged: () => true,
  };
  // F'' = 12x² + 6a3x + 2a2 = 0  ⇔  x² + (a3/2)x + a2/6 = 0
  const inflections = quadraticRoots(A.div(a3, 2), A.div(a2, 6), A).filter((x) => x > -bound && x < bound);
  const cuts = [-bound, ...inflections, bound];
  const roots: number[] = [];
  for (let k = 0; k + 1 < cuts.length; k++) {
    const a = cuts[k] ?? 0;
    const b = cuts[k + 1] ?? 0;
    if (!(b > a)) continue;
    const mid = A.mul(0.5, A.add(a, b));
    const sigma = A.add(A.mul(A.add(A.mul(12, mid), A.mul(6, a3)), mid), A.mul(2, a2)) >= 0 ? 1 : -1;
    const run = { ends: [b], sigmas: [sigma], clampLastEnd: false };
    // The first root of the piece, then (if F comes back to the sigma side) the last one.
    const first = firstRoot(fn, A, a, fn.sample(a), run, limits);
    if (!first.found) continue;
    roots.push(first.t);
    if (first.t < b && fn.sample(b).value * sigma > 0) {
      const second = firstRoot(fn, A, first.t, { value: -sigma, safeStep: 0 }, run, limits);
      if (second.found && second.t > first.t) roots.push(second.t);
    }
  }
  return roots;
}

// The shader's root-finding core (inflection pieces + monotone Newton) on the hard quartics of
// ./hard-quartics (background in docs/accuracy.md), in double precision and, where the
// coefficients fit, in float32 emulation. Score: for every exact real root, the relative error
// of the nearest computed root. Clustered and multiple roots (2, 14, 15, 17, 20, 21) and complex
// pairs closer to the real axis than float32 resolves (12, 16) are limits of the input's
// conditioning in float32: there the test asks for no NaN and no crash, and states what comes out.

import { describe, expect, it } from 'vitest';
import { FLOAT32, FLOAT64, type Arithmetic } from '../../oracles/arithmetic';
import { quarticRoots } from '../../oracles/quartic-roots';
import { HARD_QUARTICS, type HardQuartic } from './hard-quartics';

const FLOAT32_MAX = 3.4028234663852886e38;

/** Per case: the bound on the score in double and in float32 (null: does not fit float32). */
const BOUNDS: Record<number, { double: number; single: number | null; conditioned?: true }> = {
  1: { double: 1e-15, single: 2e-7 },
  2: { double: 5e-6, single: 5e-2, conditioned: true },
  3: { double: 1e-15, single: null },
  4: { double: 1e-15, single: 2e-7 },
  5: { double: 1e-15, single: 2e-7 },
  6: { double: 1e-15, single: 2e-7 },
  7: { double: 1e-15, single: 5e-7 },
  8: { double: 1e-15, single: 2e-7 },
  9: { double: 0, single: 0 },
  10: { double: 0, single: 0 },
  11: { double: 0, single: 0 },
  12: { double: 0, single: 0, conditioned: true },
  13: { double: 0, single: 0 },
  14: { double: 1e-15, single: 1e-2, conditioned: true },
  15: { double: 1e-2, single: 1e-2, conditioned: true },
  16: { double: 0, single: 0, conditioned: true },
  17: { double: 1e-6, single: Number.POSITIVE_INFINITY, conditioned: true },
  18: { double: 0, single: 0 },
  19: { double: 2e-8, single: null },
  20: { double: 2e-8, single: 1e-3, conditioned: true },
  21: { double: 2e-8, single: 1e-3, conditioned: true },
  22: { double: 1e-15, single: null },
  23: { double: 1e-15, single: 5e-7 },
  24: { double: 1e-15, single: null },
  25: { double: 1e-15, single: 2e-7 },
  26: { double: 1e-15, single: 2e-7 },
};

function fitsFloat32(q: HardQuartic): boolean {
  return q.coefficients.every((c) => Math.abs(c) < FLOAT32_MAX) && q.realRoots.every((r) => Math.abs(r) < FLOAT32_MAX);
}

function score(q: HardQuartic, roots: number[]): number {
  const errors = q.realRoots.map((x) => Math.min(...roots.map((y) => Math.abs(y - x) / Math.abs(x))));
  return Math.max(0, ...errors);
}

function run(q: HardQuartic, A: Arithmetic) {
  const roots = quarticRoots(q.coefficients, A);
  return { roots, score: score(q, roots) };
}

describe('quarticRoots on the hard quartics', () => {
  it('covers all 26 cases', () => {
    expect(HARD_QUARTICS.map((q) => q.id)).toEqual(Array.from({ length: 26 }, (_, i) => i + 1));
  });

  for (const q of HARD_QUARTICS) {
    const bound = BOUNDS[q.id];
    if (!bound) throw new Error(`no bound for case ${q.id}`);
    it(`case ${q.id}: double precision within ${bound.double}`, () => {
      const { roots, score: s } = run(q, FLOAT64);
      expect(roots.every(Number.isFinite)).toBe(true);
      expect(s).toBeLessThanOrEqual(bound.double);
      if (!bound.conditioned) expect(roots).toHaveLength(q.realRoots.length);
    });
    if (bound.single === null) {
      it(`case ${q.id}: does not fit float32`, () => expect(fitsFloat32(q)).toBe(false));
      continue;
    }
    const single = bound.single;
    it(`case ${q.id}: float32 emulation within ${single}${bound.conditioned ? ' (conditioning-limited)' : ''}`, () => {
      expect(fitsFloat32(q)).toBe(true);
      const { roots, score: s } = run(q, FLOAT32);
      expect(roots.every(Number.isFinite), `roots ${roots.join(', ')}`).toBe(true);
      expect(s).toBeLessThanOrEqual(single);
      if (!bound.conditioned) expect(roots).toHaveLength(q.realRoots.length);
    });
  }
});

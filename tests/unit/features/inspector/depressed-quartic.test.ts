// The double-precision roots of t⁴ + At² + Bt + C: against quartics built from known roots
// (depressed: the roots sum to 0), tangent (double) roots, and no real roots at all.

import { describe, expect, it } from 'vitest';
import {
  depressedCubicRoots,
  quarticAt,
  quarticRealRoots,
  type QuarticCoefficients,
} from '../../../../src/features/inspector/depressed-quartic';
import { seededRandom, uniform } from '../../../support/random';

/** (t - r1)(t - r2)(t - r3)(t - r4) with r1 + r2 + r3 + r4 = 0, as (A, B, C). */
function fromRoots(r: readonly [number, number, number, number]): QuarticCoefficients {
  const [a, b, c, d] = r;
  const e2 = a * b + a * c + a * d + b * c + b * d + c * d;
  const e3 = a * b * c + a * b * d + a * c * d + b * c * d;
  return [e2, -e3, a * b * c * d];
}

describe('depressedCubicRoots', () => {
  it('finds one root or three, as the discriminant says', () => {
    expect(depressedCubicRoots(3, -4)).toHaveLength(1);
    const three = depressedCubicRoots(-7, 6); // (x - 1)(x - 2)(x + 3)
    expect(three.map((x) => Number(x.toFixed(12)))).toEqual([-3, 1, 2]);
  });
});

describe('quarticRealRoots', () => {
  it('recovers four separated real roots to 1e-12 over seeded random quartics', () => {
    const random = seededRandom(11);
    for (let k = 0; k < 500; k++) {
      const a = uniform(random, -3, 3);
      const b = uniform(random, -3, 3);
      const c = uniform(random, -3, 3);
      const roots = [a, b, c, -(a + b + c)].sort((x, y) => x - y);
      if (roots.some((r, i) => i > 0 && r - (roots[i - 1] ?? 0) < 1e-3)) continue;
      const found = quarticRealRoots(fromRoots(roots as [number, number, number, number]));
      expect(found.length, `seed 11, case ${k}`).toBe(4);
      found.forEach((t, i) =>
        expect(Math.abs(t - (roots[i] ?? 0)), `case ${k} root ${i}`).toBeLessThan(1e-12 * (1 + Math.abs(t))),
      );
    }
  });

  it('finds two roots where a complex pair replaces the others, and none for a quartic above zero', () => {
    // (t² - 1)(t² + 1) = t⁴ - 1
    expect(quarticRealRoots([0, 0, -1]).map((t) => Number(t.toFixed(12)))).toEqual([-1, 1]);
    expect(quarticRealRoots([2, 0, 1])).toEqual([]); // (t² + 1)²
    expect(quarticRealRoots([1, 0.5, 3])).toEqual([]);
  });

  it('counts a tangent (double) root once', () => {
    const c = fromRoots([-2, 1, 0.5, 0.5]);
    const found = quarticRealRoots(c);
    expect(found).toHaveLength(3);
    expect(Math.abs((found[2] ?? 0) - 1)).toBeLessThan(1e-9);
    expect(Math.abs((found[1] ?? 0) - 0.5)).toBeLessThan(1e-7);
    for (const t of found) expect(Math.abs(quarticAt(t, c))).toBeLessThan(1e-12);
  });
});

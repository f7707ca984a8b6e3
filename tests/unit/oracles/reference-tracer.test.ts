// The float64 reference tracer against the float64 roots of the ray's quartic, from near to 10⁵
// radii, including rays that enter the tube where it touches its bounding sphere (the outer
// equator), where a trace started from a rounded sphere entry would begin inside the tube.

import { describe, expect, it } from 'vitest';
import { quarticRealRoots } from '../../../src/features/inspector/depressed-quartic';
import { dot, normalize, scale, sub, type Vec3 } from '../../../src/math/vec3';
import { sphereTrace } from '../../oracles/reference-tracer';
import { seededRandom, uniform } from '../../support/random';

/** The first root ahead of the eye of the ray's quartic (R = 1), re-origined at its closest approach. */
function firstRoot(o: Vec3, d: Vec3, rho: number): number | null {
  const along = dot(o, d);
  const p = sub(o, scale(d, along));
  const k = dot(p, p) + 1 - rho * rho;
  const roots = quarticRealRoots([
    2 * k - 4 * (d[0] * d[0] + d[2] * d[2]),
    -8 * (p[0] * d[0] + p[2] * d[2]),
    k * k - 4 * (p[0] * p[0] + p[2] * p[2]),
  ]).filter((t) => t > along);
  return roots.length > 0 ? (roots[0] ?? 0) - along : null;
}

describe('sphereTrace', () => {
  for (const distance of [3, 2000, 1e4, 1e5]) {
    it(`finds the quartic's first root for rays aimed at the outer equator from ${distance} radii`, () => {
      const random = seededRandom(distance);
      const rho = 0.4;
      for (let n = 0; n < 200; n++) {
        // A point just inside or outside the outer equator, seen from a random eye.
        const phi = uniform(random, 0, 2 * Math.PI);
        const y = uniform(random, -0.01, 0.01);
        const target: Vec3 = [Math.cos(phi) * (1 + rho - 1e-5), y, Math.sin(phi) * (1 + rho - 1e-5)];
        const elevation = uniform(random, -1.2, 1.2);
        const azimuth = uniform(random, 0, 2 * Math.PI);
        const eye = scale(
          [Math.cos(elevation) * Math.cos(azimuth), Math.sin(elevation), Math.cos(elevation) * Math.sin(azimuth)],
          distance,
        );
        const d = normalize(sub(target, eye));
        const expected = firstRoot(eye, d, rho);
        const traced = sphereTrace(eye, d, rho);
        expect(traced.t === null, `ray ${n}`).toBe(expected === null);
        if (expected !== null) expect(Math.abs((traced.t ?? 0) - expected), `ray ${n}`).toBeLessThan(1e-6);
      }
    });
  }
});

// Azimuth and elevation as the contract reads `light` (cos el · sin az, sin el, cos el · cos az):
// named directions, and unit length for seeded random angles.

import { describe, expect, it } from 'vitest';
import { fromAzimuthElevation, length } from '../../../src/math/vec3';
import { seededRandom, uniform } from '../../support/random';

describe('fromAzimuthElevation', () => {
  it.each([
    ['azimuth 0 looks from +Z', 0, 0, [0, 0, 1]],
    ['azimuth 90 from +X', 90, 0, [1, 0, 0]],
    ['azimuth -90 from -X', -90, 0, [-1, 0, 0]],
    ['elevation 90 from +Y', 37, 90, [0, 1, 0]],
    ['elevation -90 from -Y', 0, -90, [0, -1, 0]],
    ['azimuth 45, elevation 30', 45, 30, [Math.sqrt(3 / 8), 0.5, Math.sqrt(3 / 8)]],
  ] as const)('%s', (_name, azimuth, elevation, expected) => {
    const v = fromAzimuthElevation(azimuth, elevation);
    for (let k = 0; k < 3; k++) expect(v[k]).toBeCloseTo(expected[k] ?? 0, 12);
  });

  it('is a unit vector for 1000 random angles', () => {
    const random = seededRandom(5);
    for (let k = 0; k < 1000; k++) {
      expect(length(fromAzimuthElevation(uniform(random, -720, 720), uniform(random, -90, 90)))).toBeCloseTo(1, 14);
    }
  });
});

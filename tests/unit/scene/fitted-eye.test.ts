// The fitted view stays within the contract's coordinate range (|·| ≤ 1e6) however large the torus
// (a spindle of R = 1e4, r = 3e4 included) and wherever its target, up to the last ulp.

import { describe, expect, it } from 'vitest';
import { fittedEye } from '../../../src/scene/camera';
import { DEFAULT_VIEW_DIRECTION } from '../../../src/scene/state';
import { logUniform, seededRandom, uniform } from '../../support/random';

describe('fittedEye', () => {
  it('never leaves |·| ≤ 1e6, also where the fit is stopped at the edge', () => {
    const random = seededRandom(31);
    for (let k = 0; k < 5000; k++) {
      const R = logUniform(random, 1e-4, 1e4);
      const outer = R * (1 + logUniform(random, 1e-4, 3));
      const edge = random() < 0.5;
      const target = [0, 1, 2].map(() => (edge ? uniform(random, -1, 1) * 1e6 : uniform(random, -1e3, 1e3))) as [
        number,
        number,
        number,
      ];
      const eye = fittedEye(target, DEFAULT_VIEW_DIRECTION, outer, logUniform(random, 0.01, 170), 1.3);
      for (const c of eye) expect(Math.abs(c), `seed 31 case ${k}`).toBeLessThanOrEqual(1e6);
    }
  });
});

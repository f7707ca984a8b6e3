// The cut's plane: it contains the torus's axis and faces the eye, so the kept half is the far one;
// an eye on the axis uses the camera's up vector instead, as the contract says.

import { describe, expect, it } from 'vitest';
import { cutNormal } from '../../../src/scene/cut-plane';
import { dot } from '../../../src/math/vec3';

describe('cutNormal', () => {
  it('is the eye direction projected into the equator plane, so the eye is on the removed side', () => {
    const n = cutNormal([3, 5, 4], [0, 1, 0]);
    expect(n[0]).toBeCloseTo(0.6, 12);
    expect(n[1]).toBe(0);
    expect(n[2]).toBeCloseTo(0.8, 12);
    expect(dot([3, 5, 4], n)).toBeGreaterThan(0);
  });

  it('uses the camera up, projected, for an eye on the axis (within 1e-6 of its distance)', () => {
    expect(cutNormal([0, 5, 0], [0, 0, -1])).toEqual([0, 0, -1]);
    const [x, y, z] = cutNormal([4e-6, 5, 0], [0.6, 0, 0.8]);
    expect([x, y, z].map((c) => Number(c.toFixed(12)))).toEqual([0.6, 0, 0.8]);
    expect(cutNormal([0, 0, 0], [0, 0.6, 0.8])).toEqual([0, 0, 1]);
  });

  it('falls back to +X when the up vector is vertical too', () => {
    expect(cutNormal([0, 5, 0], [0, 1, 0])).toEqual([1, 0, 0]);
  });
});

// Folding the animated pose into the state (what pausing does).

import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE, foldPose, poseAt, wrapDegrees } from '../../../src/scene/state';

describe('foldPose', () => {
  it('keeps the state as it is at time 0', () => {
    expect(foldPose(DEFAULT_STATE, 0)).toBe(DEFAULT_STATE);
  });

  it('makes the pose after t seconds the new time-0 pose, angles in (-180, 180]', () => {
    const state = { ...DEFAULT_STATE, spin: 170, spinSpeed: 30, tiltSpeed: -10, lightSpeed: 5 };
    const folded = foldPose(state, 2);
    expect(folded.spin).toBeCloseTo(-130, 12);
    expect(folded.tilt).toBeCloseTo(DEFAULT_STATE.tilt - 20, 12);
    expect(folded.light[0]).toBeCloseTo(DEFAULT_STATE.light[0] + 10, 12);
    expect(poseAt(folded, 0)).toEqual({ tilt: folded.tilt, spin: folded.spin, light: folded.light });
  });

  it('wraps any angle into (-180, 180] without changing its direction', () => {
    for (const a of [-1e6, -540, -180, -179.5, 0, 180, 180.5, 359, 720.25, 1e7 + 0.5]) {
      const w = wrapDegrees(a);
      expect(w).toBeGreaterThan(-180);
      expect(w).toBeLessThanOrEqual(180);
      expect(Math.cos((w * Math.PI) / 180)).toBeCloseTo(Math.cos((a * Math.PI) / 180), 6);
    }
  });
});

// Folding the animated pose into the state (what pausing does), and the checks of what the app
// can show of a state.

import { describe, expect, it } from 'vitest';
import { usableState } from '../../../src/app/usable-state';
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

describe('usableState', () => {
  const can = { hasPattern: (name: string) => ['checkered', 'waves'].includes(name), maxCanvasSide: 2048 };

  it('keeps a state the app can show', () => {
    const state = { ...DEFAULT_STATE, pattern: 'waves', size: { width: 2048, height: 10 } };
    expect(usableState(state, DEFAULT_STATE, can)).toEqual({ state, warnings: [] });
  });

  it('replaces an unknown pattern and an oversized canvas by what the app had, saying why', () => {
    const base = { ...DEFAULT_STATE, pattern: 'waves', size: { width: 100, height: 100 } };
    const next = usableState({ ...base, pattern: 'image-9', size: { width: 4096, height: 4096 } }, base, can);
    expect(next.state.pattern).toBe('waves');
    expect(next.state.size).toEqual({ width: 100, height: 100 });
    expect(next.warnings.map((w) => w.message)).toEqual([
      'Ignored pattern="image-9": it is an image someone added on their own device, and links carry only the built-in patterns; using the waves pattern.',
      'Ignored size="4096x4096": it is larger than this device\'s limit of 2048; using 100x100.',
    ]);
  });

  it('names the pattern it falls back to, not the one it could not use', () => {
    const { state, warnings } = usableState(
      { ...DEFAULT_STATE, pattern: 'plaid' },
      { ...DEFAULT_STATE, pattern: 'plaid' },
      can,
    );
    expect(state.pattern).toBe('checkered');
    expect(warnings[0]?.message).toBe(
      'Ignored pattern="plaid": it is no pattern this page has; using the checkered pattern.',
    );
  });
});

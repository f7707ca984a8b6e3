// The field of view and pose sliders: a typed field of view is kept as typed and a track value is
// shortened; a fitted camera stays fitted; the pose at time 0 is the state's pose run back by the
// speeds to time 0, and setting it keeps the time.

import { describe, expect, it } from 'vitest';
import { angleAtZero, FOV_SETTING, poseSettings } from '../../../../src/features/study-controls/study-settings';
import { fittedDistance } from '../../../../src/scene/camera';
import { DEFAULT_STATE } from '../../../../src/scene/state';

const context = (state = DEFAULT_STATE) => ({ state, eye: [0, 0, 5] as const, aspect: 1.5 });

describe('FOV_SETTING', () => {
  it('keeps a typed value and shortens a track position', () => {
    expect(FOV_SETTING.write(0.0834, context())).toEqual({ fov: '0.0834' });
    expect(FOV_SETTING.write(44.87123456789, context())).toEqual({ fov: '44.9' });
  });

  it('refits an eye at the fitted distance, and leaves a placed one', () => {
    const d = fittedDistance(1.4, 45, 1.5);
    const fitted = { ...DEFAULT_STATE, eye: [0, 0, d] as const };
    const params = FOV_SETTING.write(20, context(fitted));
    expect(params.fov).toBe('20');
    const eye = params.eye!.split(',').map(Number);
    expect(eye[2]).toBeCloseTo(fittedDistance(1.4, 20, 1.5), 9);
    expect(FOV_SETTING.write(20, context({ ...DEFAULT_STATE, eye: [0, 2, 9] }))).toEqual({ fov: '20' });
  });
});

describe('the pose at time 0', () => {
  it('runs the state’s pose back by the speeds to time 0', () => {
    const state = { ...DEFAULT_STATE, spin: 140, spinSpeed: 24, tilt: 10, tiltSpeed: -2 };
    expect(angleAtZero(state, 'spin', 5)).toBe(20);
    expect(angleAtZero(state, 'tilt', 5)).toBe(20);
    expect(angleAtZero(state, 'spin', 0)).toBe(140);
  });

  it('writes the pose at the pose time, so that the time keeps its place', () => {
    const [tilt, spin] = poseSettings(() => 5);
    const state = { ...DEFAULT_STATE, spinSpeed: 24, tiltSpeed: 0 };
    expect(spin!.write(50, context(state))).toEqual({ spin: '170' });
    expect(tilt!.write(30, context(state))).toEqual({ tilt: '30' });
    expect(spin!.read({ ...state, spin: 170 })).toBe(50);
  });
});

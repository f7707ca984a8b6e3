// The toolbar's logic: which pattern N moves to, and when Reset view has nothing to do.

import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE, type SceneState } from '../../../src/scene/state';
import { isDefaultView, nextPattern, type ControlledApp } from '../../../src/ui/controls';

/** An app with these patterns showing `pattern`; only what nextPattern reads works. */
function appShowing(pattern: string, names: readonly string[]): ControlledApp {
  const state: SceneState = { ...DEFAULT_STATE, pattern };
  return {
    getState: () => state,
    set: () => Promise.resolve(),
    resetView: () => Promise.resolve(),
    on: () => () => undefined,
    patterns: { list: () => names.map((name) => ({ name, label: name, load: () => Promise.reject(new Error()) })) },
  };
}

describe('nextPattern', () => {
  it('moves to the next pattern of the menu and wraps round', () => {
    const names = ['checkered', 'geometric', 'waves', 'image-1'];
    expect(nextPattern(appShowing('checkered', names))).toBe('geometric');
    expect(nextPattern(appShowing('image-1', names))).toBe('checkered');
  });

  it('starts from the first pattern when the one shown is not in the menu', () => {
    expect(nextPattern(appShowing('plaid', ['checkered', 'waves']))).toBe('checkered');
  });
});

describe('isDefaultView', () => {
  it('is true for the default camera only', () => {
    expect(isDefaultView(DEFAULT_STATE)).toBe(true);
    expect(isDefaultView({ ...DEFAULT_STATE, eye: [0, 0, 5] })).toBe(false);
    expect(isDefaultView({ ...DEFAULT_STATE, target: [0.1, 0, 0] })).toBe(false);
    expect(isDefaultView({ ...DEFAULT_STATE, fov: DEFAULT_STATE.fov + 1 })).toBe(false);
    expect(isDefaultView({ ...DEFAULT_STATE, spin: 90, pattern: 'waves' })).toBe(true);
  });
});

// The camera presets and the field of view's refit: each preset's eye on its world axis at the
// fitted distance (top from +Y with a defined basis), which preset a camera is at, and a new field
// of view moving a fitted eye to its new fitted distance while a placed eye stays.

import { describe, expect, it } from 'vitest';
import { cameraBasis, fittedDistance } from '../../../src/scene/camera';
import { atFittedDistance, CAMERA_PRESETS, eyeForFov, presetAt, presetView } from '../../../src/scene/fitted-views';
import { DEFAULT_STATE } from '../../../src/scene/state';

const ASPECT = 4 / 3;
const preset = (id: string) => CAMERA_PRESETS.find((p) => p.id === id)!;

describe('camera presets', () => {
  const d = fittedDistance(1.4, 45, ASPECT);

  it.each([
    ['front', [0, 0, d]],
    ['side', [d, 0, 0]],
    ['top', [0, d, 0]],
  ] as const)('puts %s’s eye on its axis at the fitted distance', (id, eye) => {
    const view = presetView(preset(id), { ...DEFAULT_STATE, target: [3, 0, 0] }, ASPECT);
    expect(view.target).toEqual([0, 0, 0]);
    view.eye!.forEach((c, k) => expect(c).toBeCloseTo(eye[k]!, 12));
  });

  it('gives the default view no explicit eye', () => {
    expect(presetView(preset('default'), DEFAULT_STATE, ASPECT)).toEqual({ eye: null, target: [0, 0, 0] });
  });

  it('looks down from the top with +X to the right and −Z up the screen', () => {
    const basis = cameraBasis(presetView(preset('top'), DEFAULT_STATE, ASPECT).eye!, [0, 0, 0]);
    expect(basis.right).toEqual([1, 0, 0]);
    basis.up.forEach((c, k) => expect(c).toBeCloseTo([0, 0, -1][k]!, 12));
  });

  it('knows which preset the camera is at', () => {
    expect(presetAt(DEFAULT_STATE, ASPECT)?.id).toBe('default');
    const side = { ...DEFAULT_STATE, eye: presetView(preset('side'), DEFAULT_STATE, ASPECT).eye };
    expect(presetAt(side, ASPECT)?.id).toBe('side');
    expect(presetAt({ ...side, target: [0, 1, 0] }, ASPECT)).toBeNull();
    expect(presetAt({ ...DEFAULT_STATE, eye: [0, 2, 9] }, ASPECT)).toBeNull();
  });
});

describe('eyeForFov', () => {
  it('leaves the default view to refit by itself', () => {
    expect(eyeForFov(DEFAULT_STATE, 20, ASPECT)).toBeNull();
  });

  it('moves an eye at the fitted distance to the new one, keeping its direction', () => {
    const state = { ...DEFAULT_STATE, eye: presetView(preset('front'), DEFAULT_STATE, ASPECT).eye };
    expect(atFittedDistance(state, state.eye!, ASPECT)).toBe(true);
    const eye = eyeForFov(state, 10, ASPECT)!;
    expect([eye[0], eye[1]]).toEqual([0, 0]);
    expect(eye[2]).toBeCloseTo(fittedDistance(1.4, 10, ASPECT), 9);
    expect(atFittedDistance({ ...state, eye, fov: 10 }, eye, ASPECT)).toBe(true);
  });

  it('leaves an eye placed elsewhere', () => {
    const state = { ...DEFAULT_STATE, eye: [0, 2, 9] as const };
    expect(eyeForFov(state, 20, ASPECT)).toBe(state.eye);
  });
});

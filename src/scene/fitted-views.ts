// Views at the fitted distance: the camera presets in the world's frame (the default view; front,
// from +Z; side, from +X; top, from +Y, where the contract's basis puts +X to the right and −Z up
// on screen) and what a new field of view does to a fitted camera: the default view refits by
// itself, and an eye at the fitted distance (a preset's) moves along its line of sight to the new
// fitted distance. An eye placed anywhere else stays where it is, as an explicit eye always does.

import { length, sub, type Vec3 } from '../math/vec3';
import { fittedDistance, fittedEye } from './camera';
import { DEFAULT_STATE, type SceneState } from './state';

export interface CameraPreset {
  readonly id: 'default' | 'front' | 'side' | 'top';
  readonly label: string;
  /** From where the target is seen; null: the default fitted view (no explicit eye). */
  readonly from: Vec3 | null;
}

export const CAMERA_PRESETS: readonly CameraPreset[] = [
  { id: 'default', label: 'Default', from: null },
  { id: 'front', label: 'Front (+Z)', from: [0, 0, 1] },
  { id: 'side', label: 'Side (+X)', from: [1, 0, 0] },
  { id: 'top', label: 'Top (+Y)', from: [0, 1, 0] },
];

/** A camera this close to the fitted distance (relative) counts as fitted: rounding of a URL's digits. */
const FITTED_TOLERANCE = 1e-9;

const outer = (state: SceneState) => state.majorRadius + state.minorRadius;

/** The eye and target of `preset`, looking at the torus's centre at the fitted distance. */
export function presetView(
  preset: CameraPreset,
  state: SceneState,
  aspect: number,
): { eye: Vec3 | null; target: Vec3 } {
  const target = DEFAULT_STATE.target;
  if (!preset.from) return { eye: null, target };
  return { eye: fittedEye(target, preset.from, outer(state), state.fov, aspect), target };
}

/** The preset the camera is at now, if any. */
export function presetAt(state: SceneState, aspect: number): CameraPreset | null {
  const centred = state.target.every((c, k) => c === DEFAULT_STATE.target[k]);
  if (!centred) return null;
  return (
    CAMERA_PRESETS.find((preset) => {
      const { eye } = presetView(preset, state, aspect);
      if (eye === null || state.eye === null) return eye === state.eye;
      return length(sub(eye, state.eye)) <= FITTED_TOLERANCE * length(eye) + 1e-12;
    }) ?? null
  );
}

/** Whether an explicit eye sits at the fitted distance from the target for the state's field of view. */
export function atFittedDistance(state: SceneState, eye: Vec3, aspect: number): boolean {
  const fitted = fittedDistance(outer(state), state.fov, aspect);
  return Math.abs(length(sub(eye, state.target)) - fitted) <= FITTED_TOLERANCE * fitted;
}

/**
 * The eye for field of view `fov`: unchanged (null stays null: the default view refits), or for an
 * eye at the fitted distance, the same direction at the new fitted distance.
 */
export function eyeForFov(state: SceneState, fov: number, aspect: number): Vec3 | null {
  const eye = state.eye;
  if (eye === null || !atFittedDistance(state, eye, aspect)) return eye;
  return fittedEye(state.target, sub(eye, state.target), outer(state), fov, aspect);
}

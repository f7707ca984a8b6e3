// The sliders a maths tool adds to the panel: the field of view (degrees, logarithmic over the
// contract's whole range, the fitted view kept: see scene/fitted-views.ts), and the pose at time 0,
// the tilt and spin the animation starts from. The state's pose holds at the app's pose time, so
// the pose at time 0 is that pose run back by the speeds (a new speed keeps the picture of the
// moment, and the pose at time 0 follows from it).

import { eyeForFov } from '../../scene/fitted-views';
import { wrapDegrees, type SceneState } from '../../scene/state';
import type { RangeSetting } from '../../ui/settings-spec';
import { fieldText } from './slider-rule';

/** The contract's range of the vertical field of view, in degrees. */
export const FOV_RANGE = [0.01, 170] as const;

/** Three significant digits: the slider's positions, in short URL values. */
const shortFov = (fov: number) => Number(fov.toPrecision(3));

export const FOV_SETTING: RangeSetting = {
  kind: 'range',
  id: 'fov',
  label: 'Field of view',
  min: FOV_RANGE[0],
  max: FOV_RANGE[1],
  log: true,
  middle: 45,
  unit: '°',
  digits: 1,
  format: fieldText,
  read: (s) => s.fov,
  write: (v, { state, aspect }): Record<string, string> => {
    // A typed value (six digits at most) is kept as typed; a track position is shortened.
    const fov = v === Number(v.toPrecision(6)) ? v : Math.min(FOV_RANGE[1], Math.max(FOV_RANGE[0], shortFov(v)));
    const eye = eyeForFov(state, fov, aspect);
    return eye && eye !== state.eye ? { fov: String(fov), eye: eye.join(',') } : { fov: String(fov) };
  },
};

/** The animated time at which the state's pose holds. */
export type PoseTime = () => number;

/** The tilt or spin at time 0, from the state's pose at the pose time. */
export function angleAtZero(state: SceneState, angle: 'tilt' | 'spin', poseTime: number): number {
  const speed = angle === 'tilt' ? state.tiltSpeed : state.spinSpeed;
  return wrapDegrees(state[angle] - speed * poseTime);
}

const poseSetting = (angle: 'tilt' | 'spin', label: string, poseTime: PoseTime): RangeSetting => ({
  kind: 'range',
  id: `${angle}-at-zero`,
  label,
  min: -180,
  max: 180,
  step: 1,
  unit: '°',
  digits: 1,
  format: fieldText,
  read: (s) => angleAtZero(s, angle, poseTime()),
  write: (v, { state }) => {
    const speed = angle === 'tilt' ? state.tiltSpeed : state.spinSpeed;
    return { [angle]: String(wrapDegrees(v + speed * poseTime())) };
  },
});

/** The pose sliders, for an app whose state's pose holds at `poseTime()`. */
export function poseSettings(poseTime: PoseTime): readonly RangeSetting[] {
  return [poseSetting('tilt', 'Tilt at 0 s', poseTime), poseSetting('spin', 'Spin at 0 s', poseTime)];
}

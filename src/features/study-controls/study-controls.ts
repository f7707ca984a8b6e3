// Binds the controls a maths tool has, once the first frame is drawn: a typed number field beside
// every slider of the panel, the field of view and the camera presets in the Camera group, the
// time scrubber and the pose at time 0 in the Motion group, and the Fullscreen button.

import { SPEED_LIMIT, type SceneState } from '../../scene/state';
import { SETTING_GROUPS } from '../../ui/setting-groups';
import { control, type Reflect, type SettingsApp } from '../../ui/settings-panel';
import type { RangeSetting } from '../../ui/settings-spec';
import { bindCameraPresets, type PresetApp } from './camera-presets';
import { bindFullscreen } from './fullscreen';
import { fieldText } from './slider-rule';
import { FOV_SETTING, poseSettings } from './study-settings';
import { timeScrubber, type ScrubbedApp } from './time-scrubber';
import { typedValueField } from './typed-slider';

export interface StudyApp extends SettingsApp, ScrubbedApp, PresetApp {
  poseTime(): number;
}

export interface StudyElements {
  readonly fullscreen: HTMLButtonElement;
  /** What goes fullscreen: the whole page, panel included. */
  readonly fullscreenRoot: HTMLElement;
  /** The Camera group's row for the preset buttons; the field of view goes before it. */
  readonly presets: HTMLElement;
  /** The panel's Motion group. */
  readonly motion: HTMLElement;
}

/** Typed values may go as far as the URL takes them where the track stops short. */
const speedRange = [-SPEED_LIMIT, SPEED_LIMIT] as const;
const TYPED_RANGES: Record<string, readonly [number, number]> = {
  'major-radius': [1e-4, 1e4],
  'spin-speed': speedRange,
  'tilt-speed': speedRange,
  'light-speed': speedRange,
};

/** The typed field of `setting`'s slider, and what makes it follow the state. */
function typedSetting(setting: RangeSetting, app: SettingsApp, report: (error: unknown) => void): Reflect | null {
  const slider = document.getElementById(`setting-${setting.id}`);
  if (!(slider instanceof HTMLInputElement)) return null;
  const scale = { ...setting, typed: TYPED_RANGES[setting.id] };
  const [min, max] = scale.typed ?? [setting.min, setting.max];
  const start = Math.min(max, Math.max(min, setting.read(app.getState())));
  const field = typedValueField(slider, scale, start, (value) => {
    const context = { state: app.getState(), eye: app.currentEye(), aspect: app.scene.aspect };
    app.set(setting.write(value, context)).catch(report);
  });
  return (state) => field.follow(fieldText(setting.read(state)));
}

export function bindStudyControls(app: StudyApp, elements: StudyElements, report: (error: unknown) => void): void {
  const reflections: Reflect[] = [];
  const add = (setting: RangeSetting, place: (row: HTMLElement) => void) => {
    const [row, reflect] = control(setting, app, report);
    place(row);
    reflections.push(reflect);
  };
  add(FOV_SETTING, (row) => elements.presets.before(row));
  elements.motion.append(timeScrubber(app, report));
  const pose = poseSettings(() => app.poseTime());
  for (const setting of pose) add(setting, (row) => elements.motion.append(row));
  bindCameraPresets(elements.presets, app, report);
  const ranges = [...SETTING_GROUPS.flatMap((group) => group.settings), FOV_SETTING, ...pose];
  for (const setting of ranges) {
    if (setting.kind !== 'range') continue;
    // A field that cannot be built leaves its slider as it was, and the others go on.
    try {
      const reflect = typedSetting(setting, app, report);
      if (reflect) reflections.push(reflect);
    } catch (error) {
      report(error);
    }
  }
  const reflectAll = (state: SceneState) => reflections.forEach((reflect) => reflect(state));
  app.on('state', ({ state }) => reflectAll(state));
  reflectAll(app.getState());
  bindFullscreen(elements.fullscreen, elements.fullscreenRoot, report);
}

// The settings panel's controls: what each one shows of the state and which URL parameters it
// sets. Sliders for the torus's size keep the framing (the eye moves with R + r) and keep r/R
// within what the accuracy suite verifies.

import { refitEye } from '../scene/orbit';
import { FILTERS, LIGHT_FRAMES, SHININESS_RANGE, VIEWS, wrapDegrees, type SceneState } from '../scene/state';

export type ParamValues = Record<string, string>;

interface Common {
  readonly id: string;
  readonly label: string;
}

export interface RangeSetting extends Common {
  readonly kind: 'range';
  readonly min: number;
  readonly max: number;
  /** Logarithmic sliders move by ratios. */
  readonly log?: boolean;
  readonly step?: number;
  readonly unit?: string;
  readonly digits: number;
  read(state: SceneState): number;
  write(value: number, state: SceneState): ParamValues;
}

export interface SwitchSetting extends Common {
  readonly kind: 'switch';
  read(state: SceneState): boolean;
  write(on: boolean): ParamValues;
}

export interface ChoiceSetting extends Common {
  readonly kind: 'choice';
  readonly options: readonly { readonly value: string; readonly label: string }[];
  read(state: SceneState): string;
  write(value: string): ParamValues;
}

export type Setting = RangeSetting | SwitchSetting | ChoiceSetting;

export interface SettingGroup {
  readonly legend: string;
  readonly settings: readonly Setting[];
}

/** r/R the sliders allow: the range the accuracy suite holds to 0 wrong pixels. */
export const RATIO_RANGE = [0.002, 0.95] as const;

const DEG = '°';

/** New radii, with the eye moved so the torus stays framed (a fitted view refits by itself). */
function resize(state: SceneState, majorRadius: number, minorRadius: number): ParamValues {
  const params: ParamValues = { R: String(majorRadius), r: String(minorRadius) };
  if (state.eye) {
    const eye = refitEye(state.eye, state.target, state.majorRadius + state.minorRadius, majorRadius + minorRadius);
    params.eye = eye.join(',');
  }
  return params;
}

const speed = (id: string, label: string, key: 'spinSpeed' | 'tiltSpeed' | 'lightSpeed'): RangeSetting => ({
  kind: 'range',
  id,
  label,
  min: -180,
  max: 180,
  step: 1,
  unit: `${DEG}/s`,
  digits: 0,
  read: (s) => s[key],
  write: (v) => ({ [key]: String(v) }),
});

type Flag = 'specular' | 'shadows' | 'aa' | 'stats';
const toggle = (id: string, label: string, key: Flag): SwitchSetting => ({
  kind: 'switch',
  id,
  label,
  read: (s) => s[key],
  write: (on) => ({ [key]: on ? '1' : '0' }),
});

const choices = (list: readonly string[], labels: Record<string, string> = {}) =>
  list.map((value) => ({ value, label: labels[value] ?? value }));

export const SETTING_GROUPS: readonly SettingGroup[] = [
  {
    legend: 'Shape',
    settings: [
      {
        kind: 'range',
        id: 'major-radius',
        label: 'Size R',
        min: 0.1,
        max: 10,
        log: true,
        digits: 2,
        read: (s) => s.majorRadius,
        write: (v, s) => resize(s, v, v * (s.minorRadius / s.majorRadius)),
      },
      {
        kind: 'range',
        id: 'tube-ratio',
        label: 'Tube r/R',
        min: RATIO_RANGE[0],
        max: RATIO_RANGE[1],
        log: true,
        digits: 3,
        read: (s) => s.minorRadius / s.majorRadius,
        write: (v, s) => resize(s, s.majorRadius, v * s.majorRadius),
      },
    ],
  },
  {
    legend: 'Motion',
    settings: [
      speed('spin-speed', 'Spin', 'spinSpeed'),
      speed('tilt-speed', 'Tilt', 'tiltSpeed'),
      speed('light-speed', 'Light turn', 'lightSpeed'),
    ],
  },
  {
    legend: 'Light',
    settings: [
      {
        kind: 'range',
        id: 'light-azimuth',
        label: 'Azimuth',
        min: -180,
        max: 180,
        step: 1,
        unit: DEG,
        digits: 0,
        read: (s) => wrapDegrees(s.light[0]),
        write: (v, s) => ({ light: `${v},${s.light[1]}` }),
      },
      {
        kind: 'range',
        id: 'light-elevation',
        label: 'Elevation',
        min: -90,
        max: 90,
        step: 1,
        unit: DEG,
        digits: 0,
        read: (s) => s.light[1],
        write: (v, s) => ({ light: `${s.light[0]},${v}` }),
      },
      {
        kind: 'choice',
        id: 'light-frame',
        label: 'Light moves with',
        options: choices(LIGHT_FRAMES, { object: 'the torus', world: 'the world' }),
        read: (s) => s.lightFrame,
        write: (v) => ({ lightFrame: v }),
      },
      toggle('specular', 'Highlights', 'specular'),
      {
        kind: 'range',
        id: 'shininess',
        label: 'Shininess',
        min: SHININESS_RANGE[0],
        max: SHININESS_RANGE[1],
        log: true,
        digits: 0,
        read: (s) => s.shininess,
        write: (v) => ({ shininess: String(Math.round(v)) }),
      },
      toggle('shadows', 'Shadows', 'shadows'),
    ],
  },
  {
    legend: 'Picture',
    settings: [
      {
        kind: 'choice',
        id: 'view',
        label: 'View',
        options: choices(VIEWS),
        read: (s) => s.view,
        write: (v) => ({ view: v }),
      },
      {
        kind: 'choice',
        id: 'filter',
        label: 'Filtering',
        options: choices(FILTERS),
        read: (s) => s.filter,
        write: (v) => ({ filter: v }),
      },
      toggle('aa', 'Anti-aliasing', 'aa'),
      toggle('stats', 'Frame time', 'stats'),
    ],
  },
];

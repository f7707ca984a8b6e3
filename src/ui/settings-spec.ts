// The kinds of control the settings panel builds: a slider, a switch or a menu, each saying what it
// shows of the state, which URL parameters it sets, and, where it would change nothing visible in
// the current state, a note that says why. The controls themselves are in setting-groups.ts.

import type { Vec3 } from '../math/vec3';
import type { SceneState } from '../scene/state';
import type { SliderScale } from './slider-scale';

export type ParamValues = Record<string, string>;

/** What a control's change is made from: the state, and the camera position in use. */
export interface WriteContext {
  readonly state: SceneState;
  readonly eye: Vec3;
  /** The picture's width over its height. */
  readonly aspect: number;
}

export interface Common {
  readonly id: string;
  readonly label: string;
  /** Why changing it would show nothing in this state, or null. */
  readonly note?: (state: SceneState) => string | null;
}

export interface RangeSetting extends Common, SliderScale {
  readonly kind: 'range';
  readonly step?: number;
  readonly unit?: string;
  readonly digits: number;
  /** The value as shown, where `digits` fixed decimals would not do. */
  readonly format?: (value: number) => string;
  read(state: SceneState): number;
  write(value: number, context: WriteContext): ParamValues;
}

export interface SwitchSetting extends Common {
  readonly kind: 'switch';
  read(state: SceneState): boolean;
  write(on: boolean): ParamValues;
}

export interface ChoiceSetting extends Common {
  readonly kind: 'choice';
  readonly options: readonly { readonly value: string; readonly label: string }[];
  /** A line under the menu about the chosen option. */
  readonly describe?: (value: string) => string;
  read(state: SceneState): string;
  write(value: string): ParamValues;
}

export type Setting = RangeSetting | SwitchSetting | ChoiceSetting;

export interface SettingGroup {
  readonly legend: string;
  /** Why the whole group would show nothing in this state, or null. */
  readonly note?: (state: SceneState) => string | null;
  readonly settings: readonly Setting[];
}

// Builds the settings panel from SETTING_GROUPS: a fieldset per group, each control labelled and
// usable with the keyboard, following the app's state. Slider moves are sent at most once per
// animation frame. No GPU calls here.

import type { SceneState } from '../scene/state';
import { fillOptions } from './select-options';
import {
  SETTING_GROUPS,
  type ChoiceSetting,
  type ParamValues,
  type RangeSetting,
  type Setting,
  type SwitchSetting,
} from './settings-spec';

export interface SettingsApp {
  getState(): SceneState;
  set(params: ParamValues): Promise<void>;
  subscribe(listener: (state: SceneState) => void): void;
}

const LOG_STEPS = 1000;

function sliderPosition(setting: RangeSetting, value: number): number {
  if (!setting.log) return value;
  const clamped = Math.min(setting.max, Math.max(setting.min, value));
  return Math.round((LOG_STEPS * Math.log(clamped / setting.min)) / Math.log(setting.max / setting.min));
}

function sliderValue(setting: RangeSetting, position: number): number {
  if (!setting.log) return position;
  return setting.min * (setting.max / setting.min) ** (position / LOG_STEPS);
}

const format = (setting: RangeSetting, value: number) => `${value.toFixed(setting.digits)}${setting.unit ?? ''}`;

type Reflect = (state: SceneState) => void;

/** A row holding `input` and its label, the label first unless `labelAfter` (a switch). */
function labelledRow(setting: Setting, input: HTMLElement, labelAfter = false): HTMLElement {
  const row = document.createElement('div');
  row.className = labelAfter ? 'setting switch' : 'setting';
  input.id = `setting-${setting.id}`;
  const label = document.createElement('label');
  label.htmlFor = input.id;
  label.textContent = setting.label;
  if (labelAfter) row.append(input, label);
  else row.append(label, input);
  return row;
}

function rangeControl(setting: RangeSetting, app: SettingsApp, report: (e: unknown) => void): [HTMLElement, Reflect] {
  const input = document.createElement('input');
  input.type = 'range';
  const row = labelledRow(setting, input);
  input.min = String(setting.log ? 0 : setting.min);
  input.max = String(setting.log ? LOG_STEPS : setting.max);
  input.step = String(setting.log ? 1 : (setting.step ?? 'any'));
  const output = document.createElement('output');
  output.htmlFor.add(input.id);
  let pending: number | null = null;
  input.addEventListener('input', () => {
    const value = sliderValue(setting, Number(input.value));
    output.textContent = format(setting, value);
    if (pending !== null) return;
    pending = requestAnimationFrame(() => {
      pending = null;
      app.set(setting.write(sliderValue(setting, Number(input.value)), app.getState())).catch(report);
    });
  });
  row.append(output);
  return [
    row,
    (state) => {
      const value = setting.read(state);
      if (document.activeElement !== input) input.value = String(sliderPosition(setting, value));
      input.setAttribute('aria-valuetext', format(setting, value));
      output.textContent = format(setting, value);
    },
  ];
}

function switchControl(setting: SwitchSetting, app: SettingsApp, report: (e: unknown) => void): [HTMLElement, Reflect] {
  const input = document.createElement('input');
  input.type = 'checkbox';
  const row = labelledRow(setting, input, true);
  input.addEventListener('change', () => {
    app.set(setting.write(input.checked)).catch(report);
  });
  return [row, (state) => void (input.checked = setting.read(state))];
}

function choiceControl(setting: ChoiceSetting, app: SettingsApp, report: (e: unknown) => void): [HTMLElement, Reflect] {
  const select = document.createElement('select');
  const row = labelledRow(setting, select);
  fillOptions(select, setting.options);
  select.addEventListener('change', () => {
    app.set(setting.write(select.value)).catch(report);
  });
  return [row, (state) => void (select.value = setting.read(state))];
}

function control(setting: Setting, app: SettingsApp, report: (e: unknown) => void): [HTMLElement, Reflect] {
  switch (setting.kind) {
    case 'range':
      return rangeControl(setting, app, report);
    case 'switch':
      return switchControl(setting, app, report);
    case 'choice':
      return choiceControl(setting, app, report);
  }
}

export function buildSettingsPanel(container: HTMLElement, app: SettingsApp, report: (e: unknown) => void): void {
  const reflections: Reflect[] = [];
  for (const group of SETTING_GROUPS) {
    const fieldset = document.createElement('fieldset');
    const legend = document.createElement('legend');
    legend.textContent = group.legend;
    fieldset.append(legend);
    for (const setting of group.settings) {
      const [element, reflect] = control(setting, app, report);
      fieldset.append(element);
      reflections.push(reflect);
    }
    container.append(fieldset);
  }
  const reflectAll = (state: SceneState) => reflections.forEach((reflect) => reflect(state));
  app.subscribe(reflectAll);
  reflectAll(app.getState());
}

// Builds the settings panel from SETTING_GROUPS: a fieldset per group, each control labelled and
// usable with the keyboard, following the app's state, with a note where a control would show
// nothing in the current state. Every slider move goes to the app at once (the frame loop decides
// when to draw), so no move waits for a frame and none can be overwritten. No GPU calls here.

import type { AppEvents } from '../app/app-events';
import type { Vec3 } from '../math/vec3';
import type { SceneState } from '../scene/state';
import { fillOptions } from './select-options';
import { SETTING_GROUPS } from './setting-groups';
import type { ChoiceSetting, ParamValues, RangeSetting, Setting } from './settings-spec';
import type { SwitchSetting, WriteContext } from './settings-spec';
import { STEPS, sliderPosition, sliderValue } from './slider-scale';

export interface SettingsApp extends AppEvents {
  getState(): SceneState;
  currentEye(): Vec3;
  /** The picture's width over its height. */
  readonly scene: { readonly aspect: number };
  set(params: ParamValues): Promise<void>;
}

export type Reflect = (state: SceneState) => void;
type Report = (error: unknown) => void;

const format = (setting: RangeSetting, value: number) =>
  `${setting.format ? setting.format(value) : value.toFixed(setting.digits)}${setting.unit ?? ''}`;

/** A tick on the track at the scale's marked value. */
function markTicks(setting: RangeSetting, input: HTMLInputElement): HTMLDataListElement | null {
  if (setting.mark === undefined) return null;
  const list = document.createElement('datalist');
  list.id = `${input.id}-marks`;
  const option = document.createElement('option');
  option.value = String(sliderPosition(setting, setting.mark));
  option.label = format(setting, setting.mark);
  list.append(option);
  input.setAttribute('list', list.id);
  return list;
}

/** A row holding `input` and its label, the label first unless `labelAfter` (a switch). */
function labelledRow(setting: Setting, input: HTMLElement, options: { labelAfter?: boolean } = {}): HTMLElement {
  const { labelAfter = false } = options;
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

/** A line of small print under a control or group, described-by for `input`; hidden when empty. */
function noteLine(id: string, className: string, input?: HTMLElement): HTMLElement {
  const note = document.createElement('p');
  note.className = className;
  note.id = id;
  note.hidden = true;
  if (input) input.setAttribute('aria-describedby', [input.getAttribute('aria-describedby'), id].join(' ').trim());
  return note;
}

const showNote = (note: HTMLElement, text: string | null) => {
  note.textContent = text ?? '';
  note.hidden = !text;
};

function rangeControl(setting: RangeSetting, app: SettingsApp, report: Report): [HTMLElement, Reflect] {
  const input = document.createElement('input');
  input.type = 'range';
  const row = labelledRow(setting, input);
  input.min = String(setting.log ? 0 : setting.min);
  input.max = String(setting.log ? STEPS : setting.max);
  input.step = String(setting.log ? 1 : (setting.step ?? 'any'));
  const output = document.createElement('output');
  output.htmlFor.add(input.id);
  input.addEventListener('input', () => {
    const value = sliderValue(setting, Number(input.value));
    output.textContent = format(setting, value);
    const context: WriteContext = { state: app.getState(), eye: app.currentEye(), aspect: app.scene.aspect };
    app.set(setting.write(value, context)).catch(report);
  });
  row.append(output);
  const ticks = markTicks(setting, input);
  if (ticks) row.append(ticks);
  return [
    row,
    (state) => {
      const value = setting.read(state);
      // The thumb under the user's hand stays where they put it (a log scale rounds).
      if (document.activeElement !== input) input.value = String(sliderPosition(setting, value));
      input.setAttribute('aria-valuetext', format(setting, value));
      output.textContent = format(setting, value);
    },
  ];
}

function switchControl(setting: SwitchSetting, app: SettingsApp, report: Report): [HTMLElement, Reflect] {
  const input = document.createElement('input');
  input.type = 'checkbox';
  const row = labelledRow(setting, input, { labelAfter: true });
  input.addEventListener('change', () => {
    app.set(setting.write(input.checked)).catch(report);
  });
  return [row, (state) => void (input.checked = setting.read(state))];
}

function choiceControl(setting: ChoiceSetting, app: SettingsApp, report: Report): [HTMLElement, Reflect] {
  const select = document.createElement('select');
  const row = labelledRow(setting, select);
  fillOptions(select, setting.options);
  select.addEventListener('change', () => {
    app.set(setting.write(select.value)).catch(report);
  });
  const describe = setting.describe;
  if (!describe) return [row, (state) => void (select.value = setting.read(state))];
  const about = noteLine(`${select.id}-about`, 'setting-about', select);
  row.append(about);
  return [
    row,
    (state) => {
      select.value = setting.read(state);
      showNote(about, describe(select.value));
    },
  ];
}

/** One control's row, and what makes it follow a state (controls built later use it too). */
export function control(setting: Setting, app: SettingsApp, report: Report): [HTMLElement, Reflect] {
  const [row, reflect] =
    setting.kind === 'range'
      ? rangeControl(setting, app, report)
      : setting.kind === 'switch'
        ? switchControl(setting, app, report)
        : choiceControl(setting, app, report);
  const explain = setting.note;
  if (!explain) return [row, reflect];
  const input = row.querySelector<HTMLElement>('input, select') ?? undefined;
  const note = noteLine(`setting-${setting.id}-note`, 'setting-note', input);
  row.append(note);
  return [
    row,
    (state) => {
      reflect(state);
      showNote(note, explain(state));
    },
  ];
}

export function buildSettingsPanel(container: HTMLElement, app: SettingsApp, report: Report): void {
  const reflections: Reflect[] = [];
  for (const group of SETTING_GROUPS) {
    const fieldset = document.createElement('fieldset');
    fieldset.id = `group-${group.legend.toLowerCase()}`;
    const legend = document.createElement('legend');
    legend.textContent = group.legend;
    fieldset.append(legend);
    const explain = group.note;
    if (explain) {
      const note = noteLine(`group-${group.legend.toLowerCase()}-note`, 'group-note');
      fieldset.append(note);
      reflections.push((state) => showNote(note, explain(state)));
    }
    for (const setting of group.settings) {
      const [element, reflect] = control(setting, app, report);
      fieldset.append(element);
      reflections.push(reflect);
    }
    container.append(fieldset);
  }
  const reflectAll = (state: SceneState) => reflections.forEach((reflect) => reflect(state));
  app.on('state', ({ state }) => reflectAll(state));
  reflectAll(app.getState());
}

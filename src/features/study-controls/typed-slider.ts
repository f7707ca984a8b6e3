// A number field beside a slider, checked by the one rule for typed values (ui/typed-field.ts):
// the exact value to type on any device (on a phone, the fine adjustment a small drag cannot
// give), with Arrow Up/Down for one fine step and Shift or Page Up/Down for ten; the slider itself
// takes Shift+Arrow and Page Up/Down for ten steps. The field sits where the slider's read-out was.

import { sliderPosition, sliderValue } from '../../ui/slider-scale';
import { TypedField } from '../../ui/typed-field';
import { checkSliderText, fieldText, keySteps, nudge, type TypedScale } from './slider-rule';

/**
 * A field for `scale`'s value after `slider` (inside its row); `apply` takes a valid typed value.
 * `sliderScale` is the slider's own, where its track positions are not the value.
 */
export function typedValueField(
  slider: HTMLInputElement,
  scale: TypedScale,
  start: number,
  apply: (value: number) => void,
  sliderScale: TypedScale = scale,
): TypedField<number> {
  const row = slider.closest('.setting') ?? slider.parentElement!;
  row.classList.add('typed');
  const output = row.querySelector('output');
  if (output) output.hidden = true;
  const holder = document.createElement('span');
  holder.className = 'typed-value';
  const input = document.createElement('input');
  input.type = 'text';
  input.id = `${slider.id}-value`;
  input.inputMode = 'decimal';
  input.spellcheck = false;
  input.autocomplete = 'off';
  input.value = fieldText(start);
  input.setAttribute('aria-label', `${scale.label}, typed${scale.unit ? ` (${scale.unit})` : ''}`);
  holder.append(input);
  if (scale.unit) {
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.setAttribute('aria-hidden', 'true');
    unit.textContent = scale.unit;
    holder.append(unit);
  }
  const problem = document.createElement('p');
  problem.className = 'field-problem';
  problem.id = `${slider.id}-problem`;
  (output ?? slider).after(holder);
  row.append(problem);
  const field = new TypedField(input, problem, { check: (text) => checkSliderText(scale, text), apply });
  input.addEventListener('keydown', (event) => {
    if (event.key.startsWith('Arrow') && !event.key.endsWith('Up') && !event.key.endsWith('Down')) return;
    const steps = keySteps(event.key, event.shiftKey);
    if (steps === 0) return;
    event.preventDefault();
    field.enter(fieldText(nudge(scale, field.value, steps)));
  });
  coarseSliderKeys(slider, sliderScale);
  return field;
}

/** Shift+Arrow and Page Up/Down on the slider: ten steps at once, through its own input event. */
export function coarseSliderKeys(slider: HTMLInputElement, scale: TypedScale): void {
  slider.addEventListener('keydown', (event) => {
    const page = event.key.startsWith('Page');
    const steps = page || event.shiftKey ? keySteps(event.key, true) : 0;
    if (steps === 0) return;
    event.preventDefault();
    const value = nudge(scale, sliderValue(scale, Number(slider.value)), steps);
    slider.value = String(sliderPosition(scale, value));
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  });
}

// The typed-value rule for a slider's number field (the one rule of ui/typed-field.ts): a number in
// the slider's range, its unit optional; out of range, the nearest end is suggested. Fine steps for
// the arrow keys: one step of a linear slider, one track position of a logarithmic one, and ten of
// them with Shift or Page Up/Down. Pure: no DOM, so the unit tests hold it.

import { STEPS, sliderPosition, sliderValue, type SliderScale } from '../../ui/slider-scale';
import type { Checked } from '../../ui/typed-field';

export interface TypedScale extends SliderScale {
  readonly label: string;
  readonly step?: number;
  readonly unit?: string;
  /** What a typed value may be where it is wider than the track (the URL's range): [min, max]. */
  readonly typed?: readonly [number, number];
}

const typedRange = (scale: TypedScale) => scale.typed ?? ([scale.min, scale.max] as const);

/** A larger step, with Shift or Page Up/Down: this many fine ones. */
export const COARSE_STEPS = 10;

/** The value as the field shows it: six significant digits at most, no trailing zeros. */
export function fieldText(value: number): string {
  return String(Number(value.toPrecision(6)));
}

/** Checks a typed slider value: a finite number within [min, max], with or without the unit. */
export function checkSliderText(scale: TypedScale, text: string): Checked<number> {
  const unit = scale.unit ?? '';
  let typed = text.trim().replace(/\u2212/g, '-');
  if (unit && typed.endsWith(unit)) typed = typed.slice(0, -unit.length).trim();
  const [min, max] = typedRange(scale);
  const range = `${fieldText(min)} to ${fieldText(max)}${unit}`;
  const value = typed === '' ? Number.NaN : Number(typed);
  if (!Number.isFinite(value)) {
    return { ok: false, reason: `${scale.label} takes a number from ${range}.`, suggestion: null };
  }
  if (value < min || value > max) {
    const nearest = Math.min(max, Math.max(min, value));
    return { ok: false, reason: `${scale.label} runs from ${range}.`, suggestion: fieldText(nearest) };
  }
  return { ok: true, value, text: fieldText(value) };
}

/**
 * `value` moved by `steps` fine steps (negative: down), kept within the typed range. Off the track
 * (a typed value beyond it), a logarithmic step is the track's mean ratio per position.
 */
export function nudge(scale: TypedScale, value: number, steps: number): number {
  const [min, max] = typedRange(scale);
  const clamp = (v: number) => Math.min(max, Math.max(min, v));
  if (scale.log && (value < scale.min || value > scale.max)) {
    return clamp(value * (scale.max / scale.min) ** (steps / STEPS));
  }
  if (scale.log) {
    const position = Math.min(STEPS, Math.max(0, sliderPosition(scale, value) + steps));
    return clamp(sliderValue(scale, position));
  }
  const step = scale.step ?? (scale.max - scale.min) / STEPS;
  // Whole multiples of the step stay whole: rounding undoes the float sum's last bits.
  const moved = Math.round((value + steps * step) / step) * step;
  return clamp(Number(moved.toPrecision(12)));
}

/** The fine steps a key asks for (Shift or Page Up/Down: COARSE_STEPS), or 0 for another key. */
export function keySteps(key: string, shift: boolean): number {
  const size = shift ? COARSE_STEPS : 1;
  switch (key) {
    case 'ArrowUp':
    case 'ArrowRight':
      return size;
    case 'ArrowDown':
    case 'ArrowLeft':
      return -size;
    case 'PageUp':
      return COARSE_STEPS;
    case 'PageDown':
      return -COARSE_STEPS;
    default:
      return 0;
  }
}

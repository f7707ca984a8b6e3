// Where a value sits on a slider's track: linear, logarithmic (moves by ratios), or logarithmic on
// each side of a middle value, so that a default sits mid-track however lopsided its range is
// (r/R: 0.002 to 0.95 around 0.4). Positions run over 0..STEPS for the non-linear scales.

export const STEPS = 1000;

export interface SliderScale {
  readonly min: number;
  readonly max: number;
  /** Logarithmic: moves by ratios. */
  readonly log?: boolean;
  /** With `log`: the value at mid-track. */
  readonly middle?: number;
}

const ratio = (value: number, from: number, to: number) => Math.log(value / from) / Math.log(to / from);

/** The track position of `value`, clamped to the range. */
export function sliderPosition(scale: SliderScale, value: number): number {
  const clamped = Math.min(scale.max, Math.max(scale.min, value));
  if (!scale.log) return clamped;
  const { min, max, middle } = scale;
  if (middle === undefined) return Math.round(STEPS * ratio(clamped, min, max));
  const half = clamped <= middle ? ratio(clamped, min, middle) / 2 : 0.5 + ratio(clamped, middle, max) / 2;
  return Math.round(STEPS * half);
}

/** The value at track position `position`. */
export function sliderValue(scale: SliderScale, position: number): number {
  if (!scale.log) return position;
  const { min, max, middle } = scale;
  const at = position / STEPS;
  if (middle === undefined) return min * (max / min) ** at;
  return at <= 0.5 ? min * (middle / min) ** (2 * at) : middle * (max / middle) ** (2 * at - 1);
}

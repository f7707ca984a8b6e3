// Where a value sits on a slider's track: linear, logarithmic (moves by ratios), or logarithmic on
// each side of a middle value, so that a default sits mid-track however lopsided its range is. A
// marked value (r/R = 1, the horn torus) gets its own position, and the track runs up to it and on
// from it logarithmically in the distance to it, so control is finest next to it: the tube slider
// runs 1e-4 to 0.4 (the default), 0.4 to 1 − 1e-4, 1, then 1 + 1e-4 to 3. Positions run over
// 0..STEPS for the non-linear scales.

export const STEPS = 1000;

export interface SliderScale {
  readonly min: number;
  readonly max: number;
  /** Logarithmic: moves by ratios. */
  readonly log?: boolean;
  /** With `log`: the value at mid-track (at MARKED_SHARES[0] of it when there is a mark). */
  readonly middle?: number;
  /** With `log` and `middle`: a value between middle and max with a position of its own. */
  readonly mark?: number;
}

/** With a mark: the share of the track up to the middle, and up to the mark. */
export const MARKED_SHARES = [0.4, 0.75] as const;
/** With a mark: the nearest values either side of it are this fraction of it away. */
export const MARK_NEAREST = 1e-4;

const ratio = (value: number, from: number, to: number) => Math.log(value / from) / Math.log(to / from);

/**
 * The track fraction of `value` in [min, max] with a mark between middle and max: log in the
 * distance to the mark from middle (at MARKED_SHARES[0]) down to MARK_NEAREST·mark one position
 * before the mark, and from that distance one position after it up to max; linear closer in.
 */
function markedFraction(min: number, middle: number, mark: number, max: number, value: number): number {
  const [toMiddle, toMark] = MARKED_SHARES;
  const nearest = MARK_NEAREST * mark;
  const one = 1 / STEPS;
  if (value <= middle) return toMiddle * ratio(value, min, middle);
  const gap = Math.abs(value - mark);
  const side = value < mark ? -1 : 1;
  if (gap <= nearest) return toMark + (side * one * gap) / nearest;
  if (side < 0) return toMiddle + (toMark - one - toMiddle) * ratio(gap, mark - middle, nearest);
  return toMark + one + (1 - toMark - one) * ratio(gap, nearest, max - mark);
}

/** The value at track fraction `at` of a marked scale (inverse of markedFraction). */
function markedValue(min: number, middle: number, mark: number, max: number, at: number): number {
  const [toMiddle, toMark] = MARKED_SHARES;
  const nearest = MARK_NEAREST * mark;
  const one = 1 / STEPS;
  if (at <= toMiddle) return min * (middle / min) ** (at / toMiddle);
  if (Math.abs(at - toMark) <= one) return mark + ((at - toMark) / one) * nearest;
  if (at < toMark)
    return mark - (mark - middle) * (nearest / (mark - middle)) ** ((at - toMiddle) / (toMark - one - toMiddle));
  return mark + nearest * ((max - mark) / nearest) ** ((at - toMark - one) / (1 - toMark - one));
}

/** The track position of `value`, clamped to the range. */
export function sliderPosition(scale: SliderScale, value: number): number {
  const clamped = Math.min(scale.max, Math.max(scale.min, value));
  if (!scale.log) return clamped;
  const { min, max, middle, mark } = scale;
  if (middle === undefined) return Math.round(STEPS * ratio(clamped, min, max));
  if (mark !== undefined) return Math.round(STEPS * markedFraction(min, middle, mark, max, clamped));
  const half = clamped <= middle ? ratio(clamped, min, middle) / 2 : 0.5 + ratio(clamped, middle, max) / 2;
  return Math.round(STEPS * half);
}

/** The value at track position `position`. */
export function sliderValue(scale: SliderScale, position: number): number {
  if (!scale.log) return position;
  const { min, max, middle, mark } = scale;
  const at = position / STEPS;
  if (middle === undefined) return min * (max / min) ** at;
  if (mark !== undefined) return markedValue(min, middle, mark, max, at);
  return at <= 0.5 ? min * (middle / min) ** (2 * at) : middle * (max / middle) ** (2 * at - 1);
}

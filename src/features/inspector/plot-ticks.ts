// Tick marks for the inspector's plot: round values in 1-2-5 steps on a linear axis (zero among
// them whenever it is in range, since every tick is a whole multiple of the step), and powers of
// ten, with their signs, on the compressed axis sign(F)·log10(1 + |F|/s) of the whole ray.

export interface Tick {
  readonly value: number;
  /** How the axis writes it. */
  readonly label: string;
}

/** The 1-2-5 step nearest above (hi - lo)/target: 1, 2 or 5 times a power of ten. */
export function tickStep(lo: number, hi: number, target: number): number {
  const raw = Math.abs(hi - lo) / Math.max(1, target);
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const power = 10 ** Math.floor(Math.log10(raw));
  return ([1, 2, 5, 10].find((m) => m * power >= raw * (1 - 1e-9)) ?? 10) * power;
}

/** Decimals that write every multiple of `step` exactly (0 for steps of 1 and more). */
const decimalsOf = (step: number) => Math.max(0, -Math.floor(Math.log10(step) + 1e-9));

/** A number as an axis writes it: fixed decimals, a real minus sign, a power of ten for extremes. */
export function tickLabel(value: number, step: number): string {
  const big = Math.abs(value) >= 1e6 || (step < 1e-4 && Math.abs(value) < 1e-3 && value !== 0);
  if (value === 0 && step < 1e-4) return '0';
  if (!big) return value.toFixed(Math.min(decimalsOf(step), 12)).replace(/-/g, '−');
  const [mantissa = '0', exponent = '0'] = value.toExponential(2).split('e');
  return `${String(Number(mantissa)).replace(/-/g, '−')}×${powerOfTen(Number(exponent))}`;
}

/**
 * Round ticks within [lo, hi], about `target` of them and never fewer than 2: every whole multiple
 * of a 1-2-5 step.
 */
export function linearTicks(lo: number, hi: number, target = 4): Tick[] {
  const ticks = ticksAt(lo, hi, target);
  return ticks.length >= 2 || !(hi > lo) ? ticks : ticksAt(lo, hi, 2 * target);
}

function ticksAt(lo: number, hi: number, target: number): Tick[] {
  const step = tickStep(lo, hi, target);
  const first = Math.ceil(lo / step - 1e-9);
  const last = Math.floor(hi / step + 1e-9);
  const ticks: Tick[] = [];
  for (let k = first; k <= last && ticks.length < 50; k++) {
    // k·step, rounded to the step's decimals so that 0.1 + 0.2 style noise never shows.
    const value = Number((k * step).toFixed(Math.min(decimalsOf(step) + 2, 20)));
    ticks.push({ value: value === 0 ? 0 : value, label: tickLabel(value, step) });
  }
  return ticks;
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** 10 to the k, written with superscript digits: 10³, 10⁻². */
export function powerOfTen(k: number): string {
  const digits = String(Math.abs(k))
    .split('')
    .map((d) => SUPERSCRIPT[Number(d)] ?? d)
    .join('');
  return `10${k < 0 ? '⁻' : ''}${digits}`;
}

/**
 * Ticks of the compressed axis g = sign(F)·log10(1 + |F|/scale) for |g| ≤ top: 0, and ±10^k for
 * every `every`-th decade from the scale's own, at most `most` a side.
 */
export function decadeTicks(scale: number, top: number, most = 3): Tick[] {
  const from = Math.ceil(Math.log10(scale));
  // The largest |F| on the axis: g = top.
  const to = Math.floor(Math.log10(scale * (10 ** top - 1)));
  const count = to - from + 1;
  if (!(count > 0) || !Number.isFinite(count)) return [{ value: 0, label: '0' }];
  const every = Math.max(1, Math.ceil(count / most));
  const ticks: Tick[] = [{ value: 0, label: '0' }];
  for (let k = to; k >= from; k -= every) {
    ticks.push({ value: 10 ** k, label: powerOfTen(k) }, { value: -(10 ** k), label: `−${powerOfTen(k)}` });
  }
  return ticks.sort((a, b) => a.value - b.value);
}

/**
 * The ticks whose labels do not run into each other: each at least `gap` from every one kept
 * before it, zero kept first and then the largest values, so that the axis's reach stays written.
 */
export function spacedTicks<T extends Tick & { readonly at: number }>(ticks: readonly T[], gap: number): T[] {
  const byPriority = [...ticks].sort((a, b) =>
    a.value === 0 ? -1 : b.value === 0 ? 1 : Math.abs(b.value) - Math.abs(a.value),
  );
  const kept: T[] = [];
  for (const tick of byPriority) if (kept.every((k) => Math.abs(k.at - tick.at) >= gap)) kept.push(tick);
  return kept.sort((a, b) => a.value - b.value);
}

// The plot's ticks: round values in 1-2-5 steps over ranges of every size, zero among them
// whenever it is in range, no float noise in the labels; and the compressed axis's powers of ten.

import { describe, expect, it } from 'vitest';
import {
  decadeTicks,
  linearTicks,
  powerOfTen,
  spacedTicks,
  tickStep,
} from '../../../../src/features/inspector/plot-ticks';
import { seededRandom } from '../../../support/random';

const isOneTwoFive = (step: number) => {
  const mantissa = step / 10 ** Math.floor(Math.log10(step) + 1e-6);
  return [1, 2, 5].some((m) => Math.abs(mantissa - m) < 1e-6);
};

describe('linear ticks', () => {
  it('step by 1, 2 or 5 times a power of ten, over 500 seeded ranges (seed 11)', () => {
    const random = seededRandom(11);
    for (let k = 0; k < 500; k++) {
      const width = 10 ** (random() * 12 - 6);
      // Up to a million widths from zero: a plot window far from the eye.
      const lo = (random() - 0.5) * width * 10 ** (random() * 6);
      const hi = lo + width;
      const ticks = linearTicks(lo, hi, 4);
      const step = Number(Math.abs((ticks[1]?.value ?? 0) - (ticks[0]?.value ?? 0)).toPrecision(6));
      expect(isOneTwoFive(step), `range ${k} (seed 11): step ${step}`).toBe(true);
      expect(step).toBeLessThanOrEqual(tickStep(lo, hi, 4) * (1 + 1e-9));
      expect(ticks.length, `range ${k} (seed 11)`).toBeGreaterThanOrEqual(2);
      expect(ticks.length, `range ${k} (seed 11)`).toBeLessThanOrEqual(9);
      for (const t of ticks) {
        expect(t.value).toBeGreaterThanOrEqual(lo - step * 1e-6);
        expect(t.value).toBeLessThanOrEqual(hi + step * 1e-6);
        // A whole multiple of the step: round.
        expect(Math.abs(t.value / step - Math.round(t.value / step)), `range ${k} (seed 11)`).toBeLessThan(1e-6);
      }
    }
  });

  it('include zero whenever it is in range', () => {
    for (const [lo, hi] of [
      [-0.213, 0.287],
      [-3, 5],
      [0, 0.0071],
      [-1234.5, 17],
      [-2e-7, 3e-7],
    ] as const) {
      expect(linearTicks(lo, hi).map((t) => t.value)).toContain(0);
    }
    expect(linearTicks(24.53, 24.71).map((t) => t.value)).not.toContain(0);
  });

  it('write their values without float noise, with a real minus sign', () => {
    expect(linearTicks(24.531, 24.699).map((t) => t.label)).toEqual(['24.55', '24.60', '24.65']);
    expect(linearTicks(-0.23, 0.26, 4).map((t) => t.label)).toEqual(['−0.2', '0.0', '0.2']);
    expect(linearTicks(2503.71, 2503.89, 4).map((t) => t.label)).toEqual(['2503.75', '2503.80', '2503.85']);
    expect(linearTicks(0, 3e6, 3).map((t) => t.label)).toEqual(['0', '1×10⁶', '2×10⁶', '3×10⁶']);
  });
});

describe('the compressed axis', () => {
  it('ticks 0 and ±powers of ten, in order, within the axis', () => {
    const scale = 0.5;
    const top = Math.log10(1 + 1e7 / scale);
    const ticks = decadeTicks(scale, top, 3);
    const values = ticks.map((t) => t.value);
    expect(values).toContain(0);
    expect(values).toEqual([...values].sort((a, b) => a - b));
    for (const t of ticks) {
      if (t.value === 0) continue;
      const k = Math.log10(Math.abs(t.value));
      expect(Math.abs(k - Math.round(k))).toBeLessThan(1e-9);
      expect(Math.log10(1 + Math.abs(t.value) / scale)).toBeLessThanOrEqual(top);
    }
    expect(ticks.length).toBeLessThanOrEqual(7);
    expect(values).toContain(1e7);
  });

  it('writes powers of ten with superscripts', () => {
    expect(powerOfTen(3)).toBe('10³');
    expect(powerOfTen(-12)).toBe('10⁻¹²');
    expect(linearTicks(-2.5e-7, 2.5e-7, 2).map((t) => t.label)).toEqual(['−2×10⁻⁷', '0', '2×10⁻⁷']);
  });
});

describe('ticks kept apart', () => {
  it('keep zero and the largest values, each label clear of the others', () => {
    const at = (value: number, y: number) => ({ value, label: String(value), at: y });
    const kept = spacedTicks([at(-100, 90), at(-1, 58), at(0, 52), at(1, 46), at(100, 10)], 12);
    expect(kept.map((t) => t.value)).toEqual([-100, 0, 100]);
  });
});

// Slider scales: positions and values round-trip, the ends map to the range's ends, a middle
// value sits mid-track, and a marked value (the tube slider's horn torus, r/R = 1) has a position
// of its own with the finest steps next to it.

import { describe, expect, it } from 'vitest';
import { MARKED_SHARES, STEPS, sliderPosition, sliderValue } from '../../../src/ui/slider-scale';
import { formatRatio } from '../../../src/ui/setting-groups';

describe('slider scales', () => {
  const ratio = { min: 0.002, max: 0.95, log: true, middle: 0.4 };

  it('put a middle value mid-track and the ends at the ends', () => {
    expect(sliderPosition(ratio, 0.4)).toBe(STEPS / 2);
    expect(sliderPosition(ratio, 0.002)).toBe(0);
    expect(sliderPosition(ratio, 0.95)).toBe(STEPS);
    expect(sliderValue(ratio, STEPS / 2)).toBeCloseTo(0.4, 12);
    expect(sliderValue(ratio, 0)).toBeCloseTo(0.002, 12);
    expect(sliderValue(ratio, STEPS)).toBeCloseTo(0.95, 12);
  });

  const family = { min: 1e-4, max: 3, log: true, middle: 0.4, mark: 1 };

  it('give a marked value its own position, with steps of about 1e-4 either side of it', () => {
    const at = sliderPosition(family, 1);
    expect(at).toBe(STEPS * MARKED_SHARES[1]);
    expect(sliderValue(family, at)).toBe(1);
    expect(1 - sliderValue(family, at - 1)).toBeLessThan(1.1e-4);
    expect(sliderValue(family, at + 1) - 1).toBeLessThan(1.1e-4);
    expect(sliderPosition(family, 0.4)).toBe(STEPS * MARKED_SHARES[0]);
    expect(sliderValue(family, 0)).toBeCloseTo(1e-4, 15);
    expect(sliderValue(family, STEPS)).toBeCloseTo(3, 12);
    expect(sliderPosition(family, 0.9999)).toBe(at - 1);
    expect(sliderPosition(family, 1.0001)).toBe(at + 1);
    expect([0.0001, 0.9999, 1, 1.0001, 1.5].map(formatRatio)).toEqual([
      '0.0001',
      '0.9999',
      '1 (horn)',
      '1.0001',
      '1.500',
    ]);
  });

  it('round-trip every position, and grow with it', () => {
    for (const scale of [ratio, family, { min: 0.1, max: 10, log: true }, { min: 1, max: 1000, log: true }]) {
      let previous = 0;
      for (let position = 0; position <= STEPS; position++) {
        const value = sliderValue(scale, position);
        expect(sliderPosition(scale, value)).toBe(position);
        expect(value).toBeGreaterThan(previous);
        previous = value;
      }
    }
  });

  it('clamp values outside the range, and leave linear scales alone', () => {
    expect(sliderPosition(ratio, 5)).toBe(STEPS);
    expect(sliderPosition({ min: -180, max: 180 }, -180)).toBe(-180);
    expect(sliderValue({ min: -180, max: 180 }, 42)).toBe(42);
  });
});

// Slider scales: positions and values round-trip, the ends map to the range's ends, and a middle
// value sits mid-track (the r/R slider's default 0.4 at 50 %, not 85 %).

import { describe, expect, it } from 'vitest';
import { STEPS, sliderPosition, sliderValue } from '../../../src/ui/slider-scale';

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

  it('round-trip every position, and grow with it', () => {
    for (const scale of [ratio, { min: 0.1, max: 10, log: true }, { min: 1, max: 1000, log: true }]) {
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

// The typed-value rule of a slider's field: numbers in range (unit optional, a typographic minus
// read as one), a named reason for text and for values out of range with the nearest end offered,
// and the fine and coarse steps of the arrow keys on linear and logarithmic sliders.

import { describe, expect, it } from 'vitest';
import {
  checkSliderText,
  COARSE_STEPS,
  fieldText,
  keySteps,
  nudge,
  type TypedScale,
} from '../../../../src/features/study-controls/slider-rule';
import { sliderPosition } from '../../../../src/ui/slider-scale';

const AZIMUTH: TypedScale = { label: 'Azimuth', min: -180, max: 180, step: 1, unit: '°' };
const SIZE: TypedScale = { label: 'Size R', min: 0.1, max: 10, log: true, middle: 1, typed: [1e-4, 1e4] };

describe('checkSliderText', () => {
  it.each([
    ['45', 45, '45'],
    [' 45° ', 45, '45'],
    ['−30', -30, '-30'],
    ['12.5', 12.5, '12.5'],
    ['1e1', 10, '10'],
  ])('takes %j as %d', (text, value, shown) => {
    expect(checkSliderText(AZIMUTH, text)).toEqual({ ok: true, value, text: shown });
  });

  it.each(['', 'abc', '4 5', 'NaN', 'Infinity'])('names what %j lacks, with no suggestion', (text) => {
    const checked = checkSliderText(AZIMUTH, text);
    expect(checked).toEqual({ ok: false, reason: 'Azimuth takes a number from -180 to 180°.', suggestion: null });
  });

  it('offers the nearest end for a value out of range', () => {
    expect(checkSliderText(AZIMUTH, '400')).toEqual({
      ok: false,
      reason: 'Azimuth runs from -180 to 180°.',
      suggestion: '180',
    });
    expect(checkSliderText(AZIMUTH, '-181')).toMatchObject({ ok: false, suggestion: '-180' });
  });

  it('takes what the URL takes where that is wider than the track', () => {
    expect(checkSliderText(SIZE, '250')).toEqual({ ok: true, value: 250, text: '250' });
    expect(checkSliderText(SIZE, '2e4')).toMatchObject({ ok: false, suggestion: '10000' });
  });

  it('shows six significant digits at most', () => {
    expect(fieldText(1.0471285480508996)).toBe('1.04713');
    expect(fieldText(1e-4)).toBe('0.0001');
    expect(fieldText(-0)).toBe('0');
  });
});

describe('nudge and keySteps', () => {
  it('steps a linear slider by its step, ten with Shift or Page Up/Down, within its range', () => {
    expect(nudge(AZIMUTH, 45, keySteps('ArrowUp', false))).toBe(46);
    expect(nudge(AZIMUTH, 45, keySteps('ArrowUp', true))).toBe(55);
    expect(nudge(AZIMUTH, 45, keySteps('PageDown', false))).toBe(35);
    expect(nudge(AZIMUTH, 175, COARSE_STEPS)).toBe(180);
    // A typed value between steps lands on the next whole step.
    expect(nudge(AZIMUTH, 45.4, 1)).toBe(46);
    expect(nudge({ ...AZIMUTH, step: 0.01 }, 0.1, 2)).toBe(0.12);
    expect(keySteps('Enter', false)).toBe(0);
  });

  it('steps a logarithmic slider by one track position, and by the mean ratio off the track', () => {
    const up = nudge(SIZE, 1, 1);
    expect(sliderPosition(SIZE, up)).toBe(sliderPosition(SIZE, 1) + 1);
    expect(up).toBeGreaterThan(1);
    expect(up).toBeLessThan(1.01);
    expect(nudge(SIZE, 100, 1) / 100).toBeCloseTo(100 ** (1 / 1000), 12);
  });
});

// The sizes an off-screen picture may have, and the pixels a ray may be inspected at: whole sides
// within the device's limit, points on the picture; anything else is refused in words.

import { describe, expect, it } from 'vitest';
import { checkPictureSize } from '../../../src/app/offscreen-pictures';
import { pixelProblem } from '../../../src/features/inspector/inspection';

describe('checkPictureSize', () => {
  it('takes whole sides from 1 to the limit', () => {
    for (const [width, height] of [
      [1, 1],
      [4096, 1],
      [320, 240],
    ] as const) {
      expect(() => checkPictureSize(width, height, 4096)).not.toThrow();
    }
  });

  it('refuses a side of 0, past the limit, fractional or not a number, naming the range', () => {
    for (const [width, height] of [
      [0, 10],
      [10, 4097],
      [10.5, 10],
      [Number.NaN, 10],
    ] as const) {
      expect(() => checkPictureSize(width, height, 4096)).toThrow(RangeError);
    }
    expect(() => checkPictureSize(0, 10, 4096)).toThrow('1 to 4096 pixels a side');
  });
});

describe('pixelProblem', () => {
  it('accepts points on the picture, edges included, and fractions within a pixel', () => {
    expect(pixelProblem(0, 0, 320, 240)).toBeNull();
    expect(pixelProblem(319.5, 239, 320, 240)).toBeNull();
  });

  it('names the ranges for a point off the picture or not a number', () => {
    expect(pixelProblem(320, 0, 320, 240)).toBe(
      '(320, 0) is not a pixel of the 320×240 picture: x runs from 0 to 319, y from 0 to 239.',
    );
    expect(pixelProblem(-1, 0, 320, 240)).not.toBeNull();
    expect(pixelProblem(0, Number.NaN, 320, 240)).not.toBeNull();
  });
});

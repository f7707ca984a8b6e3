import { describe, expect, it } from 'vitest';
import { stretchPixels } from '../../../src/app/stretched-pixels';

const grey = (width: number, height: number, values: number[]) => ({
  width,
  height,
  data: Uint8Array.from(values.flatMap((v) => [v, v, v, 255])),
});

describe('a picture presented smaller, stretched back', () => {
  it('is the same object at its own size', () => {
    const picture = grey(2, 1, [0, 255]);
    expect(stretchPixels(picture, 2, 1)).toBe(picture);
  });

  it('keeps a flat picture flat at any size', () => {
    const stretched = stretchPixels(grey(3, 2, [90, 90, 90, 90, 90, 90]), 7, 5);
    expect(new Set(stretched.data)).toEqual(new Set([90, 255]));
    expect(stretched.data.length).toBe(7 * 5 * 4);
  });

  it('maps sample centres onto sample centres, bilinearly, clamped at the edges', () => {
    // Two samples at 0.5 and 1.5 become four at 0.25, 0.75, 1.25, 1.75 of the source's width.
    const stretched = stretchPixels(grey(2, 1, [0, 200]), 4, 1);
    expect([0, 1, 2, 3].map((x) => stretched.data[x * 4])).toEqual([0, 50, 150, 200]);
  });
});

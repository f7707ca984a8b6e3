// The cap on a filled canvas: scaled down uniformly to the pixel budget and the per-side limit,
// never up, never below one pixel a side.

import { describe, expect, it } from 'vitest';
import { MAX_FILL_PIXELS, capSize } from '../../../src/app/canvas-sizer';

describe('capSize', () => {
  it('keeps a size within both limits as it is', () => {
    expect(capSize({ width: 800, height: 600 }, 4096)).toEqual({ width: 800, height: 600 });
  });

  it('scales a large screen down to the pixel budget, keeping its shape', () => {
    const capped = capSize({ width: 5120, height: 2880 }, 8192);
    expect(capped.width * capped.height).toBeLessThanOrEqual(MAX_FILL_PIXELS);
    expect(capped).toEqual({ width: 2560, height: 1440 });
  });

  it('scales a long side down to the device limit', () => {
    expect(capSize({ width: 4000, height: 100 }, 2000)).toEqual({ width: 2000, height: 50 });
  });

  it('keeps at least one pixel a side', () => {
    expect(capSize({ width: 1_000_000, height: 1 }, 4096)).toEqual({ width: 4096, height: 1 });
  });
});

// GPU objects kept per pair of keys: made on the first ask, the same object ever after.

import { describe, expect, it } from 'vitest';
import { keptObject } from '../../../src/gpu/kept-objects';

describe('keptObject', () => {
  it('makes one object per pair of keys and hands the same one back', () => {
    const kept = new WeakMap<object, Map<string, { made: number }>>();
    const [a, b] = [{}, {}];
    let made = 0;
    const make = () => ({ made: ++made });
    const first = keptObject(kept, a, 'linear', make);
    expect(keptObject(kept, a, 'linear', make)).toBe(first);
    expect(keptObject(kept, a, 'nearest', make)).not.toBe(first);
    expect(keptObject(kept, b, 'linear', make)).not.toBe(first);
    expect(made).toBe(3);
  });
});

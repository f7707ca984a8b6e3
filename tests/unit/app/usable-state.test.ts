// The checks of what the app can show of a state: a pattern it has, a canvas the device can draw.

import { describe, expect, it } from 'vitest';
import { usableState } from '../../../src/app/usable-state';
import { DEFAULT_STATE } from '../../../src/scene/state';

describe('usableState', () => {
  const can = { hasPattern: (name: string) => ['checkered', 'waves'].includes(name), maxCanvasSide: 2048 };

  it('keeps a state the app can show', () => {
    const state = { ...DEFAULT_STATE, pattern: 'waves', size: { width: 2048, height: 10 } };
    expect(usableState(state, DEFAULT_STATE, can)).toEqual({ state, warnings: [] });
  });

  it('replaces an unknown pattern and an oversized canvas by what the app had, saying why', () => {
    const base = { ...DEFAULT_STATE, pattern: 'waves', size: { width: 100, height: 100 } };
    const next = usableState({ ...base, pattern: 'image-9', size: { width: 4096, height: 4096 } }, base, can);
    expect(next.state.pattern).toBe('waves');
    expect(next.state.size).toEqual({ width: 100, height: 100 });
    expect(next.warnings.map((w) => w.message)).toEqual([
      'Ignored pattern="image-9": it is an image someone added on their own device, and links carry only the built-in patterns; using the waves pattern.',
      'Ignored size="4096x4096": it is larger than this device\'s limit of 2048; using 100x100.',
    ]);
  });

  it('names the pattern it falls back to, not the one it could not use', () => {
    const { state, warnings } = usableState(
      { ...DEFAULT_STATE, pattern: 'plaid' },
      { ...DEFAULT_STATE, pattern: 'plaid' },
      can,
    );
    expect(state.pattern).toBe('checkered');
    expect(warnings[0]?.message).toBe(
      'Ignored pattern="plaid": it is no pattern this page has; using the checkered pattern.',
    );
  });
});

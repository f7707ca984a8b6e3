// The split picture's count and reason in words, and the divider's keys: what each key makes of
// the split, kept within [0, 1] and to four decimals.

import { describe, expect, it } from 'vitest';
import { countWords, reasonWords } from '../../../../src/features/compare/compare-words';
import { keyedSplit, roundSplit, splitWords } from '../../../../src/features/compare/divider';

describe('countWords', () => {
  it('says the count, the share of the picture and of the torus', () => {
    const words = countWords({ disagree: 5896, pixels: 19200, hitByEither: 12000 });
    expect(words).toBe('The solvers disagree on 5\u202f896 of 19\u202f200 pixels (31 %; 49 % of the torus).');
  });

  it('says when they agree everywhere, and keeps a tiny share readable', () => {
    expect(countWords({ disagree: 0, pixels: 44368, hitByEither: 9000 })).toBe(
      'The solvers agree on all 44\u202f368 pixels.',
    );
    expect(countWords({ disagree: 1, pixels: 44368, hitByEither: 9000 })).toMatch(/\(under 0\.1 %; under 0\.1 %/);
  });
});

describe('reasonWords', () => {
  const many = { disagree: 5000, pixels: 19200, hitByEither: 12000 };
  it('names the cancellation of the far quartic, with the distance', () => {
    expect(reasonWords(many, { distance: 2504, ratio: 0.4 })).toMatch(/2\u202f504 radii.*cancellation/);
  });

  it('names the fixed guards for a thin tube', () => {
    expect(reasonWords(many, { distance: 3, ratio: 0.01 })).toMatch(/thin/);
  });

  it('points to the far scene when both agree up close', () => {
    expect(reasonWords({ disagree: 0, pixels: 100, hitByEither: 50 }, { distance: 3, ratio: 0.4 })).toMatch(
      /eye=0,1100,2250&fov=0\.08/,
    );
  });
});

describe('the divider keys', () => {
  it('move by 1 %, 10 % with Shift or the Page keys, to the edges with Home and End', () => {
    expect(keyedSplit('ArrowRight', false, 0.5)).toBe(0.51);
    expect(keyedSplit('ArrowLeft', false, 0.5)).toBe(0.49);
    expect(keyedSplit('ArrowUp', true, 0.5)).toBe(0.6);
    expect(keyedSplit('PageDown', false, 0.5)).toBe(0.4);
    expect(keyedSplit('Home', false, 0.5)).toBe(0);
    expect(keyedSplit('End', false, 0.5)).toBe(1);
    expect(keyedSplit('Enter', false, 0.5)).toBeNull();
  });

  it('stay within [0, 1], at four decimals', () => {
    expect(keyedSplit('ArrowLeft', true, 0.05)).toBe(0);
    expect(keyedSplit('ArrowRight', false, 0.995)).toBe(1);
    expect(roundSplit(0.123456)).toBe(0.1235);
    expect(splitWords(0.25)).toMatch(/^25\.0 % of the width: classic solver to the left/);
  });
});

// The split picture's rule and parameters: compare=1 picks the solver per pixel column (classic
// where the centre lies left of split · W, whatever `solver` says), split is a fraction in [0, 1]
// (default 0.5, bad values ignored with a warning), and links carry both.

import { describe, expect, it } from 'vitest';
import { classicColumns, compareSplitUniform, solverAt } from '../../../src/scene/compare-split';
import { applyParams, formatState, parseQuery } from '../../../src/scene/params';
import { shaderVariant, variantKey } from '../../../src/scene/shader-variant';
import { DEFAULT_STATE } from '../../../src/scene/state';

const split = (text: string) => applyParams(DEFAULT_STATE, [['split', text]]);

describe('compare and split parameters', () => {
  it('default to no split picture, the divider in the middle', () => {
    expect(DEFAULT_STATE.compare).toBe(false);
    expect(DEFAULT_STATE.split).toBe(0.5);
    expect(formatState(DEFAULT_STATE)).toMatchObject({ compare: '0', split: '0.5' });
  });

  it('read compare=1 and a split in [0, 1], edges included', () => {
    const { state, warnings } = parseQuery('compare=1&split=0.25');
    expect(warnings).toEqual([]);
    expect(state).toMatchObject({ compare: true, split: 0.25 });
    expect(split('0').state.split).toBe(0);
    expect(split('1').state.split).toBe(1);
    expect(split(' 0.75 ').state.split).toBe(0.75);
  });

  it('ignore a bad value with a warning, keeping what it had', () => {
    for (const bad of ['-0.01', '1.5', 'NaN', '', 'half', '0.5,0.5']) {
      const { state, warnings } = split(bad);
      expect(state.split, bad).toBe(0.5);
      expect(
        warnings.map((w) => w.name),
        bad,
      ).toEqual(['split']);
    }
    const { state, warnings } = applyParams({ ...DEFAULT_STATE, compare: true }, [['compare', 'yes']]);
    expect(state.compare).toBe(true);
    expect(warnings[0]?.message).toMatch(/^Ignored compare="yes": it is not a finite number; using 1\.$/);
  });

  it('round-trip through a link', () => {
    const state = { ...DEFAULT_STATE, compare: true, split: 0.1234 };
    const again = parseQuery(new URLSearchParams(formatState(state)).toString());
    expect(again.warnings).toEqual([]);
    expect(again.state).toMatchObject({ compare: true, split: 0.1234 });
  });
});

describe('solverAt', () => {
  it('without compare, is the solver the state names, in every column', () => {
    for (const solver of ['robust', 'classic'] as const) {
      const state = { ...DEFAULT_STATE, solver, split: 0.5 };
      expect([0, 50, 99].map((x) => solverAt(state, x, 100))).toEqual([solver, solver, solver]);
    }
  });

  it('with compare, is classic exactly where the pixel centre lies left of split · W', () => {
    for (const solver of ['robust', 'classic'] as const) {
      const state = { ...DEFAULT_STATE, solver, compare: true, split: 0.37 };
      // 0.37 · 160 = 59.2: centres 0.5 … 58.5 are left of it, 59.5 is not.
      expect(solverAt(state, 58, 160)).toBe('classic');
      expect(solverAt(state, 59, 160)).toBe('robust');
      expect(classicColumns(0.37, 160)).toBe(59);
    }
  });

  it('counts the classic columns as solverAt does, at the edges too', () => {
    for (const width of [1, 2, 7, 160, 943]) {
      for (const s of [0, 0.001, 0.25, 0.5, 0.5 / width, 1 / width, 0.999, 1]) {
        const state = { ...DEFAULT_STATE, compare: true, split: s };
        const classic = Array.from({ length: width }, (_, x) => solverAt(state, x, width)).filter(
          (v) => v === 'classic',
        );
        expect(classic.length, `W=${width} split=${s}`).toBe(classicColumns(s, width));
      }
    }
    expect(classicColumns(0, 100)).toBe(0);
    expect(classicColumns(1, 100)).toBe(100);
  });
});

describe('the split picture on the GPU side', () => {
  it('is its own shader variant, one for any split and either solver', () => {
    const on = (solver: 'robust' | 'classic', s: number) =>
      variantKey(shaderVariant({ ...DEFAULT_STATE, compare: true, solver, split: s }));
    expect(on('robust', 0.2)).toBe(on('classic', 0.9));
    expect(on('robust', 0.2)).not.toBe(variantKey(shaderVariant(DEFAULT_STATE)));
    expect(shaderVariant({ ...DEFAULT_STATE, compare: true }).solver).toBe('compare');
  });

  it('writes the split as the uniform, -1 without compare mode', () => {
    expect(compareSplitUniform({ compare: true, split: 0.3 })).toBe(0.3);
    expect(compareSplitUniform({ compare: false, split: 0.3 })).toBe(-1);
  });
});

import { describe, expect, it } from 'vitest';
import { neighbourStates } from '../../../src/scene/neighbour-states';
import { shaderVariant, variantKey } from '../../../src/scene/shader-variant';
import { DEFAULT_STATE, FILTERS, VIEWS, type SceneState } from '../../../src/scene/state';

const key = (state: SceneState) => variantKey(shaderVariant(state));

/** Every single change of a control that picks a shader variant, whatever the variant model. */
function everyChange(state: SceneState): SceneState[] {
  const flags = ['texture', 'shadows', 'specular', 'aa', 'cut', 'compare'] as const;
  return [
    ...flags.map((flag) => ({ ...state, [flag]: !state[flag] })),
    ...FILTERS.map((filter) => ({ ...state, filter })),
    ...VIEWS.map((view) => ({ ...state, view })),
    ...[1e-4, 0.01, 0.049, 0.05, 0.3, 0.89, 0.9, 1, 3].map((r) => ({ ...state, minorRadius: r })),
    { ...state, solver: state.solver === 'robust' ? ('classic' as const) : ('robust' as const) },
  ];
}

const STATES: [string, SceneState][] = [
  ['the defaults', DEFAULT_STATE],
  ['a thin tube in the normal view', { ...DEFAULT_STATE, minorRadius: 0.01, view: 'normal' }],
  ['a spindle, linear filter, no anti-aliasing', { ...DEFAULT_STATE, minorRadius: 2, filter: 'linear', aa: false }],
  ['the classic solver, cut, no texture', { ...DEFAULT_STATE, solver: 'classic', cut: true, texture: false }],
];

describe('neighbourStates', () => {
  for (const [name, state] of STATES) {
    it(`of ${name}: every variant one change away, once, and not its own`, () => {
      const found = neighbourStates(state).map(key);
      const wanted = new Set(everyChange(state).map(key));
      wanted.delete(key(state));
      expect(new Set(found)).toEqual(wanted);
      expect(found).toHaveLength(wanted.size);
    });

    it(`of ${name}: each differs from it in one setting`, () => {
      for (const next of neighbourStates(state)) {
        const changed = (Object.keys(state) as (keyof SceneState)[]).filter((k) => next[k] !== state[k]);
        expect(changed).toHaveLength(1);
      }
    });
  }

  it('puts the controls of the panel first: texture, shadows, highlights, anti-aliasing', () => {
    const [texture, shadows, specular, aa] = neighbourStates(DEFAULT_STATE);
    expect([texture?.texture, shadows?.shadows, specular?.specular, aa?.aa]).toEqual([
      !DEFAULT_STATE.texture,
      !DEFAULT_STATE.shadows,
      !DEFAULT_STATE.specular,
      !DEFAULT_STATE.aa,
    ]);
  });
});

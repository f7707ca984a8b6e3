// The states one change of a control away from a state whose shader variant differs from its own:
// what building ahead prepares in idle time, so that a control's first use finds its pipelines
// built and drawn once. One state per variant, in the order a user is likely to reach for them.

import { FACTORED_FIELD_BELOW, FAT_TUBE_FROM } from './solver-constants';
import { shaderVariant, variantKey } from './shader-variant';
import { FILTERS, VIEWS, type SceneState } from './state';

/** r/R just across each side of the field switches, for a tube whose field differs from `state`'s. */
const THIN_TUBE = FACTORED_FIELD_BELOW / 2;
const MIDDLE_TUBE = (FACTORED_FIELD_BELOW + FAT_TUBE_FROM) / 2;

function changes(state: SceneState): Partial<SceneState>[] {
  const ratio = state.minorRadius / state.majorRadius;
  const tubes = [THIN_TUBE, MIDDLE_TUBE, FAT_TUBE_FROM].filter((r) => r !== ratio);
  return [
    { texture: !state.texture },
    { shadows: !state.shadows },
    { specular: !state.specular },
    { aa: !state.aa },
    ...FILTERS.map((filter) => ({ filter })),
    ...VIEWS.map((view) => ({ view })),
    ...tubes.map((r) => ({ minorRadius: r * state.majorRadius })),
    { cut: !state.cut },
    { solver: state.solver === 'robust' ? ('classic' as const) : ('robust' as const) },
    { compare: !state.compare },
  ];
}

/** States one control's change away from `state`, one for each shader variant other than its own. */
export function neighbourStates(state: SceneState): SceneState[] {
  const seen = new Set([variantKey(shaderVariant(state))]);
  const found: SceneState[] = [];
  for (const change of changes(state)) {
    const next = { ...state, ...change };
    const key = variantKey(shaderVariant(next));
    if (seen.has(key)) continue;
    seen.add(key);
    found.push(next);
  }
  return found;
}

// Which specialisation of the torus shader a state needs. The view, the texture switch and the
// solver are pipeline-overridable constants, so each pipeline holds only the code it runs (a
// software rasteriser executes every block of a shader, taken or not).

import { FACTORED_FIELD_BELOW } from '../math/torus-intersect';
import { VIEWS, type SceneState, type Solver, type View } from './state';

export interface ShaderVariant {
  readonly solver: Solver;
  readonly view: View;
  readonly textured: boolean;
  readonly specular: boolean;
  readonly shadows: boolean;
  /** Edge pixels traced again with 16 rays (shaded and mask views only). */
  readonly aa: boolean;
  /** Thin tube: evaluate F in its factored form (see shaders/torus-intersect.wgsl). */
  readonly factoredField: boolean;
}

export function shaderVariant(state: SceneState): ShaderVariant {
  return {
    solver: state.solver,
    view: state.view,
    textured: state.texture && state.view === 'shaded',
    specular: state.specular && state.view === 'shaded',
    shadows: state.shadows && state.view === 'shaded',
    aa: state.aa && (state.view === 'shaded' || state.view === 'mask'),
    factoredField: state.minorRadius / state.majorRadius < FACTORED_FIELD_BELOW,
  };
}

export function variantKey(variant: ShaderVariant): string {
  const on = (flag: boolean, name: string) => (flag ? `+${name}` : '');
  return `${variant.solver}/${variant.view}${on(variant.textured, 'texture')}${on(variant.specular, 'specular')}${on(variant.shadows, 'shadows')}${on(variant.aa, 'aa')}/${variant.factoredField ? 'factored' : 'quartic'}`;
}

/** Values of the `override` declarations in shaders/render.wgsl and torus-intersect.wgsl. */
export function overrideConstants(variant: ShaderVariant): Record<string, number> {
  return {
    CLASSIC_SOLVER: variant.solver === 'classic' ? 1 : 0,
    VIEW: VIEWS.indexOf(variant.view),
    TEXTURED: variant.textured ? 1 : 0,
    SPECULAR: variant.specular ? 1 : 0,
    SHADOWS: variant.shadows ? 1 : 0,
    FACTORED_FIELD: variant.factoredField ? 1 : 0,
  };
}

// Which specialisation of the torus shader a state needs. The view, the texture switch and the
// solver are pipeline-overridable constants, so each pipeline holds only the code it runs (a
// software rasteriser executes every block of a shader, taken or not).

import { FACTORED_FIELD_BELOW } from '../math/torus-intersect';
import { VIEWS, type SceneState, type Solver, type View } from './state';

export interface ShaderVariant {
  readonly solver: Solver;
  readonly view: View;
  readonly textured: boolean;
  /** Thin tube: evaluate F in its factored form (see shaders/torus-intersect.wgsl). */
  readonly factoredField: boolean;
}

export function shaderVariant(state: SceneState): ShaderVariant {
  return {
    solver: state.solver,
    view: state.view,
    textured: state.texture && state.view === 'shaded',
    factoredField: state.minorRadius / state.majorRadius < FACTORED_FIELD_BELOW,
  };
}

export function variantKey(variant: ShaderVariant): string {
  return `${variant.solver}/${variant.view}/${variant.textured ? 'textured' : 'plain'}/${variant.factoredField ? 'factored' : 'quartic'}`;
}

/** Values of the `override` declarations in shaders/render.wgsl and torus-intersect.wgsl. */
export function overrideConstants(variant: ShaderVariant): Record<string, number> {
  return {
    CLASSIC_SOLVER: variant.solver === 'classic' ? 1 : 0,
    VIEW: VIEWS.indexOf(variant.view),
    TEXTURED: variant.textured ? 1 : 0,
    FACTORED_FIELD: variant.factoredField ? 1 : 0,
  };
}

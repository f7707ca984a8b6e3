// Which specialisation of the torus shader a state needs. The view, the features, the filter and
// the solver are pipeline-overridable constants, so each pipeline holds only the code it runs (a
// software rasteriser executes every block of a shader, taken or not).

import { FACTORED_FIELD_BELOW, FAT_TUBE_FROM, SOLVER_CONSTANTS } from './solver-constants';
import { VIEWS, type SceneState, type Solver, type View } from './state';

/** The picture's solver: one of the two, or both split at the divider (compare=1). */
export type PictureSolver = Solver | 'compare';

export interface ShaderVariant {
  readonly solver: PictureSolver;
  readonly view: View;
  readonly textured: boolean;
  /** The nearest filter: texels are read directly, with no sampler and no gradients. */
  readonly nearestTexels: boolean;
  readonly specular: boolean;
  readonly shadows: boolean;
  /** Edge pixels traced again with 8 rays (shaded and mask views only). */
  readonly aa: boolean;
  /** Thin tube: evaluate F in its factored form (see shaders/torus-quartic.wgsl). */
  readonly factoredField: boolean;
  /** Fat tube (horn and spindle tori among them): F from its circle factors, and the lemon's surface record. */
  readonly fatTube: boolean;
  /** The cut removes the half of space on the eye's side (src/scene/cut-plane.ts). */
  readonly cut: boolean;
}

/** What the solver alone needs of a variant: its field and the cut. */
export type SolverField = Pick<ShaderVariant, 'factoredField' | 'fatTube' | 'cut'>;

export function shaderVariant(state: SceneState): ShaderVariant {
  const textured = state.texture && state.view === 'shaded';
  return {
    solver: state.compare ? 'compare' : state.solver,
    view: state.view,
    textured,
    nearestTexels: textured && state.filter === 'nearest',
    specular: state.specular && state.view === 'shaded',
    shadows: state.shadows && state.view === 'shaded',
    aa: state.aa && (state.view === 'shaded' || state.view === 'mask'),
    factoredField: state.minorRadius / state.majorRadius < FACTORED_FIELD_BELOW,
    fatTube: state.minorRadius / state.majorRadius >= FAT_TUBE_FROM,
    cut: state.cut,
  };
}

/** The same variant without anti-aliasing: what the animation loop draws while it defers it. */
export function withoutAntialiasing(variant: ShaderVariant): ShaderVariant {
  return { ...variant, aa: false };
}

export function variantKey(variant: ShaderVariant): string {
  const on = (flag: boolean, name: string) => (flag ? `+${name}` : '');
  const features = [
    on(variant.textured, variant.nearestTexels ? 'texels' : 'texture'),
    on(variant.specular, 'specular'),
    on(variant.shadows, 'shadows'),
    on(variant.aa, 'aa'),
    on(variant.cut, 'cut'),
  ].join('');
  const field = variant.factoredField ? 'factored' : variant.fatTube ? 'fat' : 'quartic';
  return `${variant.solver}/${variant.view}${features}/${field}`;
}

/** Values of the `override` declarations of the torus picture's shaders. */
export function overrideConstants(variant: ShaderVariant): Record<string, number> {
  return {
    ...SOLVER_CONSTANTS,
    CLASSIC_SOLVER: variant.solver === 'classic' ? 1 : 0,
    COMPARE_SOLVERS: variant.solver === 'compare' ? 1 : 0,
    VIEW: VIEWS.indexOf(variant.view),
    TEXTURED: variant.textured ? 1 : 0,
    NEAREST_TEXELS: variant.nearestTexels ? 1 : 0,
    SPECULAR: variant.specular ? 1 : 0,
    SHADOWS: variant.shadows ? 1 : 0,
    FACTORED_FIELD: variant.factoredField ? 1 : 0,
    FAT_TUBE: variant.fatTube ? 1 : 0,
    CUT: variant.cut ? 1 : 0,
  };
}

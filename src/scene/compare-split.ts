// The split picture's rule (compare=1): the pixel whose centre lies left of `split · W` is drawn by
// the classic solver, every other pixel by the robust one, whatever `solver` says. W is the width
// of the picture the pixel belongs to (the drawing buffer, or the animation loop's scaled copy);
// shaders/picture.wgsl applies the same rule to the frame's `compareSplit`.

import type { SceneState, Solver } from './state';

/** The solver that draws pixel column `x` (0-based) of a picture `width` pixels wide. */
export function solverAt(state: Pick<SceneState, 'solver' | 'compare' | 'split'>, x: number, width: number): Solver {
  if (!state.compare) return state.solver;
  return Math.floor(x) + 0.5 < state.split * width ? 'classic' : 'robust';
}

/** How many pixel columns, from the left, the classic solver draws in a split picture. */
export function classicColumns(split: number, width: number): number {
  // Column x is classic when x + 0.5 < split·W, i.e. x < split·W − 0.5.
  return Math.max(0, Math.min(width, Math.ceil(split * width - 0.5)));
}

/** The uniform's value: the split as a fraction, or −1 where no split is drawn. */
export function compareSplitUniform(state: Pick<SceneState, 'compare' | 'split'>): number {
  return state.compare ? state.split : -1;
}

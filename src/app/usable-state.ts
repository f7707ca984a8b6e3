// What the app can actually show of a state: a pattern it knows and a canvas size the device can
// make. Anything else is replaced by what it had (or the default), with a console warning.

import { DEFAULT_STATE, type SceneState } from '../scene/state';

export interface Capabilities {
  hasPattern(name: string): boolean;
  /** Largest canvas side: the contract's 4096 or the device's limit, whichever is lower. */
  readonly maxCanvasSide: number;
}

export function usableState(state: SceneState, base: SceneState, can: Capabilities): SceneState {
  let next = state;
  if (!can.hasPattern(next.pattern)) {
    console.warn(`Unknown pattern ${JSON.stringify(next.pattern)}; keeping ${base.pattern}.`);
    next = { ...next, pattern: can.hasPattern(base.pattern) ? base.pattern : DEFAULT_STATE.pattern };
  }
  const limit = can.maxCanvasSide;
  if (next.size && Math.max(next.size.width, next.size.height) > limit) {
    console.warn(`Canvas size ${next.size.width}x${next.size.height} exceeds this device's limit of ${limit}.`);
    next = { ...next, size: base.size && Math.max(base.size.width, base.size.height) <= limit ? base.size : null };
  }
  return next;
}

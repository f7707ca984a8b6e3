// What the app can actually show of a state: a pattern it knows and a canvas size the device can
// make. Anything else is replaced by what it had (or the default), with a warning that says why in
// words a person reads: a link cannot carry someone's own image, for one.

import { paramWarning, type ParamWarning } from '../scene/params';
import { DEFAULT_STATE, type SceneState } from '../scene/state';

export interface Capabilities {
  hasPattern(name: string): boolean;
  /** Largest canvas side: the contract's 4096 or the device's limit, whichever is lower. */
  readonly maxCanvasSide: number;
}

export interface UsableState {
  readonly state: SceneState;
  readonly warnings: ParamWarning[];
}

/** Names the app gives the images people add (see PatternLibrary). */
const USER_IMAGE = /^image-\d+$/;

export function usableState(state: SceneState, base: SceneState, can: Capabilities): UsableState {
  const warnings: ParamWarning[] = [];
  let next = state;
  if (!can.hasPattern(next.pattern)) {
    const fallback = can.hasPattern(base.pattern) ? base.pattern : DEFAULT_STATE.pattern;
    const reason = USER_IMAGE.test(next.pattern)
      ? 'is an image someone added on their own device, and links carry only the built-in patterns'
      : 'is no pattern this page has';
    warnings.push(paramWarning('pattern', next.pattern, reason, `the ${fallback} pattern`));
    next = { ...next, pattern: fallback };
  }
  const limit = can.maxCanvasSide;
  if (next.size && Math.max(next.size.width, next.size.height) > limit) {
    const fallback = base.size && Math.max(base.size.width, base.size.height) <= limit ? base.size : null;
    const using = fallback ? `${fallback.width}x${fallback.height}` : 'a canvas that fills the page';
    const value = `${next.size.width}x${next.size.height}`;
    warnings.push(paramWarning('size', value, `is larger than this device's limit of ${limit}`, using));
    next = { ...next, size: fallback };
  }
  return { state: next, warnings };
}

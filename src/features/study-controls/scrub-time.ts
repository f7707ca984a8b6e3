// The time scrubber's track: it spans one turn of the fastest motion (360° over its speed), so the
// thumb goes round once per turn like a clock hand, and a drag sets the time within the current
// turn; typing sets any time. With nothing moving the track spans a minute. Pure: no DOM.

import type { SceneState } from '../../scene/state';

/** The track's span when nothing moves, and the longest one (seconds). */
export const IDLE_SPAN_S = 60;
export const LONGEST_SPAN_S = 3600;
/** The latest time the field takes: about eleven days of animated time. */
export const LATEST_TIME_S = 1e6;

/** The seconds one turn of the fastest motion takes (IDLE_SPAN_S with nothing moving). */
export function scrubSpan(state: SceneState): number {
  const fastest = Math.max(Math.abs(state.spinSpeed), Math.abs(state.tiltSpeed), Math.abs(state.lightSpeed));
  return fastest > 0 ? Math.min(LONGEST_SPAN_S, 360 / fastest) : IDLE_SPAN_S;
}

/** The turn `seconds` lies in: its start, in seconds. */
function turnStart(seconds: number, span: number): number {
  return Math.floor(Math.max(0, seconds) / span) * span;
}

/** Where `seconds` sits on the track, as a fraction of the span: its place within its turn. */
export function trackFraction(seconds: number, span: number): number {
  return (Math.max(0, seconds) - turnStart(seconds, span)) / span;
}

/** The time at track fraction `fraction` (0–1) within the turn that `seconds` lies in. */
export function timeAtTrack(seconds: number, fraction: number, span: number): number {
  return turnStart(seconds, span) + Math.min(1, Math.max(0, fraction)) * span;
}

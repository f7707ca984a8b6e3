// The frames of a video of one full turn of the spin: frame k shows animated time k/fps, and the
// video lasts exactly one turn, 360/|spinSpeed| seconds, so that it loops. Where a turn is not a
// whole number of frames, the last frame is held for the rest of the turn (between half a step and
// a step and a half). Times are seconds; speeds degrees per second.

import type { SceneState } from '../../scene/state';

/** Longest video recorded: six minutes at 60 fps, a turn at 1 °/s (the slowest slider speed). */
export const MAX_TURN_FRAMES = 21_600;

/** A turn moves within this many degrees of a whole number of turns counts as closing the loop. */
const LOOP_TOLERANCE_DEGREES = 1e-6;

export interface TurnFrames {
  readonly fps: number;
  /** One turn of the spin: the video's duration. */
  readonly turnSeconds: number;
  readonly count: number;
  /** Motions other than the spin that do not come back to where they started after one turn. */
  readonly openMotions: readonly ('tilt' | 'light')[];
}

export type TurnPlan =
  { readonly ok: true; readonly frames: TurnFrames } | { readonly ok: false; readonly reason: string };

/** How one turn of `state` divides into frames at `fps`; a reason where it cannot be recorded. */
export function planTurn(state: Pick<SceneState, 'spinSpeed' | 'tiltSpeed' | 'lightSpeed'>, fps: number): TurnPlan {
  if (!Number.isFinite(fps) || fps <= 0) return { ok: false, reason: 'The frame rate must be a positive number.' };
  if (state.spinSpeed === 0) return { ok: false, reason: 'Spin speed is 0: there is no turn to record.' };
  const turnSeconds = 360 / Math.abs(state.spinSpeed);
  const count = Math.round(turnSeconds * fps);
  if (count < 2) {
    return { ok: false, reason: `One turn takes ${turnSeconds} s, under two frames at ${fps} fps: spin slower.` };
  }
  if (count > MAX_TURN_FRAMES) {
    return {
      ok: false,
      reason: `One turn at this spin speed takes ${count} frames at ${fps} fps; a video holds at most ${MAX_TURN_FRAMES}: spin faster or lower the frame rate.`,
    };
  }
  const openMotions: ('tilt' | 'light')[] = [];
  if (!wholeTurns(state.tiltSpeed * turnSeconds)) openMotions.push('tilt');
  if (!wholeTurns(state.lightSpeed * turnSeconds)) openMotions.push('light');
  return { ok: true, frames: { fps, turnSeconds, count, openMotions } };
}

/** Animated time of frame k, 0 ≤ k < count. */
export function frameTime(frames: TurnFrames, k: number): number {
  return k / frames.fps;
}

/** When frame k gives way: at the next frame's time, and the last one when the turn ends. */
export function frameEnd(frames: TurnFrames, k: number): number {
  return k + 1 < frames.count ? frameTime(frames, k + 1) : frames.turnSeconds;
}

function wholeTurns(degrees: number): boolean {
  const rest = Math.abs(degrees) % 360;
  return Math.min(rest, 360 - rest) < LOOP_TOLERANCE_DEGREES;
}

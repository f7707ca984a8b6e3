// The frames of one turn: frame k at k/fps, a video exactly one turn long that loops, the rounding
// where a turn is not a whole number of frames, and the motions that keep the loop from closing.

import { describe, expect, it } from 'vitest';
import {
  MAX_TURN_FRAMES,
  frameEnd,
  frameTime,
  planTurn,
  type TurnFrames,
} from '../../../../src/features/video/turn-frames';
import { seededRandom, uniform } from '../../../support/random';

const still = { tiltSpeed: 0, lightSpeed: 0 };

function frames(spinSpeed: number, fps: number, others = still): TurnFrames {
  const plan = planTurn({ spinSpeed, ...others }, fps);
  if (!plan.ok) throw new Error(plan.reason);
  return plan.frames;
}

describe('planTurn', () => {
  it('divides a whole turn into frames at k/fps, each one step long', () => {
    const turn = frames(360, 12);
    expect(turn).toEqual({ fps: 12, turnSeconds: 1, count: 12, openMotions: [] });
    for (let k = 0; k < 12; k++) {
      expect(frameTime(turn, k)).toBeCloseTo(k / 12, 15);
      expect(frameEnd(turn, k) - frameTime(turn, k)).toBeCloseTo(1 / 12, 15);
    }
    expect(frames(24, 30).count).toBe(450);
    expect(frames(-24, 30).count).toBe(450);
  });

  it('ends the last frame with the turn, so the video is one turn long, whole number of frames or not', () => {
    const random = seededRandom(14);
    for (let trial = 0; trial < 500; trial++) {
      const spinSpeed = uniform(random, 1, 400) * (random() < 0.5 ? -1 : 1);
      const fps = [12, 24, 25, 30, 50, 60][Math.floor(random() * 6)]!;
      const turn = frames(spinSpeed, fps);
      const exact = (360 / Math.abs(spinSpeed)) * fps;
      expect(turn.count, `seed 14, trial ${trial}`).toBe(Math.round(exact));
      expect(frameTime(turn, turn.count - 1)).toBeLessThan(turn.turnSeconds);
      expect(frameEnd(turn, turn.count - 1)).toBe(turn.turnSeconds);
      // The last frame is held between half a step and a step and a half.
      const last = (frameEnd(turn, turn.count - 1) - frameTime(turn, turn.count - 1)) * fps;
      expect(last, `seed 14, trial ${trial}`).toBeGreaterThanOrEqual(0.5 - 1e-9);
      expect(last, `seed 14, trial ${trial}`).toBeLessThanOrEqual(1.5 + 1e-9);
    }
  });

  it('names the tilt and the light where they are not back after one turn', () => {
    expect(frames(360, 12, { tiltSpeed: 90, lightSpeed: 0 }).openMotions).toEqual(['tilt']);
    expect(frames(360, 12, { tiltSpeed: 720, lightSpeed: -360 }).openMotions).toEqual([]);
    expect(frames(24, 30, { tiltSpeed: 48, lightSpeed: 5 }).openMotions).toEqual(['light']);
    expect(frames(30, 30, { tiltSpeed: 10, lightSpeed: 1 }).openMotions).toEqual(['tilt', 'light']);
  });

  it('says why a turn cannot be recorded', () => {
    const reason = (spinSpeed: number, fps: number) => {
      const plan = planTurn({ spinSpeed, ...still }, fps);
      return plan.ok ? null : plan.reason;
    };
    expect(reason(0, 30)).toBe('Spin speed is 0: there is no turn to record.');
    expect(reason(3600, 12)).toMatch(/under two frames at 12 fps/);
    expect(reason(0.01, 60)).toMatch(new RegExp(`2160000 frames .* at most ${MAX_TURN_FRAMES}`));
    expect(reason(24, 0)).toMatch(/frame rate/);
    expect(reason(24, Number.NaN)).toMatch(/frame rate/);
    // The slowest speed the slider gives records at every frame rate offered.
    expect(reason(1, 60)).toBeNull();
  });
});

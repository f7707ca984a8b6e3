// What the video note says of one turn: its frames and length, and whether the loop is seamless.

import { describe, expect, it } from 'vitest';
import { describeTurn } from '../../../../src/features/video/controls';

const turn = { fps: 30, turnSeconds: 12, count: 360 };

describe('describeTurn', () => {
  it('says the video loops when only the spin moves', () => {
    expect(describeTurn({ ...turn, openMotions: [] })).toBe('One turn: 360 frames, 12.00 s; the video loops.');
    expect(describeTurn({ ...turn, openMotions: [] }, { width: 640, height: 360 })).toBe(
      'One turn at 640 × 360: 360 frames, 12.00 s; the video loops.',
    );
  });

  it('names the motion that breaks the loop, one or both', () => {
    expect(describeTurn({ ...turn, openMotions: ['light'] })).toBe(
      'One turn: 360 frames, 12.00 s. The light also moves and is not back where it started after one turn, so the loop jumps.',
    );
    expect(describeTurn({ ...turn, openMotions: ['tilt', 'light'] })).toBe(
      'One turn: 360 frames, 12.00 s. The tilt and the light also move and are not back where they started after one turn, so the loop jumps.',
    );
  });
});

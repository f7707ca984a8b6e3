// The time scrubber's track: one turn of the fastest motion, the thumb at the time's place within
// its turn, and a track position mapped back to a time in the same turn.

import { describe, expect, it } from 'vitest';
import {
  IDLE_SPAN_S,
  LONGEST_SPAN_S,
  scrubSpan,
  timeAtTrack,
  trackFraction,
} from '../../../../src/features/study-controls/scrub-time';
import { DEFAULT_STATE } from '../../../../src/scene/state';

describe('the scrubber track', () => {
  it('spans one turn of the fastest motion', () => {
    expect(scrubSpan(DEFAULT_STATE)).toBe(15);
    expect(scrubSpan({ ...DEFAULT_STATE, tiltSpeed: -90 })).toBe(4);
    expect(scrubSpan({ ...DEFAULT_STATE, spinSpeed: 0 })).toBe(IDLE_SPAN_S);
    expect(scrubSpan({ ...DEFAULT_STATE, spinSpeed: 0.001 })).toBe(LONGEST_SPAN_S);
  });

  it('puts the thumb at the time within its turn', () => {
    expect(trackFraction(0, 15)).toBe(0);
    expect(trackFraction(7.5, 15)).toBe(0.5);
    expect(trackFraction(37.5, 15)).toBe(0.5);
    expect(trackFraction(-1, 15)).toBe(0);
  });

  it('maps a track position back to a time in the same turn', () => {
    expect(timeAtTrack(0, 0.5, 15)).toBe(7.5);
    expect(timeAtTrack(37.5, 0.2, 15)).toBe(33);
    expect(timeAtTrack(37.5, 1, 15)).toBe(45);
    expect(timeAtTrack(37.5, 2, 15)).toBe(45);
    for (const seconds of [0, 3.25, 15, 100.5]) {
      expect(timeAtTrack(seconds, trackFraction(seconds, 15), 15)).toBeCloseTo(seconds, 12);
    }
  });
});

// The frame-time readings agree with themselves: the rate is the inverse of the mean interval of
// the same frames, GPU time is the timestamp queries' where any frame has them, and a second
// without frames reads as idle.

import { describe, expect, it } from 'vitest';
import { frameReadings } from '../../../src/ui/frame-stats';

const frames = (times: number[], milliseconds: number, gpu = true) => times.map((at) => ({ at, milliseconds, gpu }));

describe('frame readings', () => {
  it('give the rate as the inverse of the interval, from one window of frames', () => {
    const list = frames([0, 200, 400, 600, 800, 1000], 150);
    expect(frameReadings(list, 1000)).toEqual({ frame: '200.0 ms', rate: '5.0 fps', GPU: '150.0 ms' });
    const fast = frames([1000, 1016.5, 1033, 1049.5], 4);
    expect(frameReadings(fast, 1050)).toEqual({ frame: '16.5 ms', rate: '60.6 fps', GPU: '4.0 ms' });
  });

  it('count only the last second', () => {
    const list = [...frames([0, 100], 10), ...frames([1500, 1800, 2100], 20)];
    expect(frameReadings(list, 2200)).toEqual({ frame: '300.0 ms', rate: '3.3 fps', GPU: '20.0 ms' });
  });

  it('prefer GPU timestamps, and mark wall time as such', () => {
    const mixed = [...frames([0, 100], 30, false), ...frames([200], 12)];
    expect(frameReadings(mixed, 250).GPU).toBe('12.0 ms');
    expect(frameReadings(frames([0, 100, 200], 30, false), 250).GPU).toBe('30.0 ms (wall)');
  });

  it('read idle a second after the last frame, and wait for two frames before a rate', () => {
    expect(frameReadings(frames([0, 100], 10), 1200)).toEqual({ frame: '–', rate: 'idle', GPU: '10.0 ms' });
    expect(frameReadings(frames([0], 10), 50)).toEqual({ frame: '–', rate: '–', GPU: '10.0 ms' });
  });
});

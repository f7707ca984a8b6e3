// The frame-time readings agree with themselves: the rate is the inverse of the mean interval of
// the same frames, the GPU time is of the frames that end those intervals (timestamp queries
// wherever the device has given any, wall time, said so, only where it never has) and is marked
// "behind" when it exceeds the interval, and without a moving picture the readout says "paused",
// "starting" or "idle" beside the last frame's GPU time, never nothing.

import { describe, expect, it } from 'vitest';
import { frameReadings } from '../../../src/ui/frame-stats';

const frames = (times: number[], milliseconds: number, gpu = true) => times.map((at) => ({ at, milliseconds, gpu }));
const moving = (readings: Record<string, string>) => ({ word: null, readings });

describe('frame readings', () => {
  it('give the rate as the inverse of the interval, from one window of frames', () => {
    const list = frames([0, 200, 400, 600, 800, 1000], 150);
    expect(frameReadings(list, 1000, true)).toEqual(moving({ frame: '200.0 ms', rate: '5.0 fps', GPU: '150.0 ms' }));
    const fast = frames([1000, 1016.5, 1033, 1049.5], 4);
    expect(frameReadings(fast, 1050, true)).toEqual(moving({ frame: '16.5 ms', rate: '60.6 fps', GPU: '4.0 ms' }));
  });

  it('count only the last second', () => {
    const list = [...frames([0, 100], 10), ...frames([1500, 1800, 2100], 20)];
    expect(frameReadings(list, 2200, true)).toEqual(moving({ frame: '300.0 ms', rate: '3.3 fps', GPU: '20.0 ms' }));
  });

  it('time the frames that end the intervals, so a slow first frame does not count', () => {
    const list = [...frames([0], 900), ...frames([100, 200], 50)];
    expect(frameReadings(list, 250, true).readings.GPU).toBe('50.0 ms');
  });

  it('say the GPU is behind when its time exceeds the interval', () => {
    const list = frames([0, 400, 800], 441.5);
    expect(frameReadings(list, 850, true)).toEqual(
      moving({ frame: '400.0 ms', rate: '2.5 fps', GPU: '441.5 ms, behind' }),
    );
  });

  it('keep to timestamps once the device has given any, and mark wall time only where it never has', () => {
    const mixed = [...frames([0, 100], 30, false), ...frames([200], 12)];
    expect(frameReadings(mixed, 250, true).readings.GPU).toBe('12.0 ms');
    expect(frameReadings(frames([0, 100, 200], 30, false), 250, true, true).readings.GPU).toBe('–');
    expect(frameReadings(frames([0, 100, 200], 30, false), 250, true).readings.GPU).toBe('30.0 ms (wall)');
  });

  it('say paused, starting or idle, with the last frame, when nothing moves, and never nothing', () => {
    expect(frameReadings(frames([0, 100], 10), 1200, true)).toEqual({ word: 'idle', readings: { GPU: '10.0 ms' } });
    expect(frameReadings(frames([0, 100], 10), 1200, false)).toEqual({ word: 'paused', readings: { GPU: '10.0 ms' } });
    expect(frameReadings(frames([0], 10), 50, false)).toEqual({ word: 'paused', readings: { GPU: '10.0 ms' } });
    expect(frameReadings([], 50, false)).toEqual({ word: 'paused', readings: {} });
    expect(frameReadings(frames([0], 10), 50, true)).toEqual({ word: 'starting', readings: { GPU: '10.0 ms' } });
    expect(frameReadings([], 50, true)).toEqual({ word: 'starting', readings: {} });
  });
});

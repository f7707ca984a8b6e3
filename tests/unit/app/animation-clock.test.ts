// The animation clock: seconds since it started, 0 while held, restartable from 0, and start()
// while running keeps the original start (so a repeated start cannot jump the pose).

import { describe, expect, it } from 'vitest';
import { AnimationClock } from '../../../src/app/animation-clock';

describe('AnimationClock', () => {
  it('reads 0 until started, then the seconds since the start', () => {
    let now = 1000;
    const clock = new AnimationClock(() => now);
    expect(clock.running).toBe(false);
    now = 5000;
    expect(clock.seconds()).toBe(0);
    clock.start();
    now = 7500;
    expect(clock.running).toBe(true);
    expect(clock.seconds()).toBe(2.5);
  });

  it('keeps its start when started again while running', () => {
    let now = 0;
    const clock = new AnimationClock(() => now);
    clock.start();
    now = 1000;
    clock.start();
    now = 3000;
    expect(clock.seconds()).toBe(3);
  });

  it('reads 0 once stopped, and counts from a new start', () => {
    let now = 0;
    const clock = new AnimationClock(() => now);
    clock.start();
    now = 4000;
    clock.stop();
    expect(clock.seconds()).toBe(0);
    now = 9000;
    clock.start();
    now = 9500;
    expect(clock.seconds()).toBe(0.5);
  });
});

describe('AnimationClock time', () => {
  it('adds the seconds folded into the state to the seconds since', () => {
    let now = 0;
    const clock = new AnimationClock(() => now);
    clock.start();
    now = 2000;
    expect(clock.time()).toBe(2);
    clock.fold();
    expect([clock.running, clock.seconds(), clock.poseTime, clock.time()]).toEqual([false, 0, 2, 2]);
    clock.start();
    now = 3500;
    expect(clock.time()).toBe(3.5);
  });

  it('restarts at a time set, counting on from it while running', () => {
    let now = 0;
    const clock = new AnimationClock(() => now);
    clock.restartAt(7.5);
    expect([clock.running, clock.time()]).toEqual([false, 7.5]);
    clock.start();
    now = 1000;
    clock.restartAt(3);
    expect([clock.seconds(), clock.time()]).toEqual([0, 3]);
    now = 2000;
    expect(clock.time()).toBe(4);
  });
});

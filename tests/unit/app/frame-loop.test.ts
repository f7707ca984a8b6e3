// Frame scheduling of the animation loop, with a fake clock and animation frames run by hand: no
// frame while idle, at most one frame in flight, full quality for a lone change, the
// controller's quality while changes stream in or the picture animates, and one full-quality
// frame once motion stops.

import { describe, expect, it } from 'vitest';
import { FrameLoop, type FrameSource, type LoopFrameKind } from '../../../src/app/frame-loop';
import {
  FRAME_BUDGET_MS,
  FULL_QUALITY,
  QualityController,
  type LoopQuality,
} from '../../../src/app/quality-controller';

/** A source whose frames finish when the test says, on a clock the test moves. */
function harness(options: { animating?: boolean; reducible?: boolean } = {}) {
  let now = 0;
  const callbacks: (() => void)[] = [];
  const drawn: LoopQuality[] = [];
  const moving: boolean[] = [];
  const pending: (() => void)[] = [];
  const state = { animating: options.animating ?? false, canDraw: true, reusing: false };
  const source: FrameSource = {
    canDraw: () => state.canDraw,
    animating: () => state.animating,
    reducible: () => options.reducible ?? true,
    drawLoopFrame: (quality, inMotion) => {
      drawn.push(quality);
      moving.push(inMotion);
      const kind = state.reusing && inMotion ? 'reused' : quality.scale >= 1 && quality.antialias ? 'full' : 'reduced';
      return new Promise<LoopFrameKind>((done) => pending.push(() => done(kind)));
    },
  };
  const controller = new QualityController(1);
  const loop = new FrameLoop(
    source,
    controller,
    () => now,
    (callback) => callbacks.push(callback),
  );
  const settle = () => new Promise((done) => setTimeout(done, 0));
  return {
    loop,
    drawn,
    moving,
    state,
    controller,
    /** Moves the clock and runs the animation frames scheduled so far. */
    async tick(ms = 16) {
      now += ms;
      for (const callback of callbacks.splice(0)) callback();
      await settle();
    },
    /** `count` animation frames `ms` apart, each finishing the frame in flight. */
    async play(count: number, ms = 16) {
      for (let k = 0; k < count; k++) {
        await this.tick(ms);
        await this.finish();
      }
    },
    /** Finishes the frame in flight. */
    async finish() {
      pending.shift()?.();
      await settle();
    },
    get scheduled() {
      return callbacks.length;
    },
  };
}

describe('FrameLoop', () => {
  it('draws nothing while nothing changes and nothing animates', async () => {
    const h = harness();
    for (let k = 0; k < 10; k++) await h.tick();
    expect(h.drawn).toEqual([]);
    expect(h.loop.busy).toBe(false);
  });

  it('draws a lone change once, at full quality, and then goes idle', async () => {
    const h = harness();
    h.loop.request();
    await h.tick();
    expect(h.drawn).toEqual([FULL_QUALITY]);
    await h.finish();
    for (let k = 0; k < 10; k++) await h.tick();
    expect(h.drawn.length).toBe(1);
    expect(h.scheduled).toBe(0);
  });

  it('keeps at most one frame in flight: animation frames that come meanwhile draw nothing', async () => {
    const h = harness({ animating: true });
    h.loop.request();
    await h.tick();
    for (let k = 0; k < 10; k++) await h.tick();
    expect(h.drawn.length).toBe(1);
    await h.finish();
    await h.tick();
    expect(h.drawn.length).toBe(2);
  });

  it("draws changes that stream in at the controller's quality, then one full-quality frame", async () => {
    const h = harness();
    // Slow frames: the controller steps down while changes keep coming.
    for (let k = 0; k < 8; k++) {
      h.loop.request();
      await h.tick(FRAME_BUDGET_MS * 3);
      await h.finish();
    }
    const moving = h.drawn.slice(1);
    expect(moving.some((q) => q.scale < 1 || !q.antialias)).toBe(true);
    const before = h.drawn.length;
    // The changes stop: after a short wait, one frame at full quality, then nothing.
    await h.play(20);
    expect(h.drawn.slice(before)).toEqual([FULL_QUALITY]);
    expect(h.scheduled).toBe(0);
  });

  it('draws the animation at reduced quality where the picture allows it, never a debug view', async () => {
    for (const reducible of [true, false]) {
      const h = harness({ animating: true, reducible });
      h.loop.request();
      await h.play(8, FRAME_BUDGET_MS * 3);
      const reduced = h.drawn.some((q) => q.scale < 1 || !q.antialias);
      expect(reduced, `reducible ${reducible}`).toBe(reducible);
    }
  });

  it('tells the source which frames are in motion: the animation, not a lone change', async () => {
    const h = harness({ animating: true });
    h.loop.request();
    await h.play(3);
    h.state.animating = false;
    await h.tick(1000);
    h.loop.request();
    await h.tick();
    await h.finish();
    expect(h.moving).toEqual([true, true, true, false]);
  });

  it('never rests on a reduced picture: it waits for what it needs to draw the full one', async () => {
    const h = harness({ animating: true });
    h.loop.request();
    await h.play(8, FRAME_BUDGET_MS * 3);
    expect(h.drawn.at(-1)?.scale).toBeLessThan(1);
    // Motion stops while the full picture's pipeline is not ready.
    h.state.animating = false;
    h.state.canDraw = false;
    const before = h.drawn.length;
    for (let k = 0; k < 20; k++) await h.tick();
    expect(h.drawn.length).toBe(before);
    expect(h.loop.idle).toBe(false);
    h.state.canDraw = true;
    await h.play(20);
    expect(h.drawn.slice(before)).toEqual([FULL_QUALITY]);
    expect(h.loop.idle).toBe(true);
  });

  it('does not teach the controller from frames that reused work, and redraws the full picture after them', async () => {
    const h = harness({ animating: true });
    h.state.reusing = true;
    h.loop.request();
    // Slow frames that reused work: the controller's level stays where it was.
    await h.play(8, FRAME_BUDGET_MS * 3);
    expect(h.controller.current).toEqual(FULL_QUALITY);
    h.state.animating = false;
    h.state.reusing = false;
    const before = h.drawn.length;
    await h.play(20);
    expect(h.drawn.slice(before)).toEqual([FULL_QUALITY]);
    expect(h.loop.idle).toBe(true);
  });

  it('runs queued tasks one at a time, in order, whether earlier ones failed or not', async () => {
    const h = harness();
    const order: string[] = [];
    const first = h.loop.enqueue(() => {
      order.push('first');
      return Promise.reject(new Error('fails'));
    });
    const second = h.loop.enqueue(() => {
      order.push('second');
      return Promise.resolve(2);
    });
    await expect(first).rejects.toThrow('fails');
    await expect(second).resolves.toBe(2);
    expect(order).toEqual(['first', 'second']);
  });
});

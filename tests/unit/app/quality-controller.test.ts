// The animation loop's quality controller: the ladder stops at half the CSS resolution, frames
// over budget step down (by as many rungs as the overrun asks for), frames well under step back up, and the level holds steady (no pumping)
// when frames sit near the budget.

import { describe, expect, it } from 'vitest';
import { FRAME_BUDGET_MS, FULL_QUALITY, QualityController, qualityLadder } from '../../../src/app/quality-controller';

describe('qualityLadder', () => {
  it('starts at full quality, defers anti-aliasing first, then lowers the scale', () => {
    const ladder = qualityLadder(1);
    expect(ladder[0]).toEqual(FULL_QUALITY);
    expect(ladder[1]).toEqual({ scale: 1, antialias: false });
    for (let k = 2; k < ladder.length; k++) {
      expect(ladder[k]!.antialias).toBe(false);
      expect(ladder[k]!.scale).toBeLessThan(ladder[k - 1]!.scale);
    }
  });

  it('never goes below half the CSS resolution: 0.5 at ratio 1, 0.25 of the device pixels per side at ratio 2', () => {
    expect(qualityLadder(1).at(-1)!.scale).toBeCloseTo(0.5, 12);
    expect(qualityLadder(2).at(-1)!.scale).toBeCloseTo(0.25, 12);
    expect(Math.min(...qualityLadder(3).map((q) => q.scale))).toBeCloseTo(0.5 / 3, 12);
  });
});

describe('QualityController', () => {
  it('steps down after frames over budget, to the floor and no further', () => {
    const controller = new QualityController(1);
    const ladder = qualityLadder(1);
    for (let k = 0; k < 2 * ladder.length; k++) controller.record(FRAME_BUDGET_MS * 3);
    expect(controller.current).toEqual(controller.lowest);
    expect(controller.current.scale).toBeCloseTo(0.5, 12);
  });

  it('needs two frames over budget in a row before stepping down', () => {
    const controller = new QualityController(1);
    controller.record(FRAME_BUDGET_MS * 2);
    expect(controller.current).toEqual(FULL_QUALITY);
    controller.record(FRAME_BUDGET_MS * 0.9);
    controller.record(FRAME_BUDGET_MS * 2);
    expect(controller.current).toEqual(FULL_QUALITY);
    controller.record(FRAME_BUDGET_MS * 2);
    expect(controller.current).toEqual({ scale: 1, antialias: false });
  });

  it('skips as many rungs as the shorter of two slow frames asks for, each rung about 0.7 of the cost', () => {
    const ladder = qualityLadder(2);
    const at = (controller: QualityController) =>
      ladder.findIndex((q) => q.scale === controller.current.scale && q.antialias === controller.current.antialias);
    const slow = new QualityController(2);
    slow.record(FRAME_BUDGET_MS * 10);
    slow.record(FRAME_BUDGET_MS * 3);
    // 3× over: three rungs (0.7³ = 0.34 of the cost), the deepest cut that does not undershoot.
    expect(at(slow)).toBe(3);
    slow.record(FRAME_BUDGET_MS * 1.2);
    slow.record(FRAME_BUDGET_MS * 1.2);
    expect(at(slow)).toBe(4);
    const verySlow = new QualityController(2);
    verySlow.record(FRAME_BUDGET_MS * 40);
    verySlow.record(FRAME_BUDGET_MS * 40);
    expect(verySlow.current).toEqual(verySlow.lowest);
  });

  it('climbs back only after a run of frames well under what the next rung would cost', () => {
    const controller = new QualityController(1);
    for (let k = 0; k < 6; k++) controller.record(FRAME_BUDGET_MS * 2);
    const low = controller.current;
    for (let k = 0; k < 11; k++) controller.record(FRAME_BUDGET_MS * 0.3);
    expect(controller.current).toEqual(low);
    controller.record(FRAME_BUDGET_MS * 0.3);
    expect(controller.current.scale).toBeGreaterThan(low.scale);
  });

  it('holds its level when frames sit just under the budget (no pumping)', () => {
    const controller = new QualityController(1);
    for (let k = 0; k < 4; k++) controller.record(FRAME_BUDGET_MS * 2);
    const level = controller.current;
    for (let k = 0; k < 200; k++) controller.record(FRAME_BUDGET_MS * (k % 2 ? 0.75 : 0.95));
    expect(controller.current).toEqual(level);
  });
});

describe('QualityController.useRatio', () => {
  it('takes the ladder of the new ratio and starts it at full quality; the same ratio changes nothing', () => {
    const controller = new QualityController(2);
    for (let k = 0; k < 20; k++) controller.record(FRAME_BUDGET_MS * 3);
    expect(controller.lowest.scale).toBeCloseTo(0.25, 12);
    const settled = controller.current;
    controller.useRatio(2);
    expect(controller.current).toEqual(settled);
    controller.useRatio(1);
    expect(controller.current).toEqual(FULL_QUALITY);
    expect(controller.lowest.scale).toBeCloseTo(0.5, 12);
  });
});

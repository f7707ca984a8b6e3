// Orbit camera: poses round-trip, orbiting keeps the distance and clamps at the poles, zooming
// keeps the direction and its limits.

import { describe, expect, it } from 'vitest';
import { eyeFromPose, orbitEye, orbitPose, panView, unitsPerPixel, MAX_ELEVATION } from '../../../src/scene/orbit';
import { zoomEye, zoomLimits } from '../../../src/scene/zoom-limits';
import { length, sub, type Vec3 } from '../../../src/math/vec3';
import { seededRandom, uniform } from '../../support/random';

describe('orbit camera', () => {
  it('round-trips 1000 random poses', () => {
    const random = seededRandom(21);
    for (let k = 0; k < 1000; k++) {
      const target: Vec3 = [uniform(random, -5, 5), uniform(random, -5, 5), uniform(random, -5, 5)];
      const pose = {
        distance: uniform(random, 0.1, 100),
        azimuth: uniform(random, -179, 179),
        elevation: uniform(random, -88, 88),
      };
      const back = orbitPose(eyeFromPose(target, pose), target);
      expect(back.distance).toBeCloseTo(pose.distance, 9);
      expect(back.azimuth).toBeCloseTo(pose.azimuth, 7);
      expect(back.elevation).toBeCloseTo(pose.elevation, 7);
    }
  });

  it('keeps the distance while orbiting and stops short of the poles', () => {
    const target: Vec3 = [1, 2, 3];
    let eye: Vec3 = [1, 2, 8];
    for (let k = 0; k < 50; k++) eye = orbitEye(eye, target, 7, 5);
    expect(length(sub(eye, target))).toBeCloseTo(5, 9);
    expect(orbitPose(eye, target).elevation).toBeCloseTo(MAX_ELEVATION, 9);
    expect(orbitPose(eye, target).azimuth).toBeCloseTo(350 - 360, 7);
  });

  it('zooms along the line of sight within its limits', () => {
    const target: Vec3 = [0, 0, 0];
    const eye = zoomEye([0, 3, 4], target, 2, zoomLimits(1, 0.4, 45, 1), 1);
    expect(eye[0]).toBeCloseTo(0, 12);
    expect(eye[1]).toBeCloseTo(6, 12);
    expect(eye[2]).toBeCloseTo(8, 12);
    expect(length(zoomEye([0, 3, 4], target, 1e-9, zoomLimits(1, 0.4, 45, 1), 1))).toBeCloseTo(1.05 * 1.4, 12);
  });

  it('pans eye and target together across the view, keeping the target near the torus', () => {
    const view = { eye: [0, 0, 5] as const, target: [0, 0, 0] as const };
    const moved = panView(view, 0.3, -0.2, 2);
    expect(moved.target).toEqual([expect.closeTo(0.3, 12), expect.closeTo(-0.2, 12), expect.closeTo(0, 12)]);
    expect(sub(moved.eye, moved.target)).toEqual([expect.closeTo(0, 12), expect.closeTo(0, 12), expect.closeTo(5, 12)]);
    expect(length(panView(view, 40, 30, 2).target)).toBeCloseTo(2, 12);
    expect(unitsPerPixel(view, 90, 500)).toBeCloseTo(10 / 500, 12);
  });
});

describe('fitted eye', () => {
  it('stays within the contract coordinate range however far the fit would go', async () => {
    const { fittedEye } = await import('../../../src/scene/camera');
    const far = fittedEye([0, 0, 0], [0, 0.55, 1], 340, 0.01, 1);
    expect(Math.max(...far.map(Math.abs))).toBeLessThanOrEqual(1e6);
    const edge = fittedEye([0, 0, 1e6], [0, 0.55, 1], 1.4, 45, 1);
    expect(Math.max(...edge.map(Math.abs))).toBeLessThanOrEqual(1e6);
    expect(edge[2]).toBeLessThan(1e6);
    const near = fittedEye([0, 0, 0], [0, 0.55, 1], 1.4, 45, 1);
    expect(length(near)).toBeCloseTo((1.4 * 1.12) / Math.sin(Math.PI / 8), 9);
  });
});

// The camera Size R fixed backs off along its line of sight just enough for a thicker tube's
// bounding sphere to stay in the picture, and only when the torus was in it before.

import { describe, expect, it } from 'vitest';
import { angleDegrees, sub, type Vec3 } from '../../../src/math/vec3';
import { fittedEye } from '../../../src/scene/camera';
import { DEFAULT_VIEW_DIRECTION } from '../../../src/scene/state';
import { backedOffEye, backOffFor, SizeCamera } from '../../../src/ui/size-camera';

const target: Vec3 = [0, 0, 0];
const FOV = 45;

describe('backedOffEye', () => {
  for (const aspect of [944 / 750, 390 / 736, 2]) {
    it(`keeps a tube of r/R 0.95 in the picture from the fitted view, aspect ${aspect.toFixed(2)}`, () => {
      const eye = fittedEye(target, DEFAULT_VIEW_DIRECTION, 1.4, FOV, aspect);
      expect(backOffFor(eye, target, FOV, aspect, 1.4)).toBeLessThanOrEqual(0);
      const backed = backedOffEye(eye, target, FOV, aspect, 1.4, 1.95)!;
      expect(backed).not.toBeNull();
      // Just enough: inside, by no more than rounding.
      const slack = backOffFor(backed, target, FOV, aspect, 1.95);
      expect(slack).toBeLessThanOrEqual(0);
      expect(slack).toBeGreaterThan(-1e-6);
      // Along the line of sight.
      expect(angleDegrees(sub(backed, target), sub(eye, target))).toBeLessThan(1e-6);
    });
  }

  it('leaves the eye where the torus was not wholly in the picture, or still is', () => {
    const near: Vec3 = [0, 0.5, 1.6];
    expect(backedOffEye(near, target, FOV, 1.3, 1.4, 1.95)).toBeNull();
    const far: Vec3 = [0, 5, 9];
    expect(backedOffEye(far, target, FOV, 1.3, 1.4, 1.95)).toBeNull();
  });
});

describe('SizeCamera', () => {
  it('owns only the eye Size R fixed', () => {
    const camera = new SizeCamera();
    expect(camera.owns([0, 1, 2])).toBe(false);
    camera.fix('0,1,2');
    expect(camera.owns([0, 1, 2])).toBe(true);
    expect(camera.owns([0, 1, 3])).toBe(false);
    expect(camera.owns(null)).toBe(false);
  });
});

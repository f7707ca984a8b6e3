// Zoom limits against the float64 reference tracer: zoomed all the way in, the eye is outside the
// torus in every pose; zoomed all the way out, the torus still covers at least 1 % of the picture
// from any side; the fitted view fills the picture at any field of view. Seeded random cases.

import { describe, expect, it } from 'vitest';
import { referenceCamera, sphereTrace, torusDistance } from '../../oracles/reference-tracer';
import { apply, transpose, worldFromObject } from '../../../src/math/rotation';
import { length, scale, type Vec3 } from '../../../src/math/vec3';
import { fittedDistance, fittedEye } from '../../../src/scene/camera';
import { MIN_COVERAGE, NEAR_MARGIN, zoomEye, zoomLimits } from '../../../src/scene/zoom-limits';
import { logUniform, seededRandom, uniform, unitVector } from '../../support/random';

interface Shot {
  readonly R: number;
  readonly r: number;
  readonly eye: Vec3;
  readonly target: Vec3;
  readonly fov: number;
  readonly tilt: number;
  readonly spin: number;
  readonly width: number;
  readonly height: number;
}

/** Fraction of the pixel centres whose rays hit the torus. */
function coverage(shot: Shot): number {
  const camera = referenceCamera({ ...shot, majorRadius: shot.R, minorRadius: shot.r });
  let hits = 0;
  for (let j = 0; j < shot.height; j++) {
    for (let i = 0; i < shot.width; i++) {
      const ray = camera.ray(i, j);
      if (sphereTrace(ray.origin, ray.dir, shot.r / shot.R).t !== null) hits++;
    }
  }
  return hits / (shot.width * shot.height);
}

const SIZES: [number, number][] = [
  [160, 100],
  [60, 130],
  [120, 120],
];

describe('zoom limits', () => {
  it('stop zooming in outside the torus, whatever its pose (200 seeded cases)', () => {
    const random = seededRandom(1301);
    for (let k = 0; k < 200; k++) {
      const R = logUniform(random, 0.01, 100);
      const r = R * uniform(random, 0.002, 0.95);
      const target = scale(unitVector(random), uniform(random, 0, R + r));
      const eye: Vec3 = scale(unitVector(random), uniform(random, 2, 50) * (R + r));
      const limits = zoomLimits(R, r, 45, 1.5);
      const near = zoomEye(eye, target, 1e-9, limits, R);
      expect(length(near), `seed 1301 case ${k}`).toBeGreaterThanOrEqual(NEAR_MARGIN * (R + r) * (1 - 1e-9));
      for (let pose = 0; pose < 20; pose++) {
        const objectFromWorld = transpose(worldFromObject(uniform(random, -180, 180), uniform(random, -180, 180)));
        const inObject = scale(apply(objectFromWorld, near), 1 / R);
        expect(torusDistance(inObject, r / R), `seed 1301 case ${k} pose ${pose}`).toBeGreaterThan(0);
      }
    }
  });

  it('stop zooming out while the torus covers at least 1 % of the picture (48 seeded cases)', () => {
    const random = seededRandom(1302);
    for (let k = 0; k < 48; k++) {
      const R = logUniform(random, 0.1, 10);
      const r = R * logUniform(random, 0.05, 0.95);
      const [width, height] = SIZES[k % SIZES.length]!;
      const fov = uniform(random, 20, 90);
      const limits = zoomLimits(R, r, fov, width / height);
      const start: Vec3 = scale(unitVector(random), (limits.near + limits.far) / 2);
      const eye = zoomEye(start, [0, 0, 0], 1e9, limits, R);
      expect(length(eye)).toBeCloseTo(limits.far, 6);
      const shot = {
        R,
        r,
        eye,
        target: [0, 0, 0] as Vec3,
        fov,
        tilt: uniform(random, -90, 90),
        spin: 0,
        width,
        height,
      };
      expect(coverage(shot), `seed 1302 case ${k}: ${JSON.stringify(shot)}`).toBeGreaterThanOrEqual(MIN_COVERAGE);
    }
  });

  it('is edge-on that the torus covers least, so the far limit holds from every side', () => {
    const R = 1;
    const r = 0.3;
    const limits = zoomLimits(R, r, 45, 1.6);
    const shot = (tilt: number) =>
      coverage({ R, r, eye: [0, 0, limits.far], target: [0, 0, 0], fov: 45, tilt, spin: 0, width: 160, height: 100 });
    const edgeOn = shot(0);
    expect(edgeOn).toBeGreaterThanOrEqual(MIN_COVERAGE);
    for (const tilt of [15, 30, 45, 60, 75, 90]) expect(shot(tilt)).toBeGreaterThanOrEqual(edgeOn);
  });

  it('keep the line of sight, and never pull back an eye a link put beyond them', () => {
    const limits = zoomLimits(1, 0.4, 45, 1.6);
    const eye = zoomEye([0, 3, 4], [0, 0, 0], 1.5, limits, 1);
    expect(eye[0]).toBeCloseTo(0, 12);
    expect(eye[1] / 1.5).toBeCloseTo(3, 12);
    expect(eye[2] / 1.5).toBeCloseTo(4, 12);
    const far: Vec3 = [0, 0, 10 * limits.far];
    expect(zoomEye(far, [0, 0, 0], 2, limits, 1)).toEqual(far);
    expect(length(zoomEye(far, [0, 0, 0], 0.5, limits, 1))).toBeCloseTo(5 * limits.far, 9);
  });

  it('never come nearer than the fitted view, for a tube too thin to cover 1 % even then', () => {
    const limits = zoomLimits(1, 0.002, 45, 1.6);
    expect(limits.far).toBeCloseTo(fittedDistance(1.002, 45, 1.6), 12);
  });
});

describe('fitted view', () => {
  it('spans the same share of the picture with the bounding sphere at every field of view', () => {
    const spans = [1, 10, 45, 120, 170].map((fov) => {
      const distance = length(fittedEye([0, 0, 0], [0, 0.55, 1], 1.4, fov, 1.6));
      return Math.tan(Math.asin(1.4 / distance)) / Math.tan((fov * Math.PI) / 360);
    });
    for (const span of spans) expect(span).toBeCloseTo(spans[0]!, 12);
  });

  it('keeps the torus large up to a 120° field of view', () => {
    for (const fov of [10, 45, 120]) {
      const eye = fittedEye([0, 0, 0], [0, 0.55, 1], 1.4, fov, 1.6);
      const shot = { R: 1, r: 0.4, eye, target: [0, 0, 0] as Vec3, fov, tilt: 28, spin: 20, width: 160, height: 100 };
      expect(coverage(shot), `fov ${fov}`).toBeGreaterThan(0.14);
    }
  });
});

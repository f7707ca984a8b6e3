// Texture angles: the float32 twin recovers phi and theta of points built from known angles,
// and u, v follow the contract's fract(angle / 2π) with no jump other than the wrap; the whole
// family's parametric points (a spindle's lemon included) get their parametric normal and angles,
// and the singular points a unit normal.

import { describe, expect, it } from 'vitest';
import { FLOAT32, FLOAT64 } from '../../oracles/arithmetic';
import { torusAngles, torusNormal, torusPoint, torusUv, torusUvChange } from '../../oracles/torus-surface';
import { referenceNormal } from '../../oracles/reference-tracer';
import { surfaceAngles, surfaceDistance } from '../../oracles/family-surface';
import { angleDegrees } from '../../../src/math/vec3';
import { logUniform, seededRandom, uniform } from '../../support/random';

const wrapped = (a: number, b: number) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

describe('torus angles', () => {
  it('recovers (phi, theta) of 5000 random surface points within 2e-6 rad in float32', () => {
    const random = seededRandom(7);
    let worst = 0;
    for (let k = 0; k < 5000; k++) {
      const rho = logUniform(random, 0.002, 0.95);
      const phi = uniform(random, -Math.PI, Math.PI);
      const theta = uniform(random, -Math.PI, Math.PI);
      const p = torusPoint(phi, theta, rho).map(Math.fround) as unknown as [number, number, number];
      const [phi32, theta32] = torusAngles(p, rho, FLOAT32);
      // theta's error scales with the float32 resolution of the point relative to the tube.
      worst = Math.max(worst, wrapped(phi32, phi), wrapped(theta32, theta) * rho);
    }
    expect(worst).toBeLessThan(2e-6);
  });

  it('maps angles to u, v in [0, 1) as in the contract', () => {
    const cases: [number, number, number, number][] = [
      [0, 0, 0, 0],
      [Math.PI / 2, Math.PI / 2, 0.25, 0.25],
      [-Math.PI / 2, -Math.PI / 2, 0.75, 0.75],
      [Math.PI, -Math.PI, 0.5, 0.5],
    ];
    for (const [phi, theta, u, v] of cases) {
      const [u64, v64] = torusUv([phi, theta], FLOAT64);
      expect(u64).toBeCloseTo(u, 12);
      expect(v64).toBeCloseTo(v, 12);
      const [u32, v32] = torusUv([phi, theta], FLOAT32);
      expect(u32).toBeGreaterThanOrEqual(0);
      expect(u32).toBeLessThanOrEqual(1);
      expect(Math.min(Math.abs(u32 - u), 1 - Math.abs(u32 - u))).toBeLessThan(1e-6);
      expect(Math.min(Math.abs(v32 - v), 1 - Math.abs(v32 - v))).toBeLessThan(1e-6);
    }
  });

  it('puts theta = 0 on the outer equator and phi = 0 on +X', () => {
    expect(torusAngles([1.3, 0, 0], 0.3, FLOAT64)).toEqual([0, 0]);
    expect(torusAngles([0, 0.3, 1], 0.3, FLOAT64)).toEqual([Math.PI / 2, Math.PI / 2]);
  });

  it('gives the outward normal of points built from known angles', () => {
    const random = seededRandom(11);
    for (let k = 0; k < 2000; k++) {
      const rho = logUniform(random, 0.002, 0.95);
      const phi = uniform(random, -Math.PI, Math.PI);
      const theta = uniform(random, -Math.PI, Math.PI);
      const p = torusPoint(phi, theta, rho);
      const exact: [number, number, number] = [
        Math.cos(theta) * Math.cos(phi),
        Math.sin(theta),
        Math.cos(theta) * Math.sin(phi),
      ];
      expect(angleDegrees(referenceNormal(p, rho), exact)).toBeLessThan(1e-9);
      const p32 = p.map(Math.fround) as unknown as [number, number, number];
      expect(angleDegrees(torusNormal(p32, rho, FLOAT32), exact)).toBeLessThan(0.01);
    }
  });
});

describe('the whole family: horn and spindle tori', () => {
  it('gives every parametric point, lemon included, its parametric normal and angles', () => {
    const random = seededRandom(17);
    let lemon = 0;
    for (let k = 0; k < 4000; k++) {
      const rho = random() < 0.2 ? 1 : logUniform(random, 0.9, 3);
      const phi = uniform(random, -Math.PI, Math.PI);
      const theta = uniform(random, -Math.PI, Math.PI);
      const p = torusPoint(phi, theta, rho);
      const s = Math.hypot(p[0], p[2]);
      // Within 1e-3·r of the axis the parametric point is next to a singular point.
      if (s < 1e-3 * rho) continue;
      expect(surfaceDistance(p, rho)).toBeLessThan(1e-12);
      const exact: [number, number, number] = [
        Math.cos(theta) * Math.cos(phi),
        Math.sin(theta),
        Math.cos(theta) * Math.sin(phi),
      ];
      const inLemon = 1 + rho * Math.cos(theta) < 0;
      if (inLemon) lemon++;
      expect(angleDegrees(referenceNormal(p, rho), exact), `rho ${rho} theta ${theta}`).toBeLessThan(1e-6);
      const p32 = p.map(Math.fround) as unknown as [number, number, number];
      expect(angleDegrees(torusNormal(p32, rho, FLOAT32), exact), `rho ${rho} theta ${theta}`).toBeLessThan(0.05);
      for (const [a, b] of [surfaceAngles(p, rho), torusAngles(p32, rho, FLOAT32)]) {
        expect(wrapped(a ?? 0, phi) + wrapped(b ?? 0, theta), `rho ${rho} theta ${theta}`).toBeLessThan(1e-3 / s);
      }
    }
    expect(lemon).toBeGreaterThan(300);
  });

  it('gives the singular points a unit normal, never a NaN', () => {
    for (const rho of [1, 1.0001, 1.5, 3]) {
      const y = Math.sqrt(rho * rho - 1);
      for (const p of [
        [0, 0, 0],
        [0, y, 0],
        [0, -y, 0],
      ] as [number, number, number][]) {
        for (const A of [FLOAT32, FLOAT64]) {
          const n = torusNormal(p, rho, A);
          expect(Math.hypot(...n)).toBeCloseTo(1, 6);
          expect(torusAngles(p, rho, A).every(Number.isFinite)).toBe(true);
          expect(torusUvChange(p, [1e-3, 1e-3, 1e-3], rho, A).every(Number.isFinite)).toBe(true);
        }
      }
    }
  });
});

describe('torus uv derivatives', () => {
  it('match central differences of the angles, also across the wrap lines', () => {
    const random = seededRandom(13);
    for (let k = 0; k < 2000; k++) {
      const rho = logUniform(random, 0.002, 3);
      // A quarter of the points sit on a wrap line (phi = 0 or theta = 0), where u or v jumps.
      const onSeam = random() < 0.25;
      const phi = onSeam && random() < 0.5 ? 0 : uniform(random, -Math.PI, Math.PI);
      const theta = onSeam && phi !== 0 ? 0 : uniform(random, -Math.PI, Math.PI);
      const p = torusPoint(phi, theta, rho);
      const step = 1e-6 * rho;
      const direction: [number, number, number] = [
        uniform(random, -1, 1),
        uniform(random, -1, 1),
        uniform(random, -1, 1),
      ];
      const dp = direction.map((c) => c * step) as unknown as [number, number, number];
      const plus = torusAngles([p[0] + dp[0], p[1] + dp[1], p[2] + dp[2]], rho, FLOAT64);
      const minus = torusAngles([p[0] - dp[0], p[1] - dp[1], p[2] - dp[2]], rho, FLOAT64);
      const wrap = (a: number) => Math.atan2(Math.sin(a), Math.cos(a));
      const numeric = [wrap(plus[0] - minus[0]) / (4 * Math.PI), wrap(plus[1] - minus[1]) / (4 * Math.PI)];
      const analytic = torusUvChange(p, dp, rho, FLOAT64);
      const scale = Math.max(Math.abs(numeric[0] ?? 0), Math.abs(numeric[1] ?? 0), 1e-12);
      expect(Math.abs(analytic[0] - (numeric[0] ?? 0)) / scale).toBeLessThan(1e-4);
      expect(Math.abs(analytic[1] - (numeric[1] ?? 0)) / scale).toBeLessThan(1e-4);
    }
  });
});

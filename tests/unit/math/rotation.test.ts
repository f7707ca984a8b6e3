// The torus pose: spun about the world's vertical, p_world = Ry(spin) · Rx(tilt) · p_object; spun
// about its own axis, p_world = Rx(tilt) · Ry(spin) · p_object, whose axis then stays put.

import { describe, expect, it } from 'vitest';
import { apply, worldFromObject } from '../../../src/math/rotation';
import type { Vec3 } from '../../../src/math/vec3';
import { seededRandom, uniform } from '../../support/random';

const DEG = Math.PI / 180;

/** The contract's rotations written out by hand: Rx turns +Y towards +Z, Ry turns +Z towards +X. */
const rx = (a: number, [x, y, z]: Vec3): Vec3 => [
  x,
  y * Math.cos(a) - z * Math.sin(a),
  y * Math.sin(a) + z * Math.cos(a),
];
const ry = (a: number, [x, y, z]: Vec3): Vec3 => [
  x * Math.cos(a) + z * Math.sin(a),
  y,
  -x * Math.sin(a) + z * Math.cos(a),
];

describe('worldFromObject', () => {
  it('composes the rotations in the order of each spin axis (200 seeded poses and points)', () => {
    const random = seededRandom(11);
    for (let k = 0; k < 200; k++) {
      const tilt = uniform(random, -360, 360);
      const spin = uniform(random, -360, 360);
      const p: Vec3 = [uniform(random, -2, 2), uniform(random, -2, 2), uniform(random, -2, 2)];
      const world = apply(worldFromObject(tilt, spin, 'world'), p);
      const torus = apply(worldFromObject(tilt, spin, 'torus'), p);
      const wantWorld = ry(spin * DEG, rx(tilt * DEG, p));
      const wantTorus = rx(tilt * DEG, ry(spin * DEG, p));
      for (let i = 0; i < 3; i++) {
        expect(world[i], `seed 11 case ${k}`).toBeCloseTo(wantWorld[i] ?? 0, 12);
        expect(torus[i], `seed 11 case ${k}`).toBeCloseTo(wantTorus[i] ?? 0, 12);
      }
    }
  });

  it('keeps the axis of a torus spun about its own axis where its tilt put it', () => {
    const axis = (spin: number) => apply(worldFromObject(28, spin, 'torus'), [0, 1, 0]);
    for (const spin of [0, 45, 90, 200]) {
      const a = axis(spin);
      const b = axis(0);
      for (let i = 0; i < 3; i++) expect(a[i]).toBeCloseTo(b[i] ?? 0, 12);
    }
    expect(apply(worldFromObject(28, 90, 'world'), [0, 1, 0])[0]).toBeCloseTo(Math.sin(28 * DEG), 12);
  });

  it('is the vertical spin when no axis is named', () => {
    expect(worldFromObject(30, 40)).toEqual(worldFromObject(30, 40, 'world'));
  });
});

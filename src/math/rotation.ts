// Row-major 3×3 rotation matrices for the torus pose, angles in degrees, right-handed (Rx turns +Y
// towards +Z, Ry turns +Z towards +X). Spun about the world's vertical, p_world = Ry(spin) · Rx(tilt)
// · p_object (a tilted torus precesses); spun about its own axis, p_world = Rx(tilt) · Ry(spin) · p_object.

import type { Vec3 } from './vec3';

export type Mat3 = readonly [Vec3, Vec3, Vec3];

const DEG = Math.PI / 180;

export function rotationX(degrees: number): Mat3 {
  const c = Math.cos(degrees * DEG);
  const s = Math.sin(degrees * DEG);
  return [
    [1, 0, 0],
    [0, c, -s],
    [0, s, c],
  ];
}

export function rotationY(degrees: number): Mat3 {
  const c = Math.cos(degrees * DEG);
  const s = Math.sin(degrees * DEG);
  return [
    [c, 0, s],
    [0, 1, 0],
    [-s, 0, c],
  ];
}

export function multiply(a: Mat3, b: Mat3): Mat3 {
  const row = (i: 0 | 1 | 2): Vec3 => [
    a[i][0] * b[0][0] + a[i][1] * b[1][0] + a[i][2] * b[2][0],
    a[i][0] * b[0][1] + a[i][1] * b[1][1] + a[i][2] * b[2][1],
    a[i][0] * b[0][2] + a[i][1] * b[1][2] + a[i][2] * b[2][2],
  ];
  return [row(0), row(1), row(2)];
}

export function transpose(m: Mat3): Mat3 {
  return [
    [m[0][0], m[1][0], m[2][0]],
    [m[0][1], m[1][1], m[2][1]],
    [m[0][2], m[1][2], m[2][2]],
  ];
}

export function apply(m: Mat3, v: Vec3): Vec3 {
  return [
    m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
    m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
    m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
  ];
}

/** The axis the spin turns about: the torus's own (+Y of the object) or the world's vertical. */
export const SPIN_AXES = ['torus', 'world'] as const;
export type SpinAxis = (typeof SPIN_AXES)[number];

/** The torus pose of the contract: world from object. */
export function worldFromObject(tiltDegrees: number, spinDegrees: number, axis: SpinAxis = 'world'): Mat3 {
  return axis === 'world'
    ? multiply(rotationY(spinDegrees), rotationX(tiltDegrees))
    : multiply(rotationX(tiltDegrees), rotationY(spinDegrees));
}

// Colour encoding on the CPU, in double precision: the IEC 61966-2-1 sRGB transfer function, the
// same curve shaders/shading.wgsl applies per pixel.

import type { Vec3 } from '../math/vec3';

export function encodeSrgb(linear: number): number {
  const c = Math.min(1, Math.max(0, linear));
  return c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055;
}

export function encodeSrgbColour(linear: Vec3): Vec3 {
  return [encodeSrgb(linear[0]), encodeSrgb(linear[1]), encodeSrgb(linear[2])];
}

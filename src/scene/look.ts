// Look of the scene that the URL does not set: colours, ambient level, texture repeats.
// Colours are linear RGB.

import type { Vec3 } from '../math/vec3';

export const ALBEDO: Vec3 = [0.58, 0.34, 0.16];
export const BACKGROUND: Vec3 = [0.01, 0.012, 0.018];
export const AMBIENT = 0.16;

/** Repeats around the tube; around the axis they follow R/r so that squares stay square. */
export const REPEAT_AROUND_TUBE = 1;

/** Whole repeat counts (u around the axis, v around the tube) for a torus of radii R, r. */
export function textureRepeat(majorRadius: number, minorRadius: number): [number, number] {
  return [Math.max(1, Math.round((REPEAT_AROUND_TUBE * majorRadius) / minorRadius)), REPEAT_AROUND_TUBE];
}

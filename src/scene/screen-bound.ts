// Conservative screen rectangle of the torus, in double precision: the pixels whose centre rays
// can hit it. The torus lies inside a cylinder (radius R + r, half-height r, along its axis),
// which lies inside a prism on a circumscribed polygon; with every prism corner in front of the
// eye, the torus projects inside the box of the projected corners. Pixels outside need no ray:
// the pass clears them to the miss colour and the fragment shader never runs there.

import type { Mat3 } from '../math/rotation';
import { apply } from '../math/rotation';
import { dot, sub, type Vec3 } from '../math/vec3';
import type { CameraBasis } from './camera';

export interface PixelRect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

const POLYGON_SIDES = 32;
/** Pixels added on every side, for float32 rounding of the shader's rays. */
const MARGIN = 2;

export function torusScreenRect(
  basis: CameraBasis,
  eye: Vec3,
  worldFromObject: Mat3,
  majorRadius: number,
  minorRadius: number,
  fovDegrees: number,
  width: number,
  height: number,
): PixelRect {
  const full: PixelRect = { x: 0, y: 0, width, height };
  const tanHalfY = Math.tan((fovDegrees * Math.PI) / 360);
  const tanHalfX = tanHalfY * (width / height);
  const corner = (majorRadius + minorRadius) / Math.cos(Math.PI / POLYGON_SIDES);
  let minI = Number.POSITIVE_INFINITY;
  let maxI = Number.NEGATIVE_INFINITY;
  let minJ = Number.POSITIVE_INFINITY;
  let maxJ = Number.NEGATIVE_INFINITY;
  for (let k = 0; k < POLYGON_SIDES; k++) {
    const angle = (2 * Math.PI * k) / POLYGON_SIDES;
    for (const y of [-minorRadius, minorRadius]) {
      const world = apply(worldFromObject, [corner * Math.cos(angle), y, corner * Math.sin(angle)]);
      const relative = sub(world, eye);
      const z = dot(relative, basis.forward);
      // A corner at or behind the eye plane: the projection is unbounded, trace everything.
      if (!(z > 1e-9 * Math.hypot(...relative))) return full;
      const i = ((dot(relative, basis.right) / z / tanHalfX + 1) * width) / 2 - 0.5;
      const j = ((1 - dot(relative, basis.up) / z / tanHalfY) * height) / 2 - 0.5;
      minI = Math.min(minI, i);
      maxI = Math.max(maxI, i);
      minJ = Math.min(minJ, j);
      maxJ = Math.max(maxJ, j);
    }
  }
  const x0 = Math.max(0, Math.floor(minI) - MARGIN);
  const x1 = Math.min(width, Math.ceil(maxI) + 1 + MARGIN);
  const y0 = Math.max(0, Math.floor(minJ) - MARGIN);
  const y1 = Math.min(height, Math.ceil(maxJ) + 1 + MARGIN);
  return { x: x0, y: y0, width: Math.max(0, x1 - x0), height: Math.max(0, y1 - y0) };
}

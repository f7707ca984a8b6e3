// The camera of the solver twin tests: a VIEWPORT-pixel picture of a torus in its own frame
// (R = 1, no pose), the ray through one pixel centre as the shader builds it in arithmetic A, and
// the same ray's float64 direction for the reference.

import type { Arithmetic } from '../../oracles/arithmetic';
import { primaryRay, type TraceRay } from '../../oracles/torus-quartic';
import type { Vec3 } from '../../../src/math/vec3';
import { cameraBasis, primaryRayDir, traceFrame } from '../../../src/scene/camera';

export const IDENTITY = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
] as const;

export const VIEWPORT: [number, number] = [64, 48];

export interface PixelCamera {
  readonly eye: Vec3;
  readonly target: Vec3;
  /** Vertical field of view, degrees. */
  readonly fov: number;
  readonly pixel: readonly [number, number];
}

/** The twin's ray through the pixel's centre, its camera values rounded to A as the uniforms are. */
export function twinRay(c: PixelCamera, A: Arithmetic): TraceRay {
  const frame = traceFrame(cameraBasis(c.eye, c.target), c.eye, IDENTITY, 1, c.fov, VIEWPORT[0] / VIEWPORT[1]);
  const f = (v: Vec3): Vec3 => v.map(A.round) as unknown as Vec3;
  return primaryRay(
    [c.pixel[0] + 0.5, c.pixel[1] + 0.5],
    VIEWPORT,
    [A.round(frame.tanHalfFovX), A.round(frame.tanHalfFovY)],
    f(frame.right),
    f(frame.up),
    f(frame.forward),
    f(frame.centreInCamera),
    A,
  );
}

/** The pixel's ray direction in float64, as the contract defines it. */
export function referenceDir(c: PixelCamera): Vec3 {
  return primaryRayDir(cameraBasis(c.eye, c.target), c.pixel[0], c.pixel[1], VIEWPORT[0], VIEWPORT[1], c.fov);
}

// Pinhole camera of the scene contract, built in double precision: the world-space basis, the
// primary ray of a pixel centre, the default framing, and the frame the shader traces in (the
// torus's own frame, scaled so that R = 1, with the torus centre given relative to the eye).

import { apply, transpose, type Mat3 } from '../math/rotation';
import { cross, dot, length, normalize, scale, sub, add, type Vec3 } from '../math/vec3';
import { MAX_COORDINATE } from './state';

export interface CameraBasis {
  readonly forward: Vec3;
  readonly right: Vec3;
  readonly up: Vec3;
}

/** Contract basis: `right = normalize(cross(f, +Y))`, or +X when looking straight up or down. */
export function cameraBasis(eye: Vec3, target: Vec3): CameraBasis {
  const forward = normalize(sub(target, eye));
  const side = cross(forward, [0, 1, 0]);
  const right = length(side) < 1e-6 ? ([1, 0, 0] as Vec3) : normalize(side);
  return { forward, right, up: cross(right, forward) };
}

/** Screen offsets `(sx, sy)` of pixel `(i, j)`'s centre, `i` from the left, `j` from the top. */
export function screenOffset(
  i: number,
  j: number,
  width: number,
  height: number,
  fovDegrees: number,
): [number, number] {
  const tanHalf = Math.tan((fovDegrees * Math.PI) / 360);
  return [((2 * (i + 0.5)) / width - 1) * tanHalf * (width / height), (1 - (2 * (j + 0.5)) / height) * tanHalf];
}

/** Unit world direction of the primary ray through pixel `(i, j)`'s centre. */
export function primaryRayDir(
  basis: CameraBasis,
  i: number,
  j: number,
  width: number,
  height: number,
  fovDegrees: number,
): Vec3 {
  const [sx, sy] = screenOffset(i, j, width, height, fovDegrees);
  return normalize(add(basis.forward, add(scale(basis.right, sx), scale(basis.up, sy))));
}

/**
 * How much of the picture's half-height (or half-width, whichever is smaller) the torus's bounding
 * sphere spans in the fitted view, measured on the image plane: the default framing (a margin of
 * 1.12 around the sphere at a 45° field of view), kept for every field of view. Measured as an angle
 * instead, a wide field of view would leave the torus a speck in the middle of the picture.
 */
const FIT_FILL = Math.tan(Math.asin(Math.sin(Math.PI / 8) / 1.12)) / Math.tan(Math.PI / 8);

/** How far from `from` along unit `dir` a point stays within the coordinate box |·| ≤ limit. */
function reachInBox(from: Vec3, dir: Vec3, limit: number): number {
  let reach = Number.POSITIVE_INFINITY;
  for (const k of [0, 1, 2] as const) {
    if (dir[k] > 0) reach = Math.min(reach, (limit - from[k]) / dir[k]);
    if (dir[k] < 0) reach = Math.min(reach, (-limit - from[k]) / dir[k]);
  }
  return Math.max(0, reach);
}

/**
 * Distance from which a sphere of radius `outerRadius` fills FIT_FILL of the picture's smaller
 * half-extent: the sphere's angular radius theta has tan(theta) = FIT_FILL · tan(half fov).
 */
export function fittedDistance(outerRadius: number, fovDegrees: number, aspect: number): number {
  const tanHalfY = Math.tan((fovDegrees * Math.PI) / 360);
  const tanHalf = Math.min(tanHalfY, tanHalfY * aspect);
  return outerRadius / Math.sin(Math.atan(FIT_FILL * tanHalf));
}

/**
 * Eye that frames a torus of outer radius `R + r` around `target` from `direction`, kept within
 * the contract's coordinate range (|·| ≤ 1e6): where the fit would go beyond it, the eye stops
 * at the edge (from the opposite side if the target sits on that edge).
 */
export function fittedEye(
  target: Vec3,
  direction: Vec3,
  outerRadius: number,
  fovDegrees: number,
  aspect: number,
): Vec3 {
  const distance = fittedDistance(outerRadius, fovDegrees, aspect);
  let dir = normalize(direction);
  let reach = reachInBox(target, dir, MAX_COORDINATE);
  const back = reachInBox(target, scale(dir, -1), MAX_COORDINATE);
  if (reach < distance && back > reach) {
    dir = scale(dir, -1);
    reach = back;
  }
  // At the edge, rounding may carry a coordinate an ulp past it.
  const eye = add(target, scale(dir, Math.min(distance, reach)));
  return eye.map((c) => Math.min(MAX_COORDINATE, Math.max(-MAX_COORDINATE, c))) as unknown as Vec3;
}

/** What the shader needs to build a pixel's ray in the torus frame (R = 1 units). */
export interface TraceFrame {
  readonly right: Vec3;
  readonly up: Vec3;
  readonly forward: Vec3;
  /** Torus centre minus eye, as components along (forward, right, up). */
  readonly centreInCamera: Vec3;
  /** Eye position in the torus frame. */
  readonly eyeInObject: Vec3;
  readonly tanHalfFovX: number;
  readonly tanHalfFovY: number;
}

/**
 * Re-expresses the camera in the torus frame: `objectFromWorld` is the inverse pose, positions are
 * divided by R. The centre's components let the shader start each ray near the torus without
 * the cancellation of subtracting two far-away points in float32.
 */
export function traceFrame(
  basis: CameraBasis,
  eye: Vec3,
  worldFromObject: Mat3,
  majorRadius: number,
  fovDegrees: number,
  aspect: number,
): TraceFrame {
  const objectFromWorld = transpose(worldFromObject);
  const forward = apply(objectFromWorld, basis.forward);
  const right = apply(objectFromWorld, basis.right);
  const up = apply(objectFromWorld, basis.up);
  const eyeInObject = scale(apply(objectFromWorld, eye), 1 / majorRadius);
  const centre = scale(eyeInObject, -1);
  const tanHalfFovY = Math.tan((fovDegrees * Math.PI) / 360);
  return {
    right,
    up,
    forward,
    centreInCamera: [dot(centre, forward), dot(centre, right), dot(centre, up)],
    eyeInObject,
    tanHalfFovX: tanHalfFovY * aspect,
    tanHalfFovY,
  };
}

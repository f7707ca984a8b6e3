// The ray through one pixel centre in double precision, as the contract defines it: in world space
// from the eye, and in the torus's own frame (R = 1) re-origined at its closest approach to the
// centre, where F along it is the depressed quartic t⁴ + A t² + B t + C (shaders/torus-quartic.wgsl).
// The ray inspector's reference; t = tMin is the eye, and world distance = (t - tMin)·R.

import type { QuarticCoefficients } from './depressed-quartic';
import { apply, transpose, worldFromObject, type Mat3 } from '../../math/rotation';
import { dot, scale, sub, type Vec3 } from '../../math/vec3';
import { cameraBasis, primaryRayDir } from '../../scene/camera';
import { resolveEye } from '../../scene/frame-values';
import { poseAt, type SceneState } from '../../scene/state';

export interface PixelRay {
  readonly eye: Vec3;
  /** Unit, world space. */
  readonly direction: Vec3;
  readonly worldFromObject: Mat3;
  /** Closest approach to the centre in the R = 1 frame; the ray is origin + t·directionInObject. */
  readonly origin: Vec3;
  readonly directionInObject: Vec3;
  /** The eye's parameter. */
  readonly tMin: number;
  /** r / R, and R. */
  readonly rho: number;
  readonly majorRadius: number;
  readonly coefficients: QuarticCoefficients;
  /** Half the chord inside the bounding sphere |p| ≤ 1 + rho (0 when the ray misses it). */
  readonly halfChord: number;
}

/** The ray through the centre of drawing-buffer pixel (i, j) of a `width`×`height` picture. */
export function pixelRay(
  state: SceneState,
  seconds: number,
  width: number,
  height: number,
  i: number,
  j: number,
): PixelRay {
  const eye = resolveEye(state, width / height);
  const direction = primaryRayDir(cameraBasis(eye, state.target), i, j, width, height, state.fov);
  const pose = poseAt(state, seconds);
  const pose3 = worldFromObject(pose.tilt, pose.spin, state.spinAxis);
  const objectFromWorld = transpose(pose3);
  const start = scale(apply(objectFromWorld, eye), 1 / state.majorRadius);
  const dir = apply(objectFromWorld, direction);
  const along = dot(start, dir);
  const origin = sub(start, scale(dir, along));
  const rho = state.minorRadius / state.majorRadius;
  const m = dot(origin, origin);
  const k = m + 1 - rho * rho;
  const coefficients: QuarticCoefficients = [
    2 * k - 4 * (dir[0] * dir[0] + dir[2] * dir[2]),
    -8 * (origin[0] * dir[0] + origin[2] * dir[2]),
    k * k - 4 * (origin[0] * origin[0] + origin[2] * origin[2]),
  ];
  return {
    eye,
    direction,
    worldFromObject: pose3,
    origin,
    directionInObject: dir,
    tMin: along,
    rho,
    majorRadius: state.majorRadius,
    coefficients,
    halfChord: Math.sqrt(Math.max(0, (1 + rho) ** 2 - m)),
  };
}

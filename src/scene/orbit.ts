// Orbit-camera maths for the pointer and keyboard controls: the eye moves on a sphere around the
// target (azimuth about +Y, elevation from the horizontal plane), and panning slides eye and target
// together across the view. Zooming, with its limits, is in zoom-limits.ts.

import { add, fromAzimuthElevation, length, scale, sub, type Vec3 } from '../math/vec3';
import { cameraBasis } from './camera';

/** Elevation stops short of the poles, where the contract's camera basis flips. */
export const MAX_ELEVATION = 89;

export interface OrbitPose {
  readonly distance: number;
  /** Degrees about +Y, 0 looking from +Z. */
  readonly azimuth: number;
  /** Degrees above the target's horizontal plane. */
  readonly elevation: number;
}

export function orbitPose(eye: Vec3, target: Vec3): OrbitPose {
  const offset = sub(eye, target);
  const distance = length(offset);
  const azimuth = (Math.atan2(offset[0], offset[2]) * 180) / Math.PI;
  const elevation = (Math.asin(Math.max(-1, Math.min(1, offset[1] / distance))) * 180) / Math.PI;
  return { distance, azimuth, elevation };
}

export function eyeFromPose(target: Vec3, pose: OrbitPose): Vec3 {
  return add(target, scale(fromAzimuthElevation(pose.azimuth, pose.elevation), pose.distance));
}

/** Turns the eye about the target by the given degrees, keeping clear of the poles. */
export function orbitEye(eye: Vec3, target: Vec3, deltaAzimuth: number, deltaElevation: number): Vec3 {
  const pose = orbitPose(eye, target);
  const elevation = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, pose.elevation + deltaElevation));
  return eyeFromPose(target, { ...pose, azimuth: pose.azimuth + deltaAzimuth, elevation });
}

/** A camera: where the eye is and what it looks at. */
export interface View {
  readonly eye: Vec3;
  readonly target: Vec3;
}

/**
 * Slides eye and target together by (`right`, `up`) world units along the camera's right and up
 * axes, keeping the target within `reach` of the torus centre (the origin), so that the torus
 * stays in the picture however far one pans.
 */
export function panView(view: View, right: number, up: number, reach: number): View {
  const basis = cameraBasis(view.eye, view.target);
  let target = add(view.target, add(scale(basis.right, right), scale(basis.up, up)));
  const off = length(target);
  if (off > reach) target = scale(target, reach / off);
  return { eye: add(view.eye, sub(target, view.target)), target };
}

/** World units that one CSS pixel spans at the target's depth, for a picture `height` pixels tall. */
export function unitsPerPixel(view: View, fovDegrees: number, height: number): number {
  return (2 * length(sub(view.eye, view.target)) * Math.tan((fovDegrees * Math.PI) / 360)) / Math.max(1, height);
}

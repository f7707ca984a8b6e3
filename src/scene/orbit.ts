// Orbit-camera maths for the pointer controls: the eye moves on a sphere around the target
// (azimuth about +Y, elevation from the horizontal plane) and zooms along its line of sight.

import { add, fromAzimuthElevation, length, scale, sub, type Vec3 } from '../math/vec3';

/** Elevation stops short of the poles, where the contract's camera basis flips. */
export const MAX_ELEVATION = 89;
export const MIN_DISTANCE_RATIO = 1e-3;
export const MAX_DISTANCE_RATIO = 1e5;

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

/** Scales the eye's distance from the target by `factor`, within [1e-3, 1e5]·R. */
export function zoomEye(eye: Vec3, target: Vec3, factor: number, majorRadius: number): Vec3 {
  const offset = sub(eye, target);
  const distance = length(offset);
  const next = Math.max(
    MIN_DISTANCE_RATIO * majorRadius,
    Math.min(MAX_DISTANCE_RATIO * majorRadius, distance * factor),
  );
  return add(target, scale(offset, next / distance));
}

/** Keeps the framing when the torus changes size: the eye's distance scales with R + r. */
export function refitEye(eye: Vec3, target: Vec3, oldOuterRadius: number, newOuterRadius: number): Vec3 {
  return add(target, scale(sub(eye, target), newOuterRadius / oldOuterRadius));
}

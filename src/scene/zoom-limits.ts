// How near and how far the camera may zoom, as distances of the eye from the torus centre (the
// origin), and zooming along the line of sight within them. Near: outside the sphere of radius
// R + r, which holds the torus in every pose, so an animated tilt or spin never sweeps the surface
// over the eye. Far: the torus still covers MIN_COVERAGE of the picture seen from any side.

import { add, dot, length, scale, sub, type Vec3 } from '../math/vec3';
import { fittedDistance } from './camera';

/** Fraction of the picture the torus covers at least, at the far limit. */
export const MIN_COVERAGE = 0.01;
/** The coverage the far limit is computed for: above MIN_COVERAGE, for the perspective it leaves out. */
const COVERAGE_AIM = 1.25 * MIN_COVERAGE;
/** The near limit, as a multiple of R + r. */
export const NEAR_MARGIN = 1.05;
/** However the line of sight runs, the eye stays this far (× R) from the target. */
const MIN_TARGET_DISTANCE = 1e-3;

export interface ZoomLimits {
  /** Distances of the eye from the torus centre. */
  readonly near: number;
  readonly far: number;
}

/**
 * The limits for a torus of radii R, r seen with vertical field of view `fovDegrees` on a picture
 * of `aspect` = width / height. The far limit takes the torus's smallest outline, edge-on: a
 * stadium of area 4Rr + πr². At distance d the picture spans 4·d²·tan²(fov/2)·aspect there, so the
 * stadium covers the aimed fraction at d = sqrt(area / (aim · 4 tan² · aspect)). It is never nearer
 * than the fitted view (a tube so thin that it covers less even when fitted).
 */
export function zoomLimits(majorRadius: number, minorRadius: number, fovDegrees: number, aspect: number): ZoomLimits {
  const outer = majorRadius + minorRadius;
  const near = NEAR_MARGIN * outer;
  const edgeOn = 4 * majorRadius * minorRadius + Math.PI * minorRadius * minorRadius;
  const tanHalf = Math.tan((fovDegrees * Math.PI) / 360);
  const byCoverage = Math.sqrt(edgeOn / (COVERAGE_AIM * 4 * tanHalf * tanHalf * aspect));
  return { near, far: Math.max(byCoverage, fittedDistance(outer, fovDegrees, aspect), near) };
}

/**
 * How far from `target` along unit `dir` a point lies at `radius` from the origin: the larger
 * root s of |target + s·dir| = radius, or null where the line stays farther than that.
 */
function reachAlong(target: Vec3, dir: Vec3, radius: number): number | null {
  const b = dot(target, dir);
  const disc = b * b - dot(target, target) + radius * radius;
  return disc < 0 ? null : -b + Math.sqrt(disc);
}

/**
 * Scales the eye's distance from the target by `factor`, along the line of sight, so that the
 * eye's distance from the torus centre stays within `limits`. An eye already beyond a limit (from a
 * link) is not pulled back to it: zooming then only moves it towards the allowed range.
 */
export function zoomEye(eye: Vec3, target: Vec3, factor: number, limits: ZoomLimits, majorRadius: number): Vec3 {
  const offset = sub(eye, target);
  const distance = length(offset);
  const dir = scale(offset, 1 / distance);
  const floor = MIN_TARGET_DISTANCE * majorRadius;
  const nearAt = Math.max(floor, reachAlong(target, dir, limits.near) ?? floor);
  const farAt = reachAlong(target, dir, limits.far) ?? distance;
  const lower = Math.min(nearAt, distance);
  const upper = Math.max(farAt, distance);
  const next = Math.min(upper, Math.max(lower, distance * factor));
  return add(target, scale(dir, next));
}

// The camera Size R makes explicit. Size R fixes the camera in use so that R's effect shows (a
// refitted view would hide it); the tube slider must then not push a torus that was wholly in the
// picture out of it, as the fitted view would have refitted. So while the eye is still the one
// Size R fixed, a thicker tube backs the eye off along its line of sight just enough to keep the
// torus's bounding sphere (radius R + r, pose-independent) in the picture. An eye the user or a
// link placed is left alone.

import { cameraBasis } from '../scene/camera';
import { dot, scale, sub, type Vec3 } from '../math/vec3';

/**
 * How far the eye must move back along its line of sight for a sphere of `radius` about the
 * origin to lie inside the picture: with the sphere's centre at (x, y, z) in the camera's frame
 * and half-angles a of the picture, each side needs z·sin a − |side offset|·cos a ≥ radius.
 * Zero or less: it is inside already.
 */
export function backOffFor(eye: Vec3, target: Vec3, fovDegrees: number, aspect: number, radius: number): number {
  const basis = cameraBasis(eye, target);
  const centre = sub([0, 0, 0], eye);
  const z = dot(centre, basis.forward);
  const tanHalfY = Math.tan((fovDegrees * Math.PI) / 360);
  const halfAngles = [Math.atan(tanHalfY * aspect), Math.atan(tanHalfY)];
  const offsets = [Math.abs(dot(centre, basis.right)), Math.abs(dot(centre, basis.up))];
  let needed = Number.NEGATIVE_INFINITY;
  for (const [k, a] of halfAngles.entries()) {
    needed = Math.max(needed, (radius + (offsets[k] ?? 0) * Math.cos(a)) / Math.sin(a) - z);
  }
  return needed;
}

/** Backing off by this share of the distance more than needed keeps the sphere inside after rounding. */
const SLACK = 1e-9;

/**
 * The eye backed off along its line of sight so that the sphere of `after` stays in the picture,
 * if the sphere of `before` was in it and that of `after` is not; else null (the eye stays).
 */
export function backedOffEye(
  eye: Vec3,
  target: Vec3,
  fovDegrees: number,
  aspect: number,
  before: number,
  after: number,
): Vec3 | null {
  const distance = Math.hypot(...sub(target, eye));
  if (backOffFor(eye, target, fovDegrees, aspect, before) > SLACK * distance) return null;
  const needed = backOffFor(eye, target, fovDegrees, aspect, after);
  if (needed <= 0) return null;
  const forward = cameraBasis(eye, target).forward;
  return sub(eye, scale(forward, needed * (1 + SLACK) + SLACK * distance));
}

/** Remembers the eye Size R fixed, so that the tube slider knows whether it may back it off. */
export class SizeCamera {
  private fixed: string | null = null;

  /** Size R fixed the camera at `eye` (URL text). */
  fix(eye: string): string {
    this.fixed = eye;
    return eye;
  }

  /** Whether `eye` (the state's) is still the one Size R fixed. */
  owns(eye: Vec3 | null): boolean {
    return eye !== null && eye.join(',') === this.fixed;
  }
}

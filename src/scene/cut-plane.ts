// The cut (`cut=1`): the plane that contains the torus's axis and faces the eye, in the torus's
// own frame (axis +Y). The half of space on the eye's side of it is removed, so that what lies
// inside the tube (a spindle torus's lemon) shows; the cut face itself is never drawn.

import { length, normalize, type Vec3 } from '../math/vec3';

/** Below this fraction of the eye's distance from the centre, its projection counts as zero. */
const ON_AXIS = 1e-6;

/**
 * The unit normal n of the cut plane, horizontal in the torus frame: the kept half is
 * dot(p, n) ≤ 0. n is the eye's direction from the centre projected into the equator's plane; for
 * an eye on the axis, the camera's up vector projected the same way (and +X if that vanishes too,
 * for a camera on the axis looking along the equator's plane). Inputs in the torus frame.
 */
export function cutNormal(eyeInObject: Vec3, upInObject: Vec3): Vec3 {
  const distance = length(eyeInObject);
  const eyeAcross: Vec3 = [eyeInObject[0], 0, eyeInObject[2]];
  if (length(eyeAcross) >= ON_AXIS * distance && distance > 0) return normalize(eyeAcross);
  const upAcross: Vec3 = [upInObject[0], 0, upInObject[2]];
  if (length(upAcross) >= ON_AXIS) return normalize(upAcross);
  return [1, 0, 0];
}

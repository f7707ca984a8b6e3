// Small double-precision 3-vector helpers for the CPU side (camera set-up, reference renderer).
// Vectors are plain tuples so they serialise into URLs and tests without conversion.

export type Vec3 = readonly [number, number, number];

export function add(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

export function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function scale(a: Vec3, s: number): Vec3 {
  return [a[0] * s, a[1] * s, a[2] * s];
}

export function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function length(a: Vec3): number {
  return Math.hypot(a[0], a[1], a[2]);
}

/** `a / |a|`; `a` must not be zero. */
export function normalize(a: Vec3): Vec3 {
  return scale(a, 1 / length(a));
}

/** Angle between two non-zero vectors in degrees, accurate for small angles. */
export function angleDegrees(a: Vec3, b: Vec3): number {
  return (Math.atan2(length(cross(a, b)), dot(a, b)) * 180) / Math.PI;
}

/**
 * Unit vector at `azimuth` degrees about +Y (0 towards +Z, 90 towards +X) and `elevation` degrees
 * above the XZ plane: the contract's light direction and the orbit camera's offset.
 */
export function fromAzimuthElevation(azimuth: number, elevation: number): Vec3 {
  const az = (azimuth * Math.PI) / 180;
  const el = (elevation * Math.PI) / 180;
  return [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)];
}

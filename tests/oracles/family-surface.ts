// The whole torus family's surface in float64, for the reference renderer: the zero set of
// F(p) = (|p|² + 1 - rho²)² - 4(x² + z²) in the R = 1 frame, axis +Y, for any tube radius rho.
// In a meridian half-plane (s = |p.xz| ≥ 0, y) it is the part with s ≥ 0 of the circle of radius
// rho about (1, 0) (the outer part: the ring, or a spindle's apple) and of the circle about
// (-1, 0) (the lemon, inside a spindle torus, rho > 1); the two meet on the axis at y = ±√(rho² - 1).

import { normalize, type Vec3 } from '../../src/math/vec3';

/** Distance in the meridian plane from (s, y) to the arc s' ≥ 0 of the circle about (centre, 0). */
function arcDistance(s: number, y: number, centre: number, rho: number): number {
  const d = Math.hypot(s - centre, y);
  const nearest = d === 0 ? centre + rho : centre + (rho * (s - centre)) / d;
  if (nearest >= 0) return Math.abs(d - rho);
  // The circle's nearest point is beyond the axis: the arc's nearest point is one of its ends.
  if (rho * rho < centre * centre) return Number.POSITIVE_INFINITY;
  const end = Math.sqrt(rho * rho - centre * centre);
  return Math.hypot(s, Math.abs(y) - end);
}

/** Unsigned distance from p to the surface (exact, so sphere tracing on it never crosses it). */
export function surfaceDistance(p: Vec3, rho: number): number {
  const s = Math.hypot(p[0], p[2]);
  const outer = arcDistance(s, p[1], 1, rho);
  return rho < 1 ? outer : Math.min(outer, arcDistance(s, p[1], -1, rho));
}

/** Whether the surface point nearest p lies on the lemon rather than on the outer part. */
export function onLemon(p: Vec3, rho: number): boolean {
  if (rho <= 1) return false;
  const s = Math.hypot(p[0], p[2]);
  return arcDistance(s, p[1], -1, rho) < arcDistance(s, p[1], 1, rho);
}

/**
 * The contract's normal at a surface point p: (p - (x, 0, z)/s)/rho on the outer part,
 * (p + (x, 0, z)/s)/rho on the lemon; +Y on the axis, where a singular point has no normal.
 */
export function surfaceNormal(p: Vec3, rho: number): Vec3 {
  const s = Math.hypot(p[0], p[2]);
  if (s === 0) return [0, 1, 0];
  const side = onLemon(p, rho) ? -1 : 1;
  const radial = (s - side) / s;
  return normalize([p[0] * radial, p[1], p[2] * radial]);
}

/** Texture angles (phi, theta) of a surface point: on the lemon phi + π and atan2(y, -(s + 1)). */
export function surfaceAngles(p: Vec3, rho: number): [number, number] {
  const s = Math.hypot(p[0], p[2]);
  const phi = Math.atan2(p[2], p[0]);
  if (!onLemon(p, rho)) return [phi, Math.atan2(p[1], s - 1)];
  return [phi + Math.PI, Math.atan2(p[1], -(s + 1))];
}

/** The surface's singular points: the origin of a horn torus, the two axis points of a spindle. */
export function singularPoints(rho: number): Vec3[] {
  if (rho < 1) return [];
  const y = Math.sqrt(rho * rho - 1);
  return y === 0
    ? [[0, 0, 0]]
    : [
        [0, y, 0],
        [0, -y, 0],
      ];
}

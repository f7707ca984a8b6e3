// CPU twin of shaders/torus-surface.wgsl (R = 1 frame, axis +Y): the contract's normal, and the
// texture angles phi = atan2(z, x) around the axis, theta = atan2(y, s - 1) around the tube,
// s = |p.xz|; u = fract(phi / 2π), v = fract(theta / 2π). On a spindle's lemon (side -1) the
// parametric angles phi + π and atan2(y, -(s + 1)). Fat tubes only (FAT_TUBE) tell the two apart.

import type { Vec3 } from '../../src/math/vec3';
import { FLOAT32, type Arithmetic } from './arithmetic';
import { axpy, dot3, fieldFor, type TraceRay } from './torus-quartic';

const fat = (rho: number) => fieldFor(rho) === 'product';

/** Twin of surfaceSide: -1 on the lemon, where |p|² + 1 - rho² < 0, else 1. */
export function surfaceSide(p: Vec3, rho: number, A: Arithmetic = FLOAT32): number {
  if (!fat(rho)) return 1;
  return A.add(dot3(A, p, p), A.mul(A.sub(1, rho), A.add(1, rho))) < 0 ? -1 : 1;
}

/** The contract's unit normal at p (twin of torusNormal); +Y on the axis of a fat tube. */
export function torusNormal(p: Vec3, rho: number, A: Arithmetic = FLOAT32): Vec3 {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const side = surfaceSide(p, rho, A);
  const radial = A.div(A.sub(s, side), fat(rho) && s === 0 ? 1 : s);
  let n: Vec3 = [A.mul(p[0], radial), p[1], A.mul(p[2], radial)];
  if (fat(rho) && (dot3(A, n, n) < 1e-30 || s === 0)) n = [0, 1, 0];
  const length = A.sqrt(dot3(A, n, n));
  return [A.div(n[0], length), A.div(n[1], length), A.div(n[2], length)];
}

/** The point at parameter t of a ray. */
export function hitPoint(ray: TraceRay, t: number, A: Arithmetic = FLOAT32): Vec3 {
  return axpy(A, t, ray.dir, ray.origin);
}

export function torusAngles(p: Vec3, rho: number, A: Arithmetic = FLOAT32): [number, number] {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const side = surfaceSide(p, rho, A);
  if (!fat(rho)) return [A.round(Math.atan2(p[2], p[0])), A.round(Math.atan2(p[1], A.sub(s, 1)))];
  const phi = A.add(A.round(Math.atan2(p[2], s === 0 ? 1 : p[0])), side < 0 ? A.round(Math.PI) : 0);
  return [phi, A.round(Math.atan2(p[1], A.sub(A.mul(side, s), 1)))];
}

export function torusUv(angles: readonly [number, number], A: Arithmetic = FLOAT32): [number, number] {
  const fract = (x: number) => A.sub(x, Math.floor(x));
  const inverseTwoPi = A.round(1 / (2 * Math.PI));
  return [fract(A.mul(angles[0], inverseTwoPi)), fract(A.mul(angles[1], inverseTwoPi))];
}

/** The point of the R = 1 torus at parametric angles (u, v), tube radius rho (on the lemon where 1 + rho·cos v < 0). */
export function torusPoint(phi: number, theta: number, rho: number): Vec3 {
  const s = 1 + rho * Math.cos(theta);
  return [s * Math.cos(phi), rho * Math.sin(theta), s * Math.sin(phi)];
}

/** Twin of torusUvChange: the change of (u, v) for a small move dp of the surface point p. */
export function torusUvChange(p: Vec3, dp: Vec3, rho: number, A: Arithmetic = FLOAT32): [number, number] {
  const s = Math.max(A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2]))), A.round(1e-20));
  const side = surfaceSide(p, rho, A);
  const e = A.sub(A.mul(side, s), 1);
  const dPhi = A.div(A.sub(A.mul(p[0], dp[2]), A.mul(p[2], dp[0])), A.mul(s, s));
  const radialMove = A.div(A.add(A.mul(p[0], dp[0]), A.mul(p[2], dp[2])), s);
  const dTheta = A.div(
    A.sub(A.mul(e, dp[1]), A.mul(A.mul(side, p[1]), radialMove)),
    A.add(A.mul(e, e), A.mul(p[1], p[1])),
  );
  const inverseTwoPi = A.round(1 / (2 * Math.PI));
  return [A.mul(dPhi, inverseTwoPi), A.mul(dTheta, inverseTwoPi)];
}

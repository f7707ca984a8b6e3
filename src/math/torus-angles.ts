// CPU twin of the texture angles in shaders/torus-surface.wgsl (R = 1 frame, axis +Y):
// phi = atan2(z, x) around the axis, theta = atan2(y, s - 1) around the tube, s = |p.xz|;
// u = fract(phi / 2π), v = fract(theta / 2π).

import { FLOAT32, type Arithmetic } from './arithmetic';
import type { Vec3 } from './vec3';

export function torusAngles(p: Vec3, A: Arithmetic = FLOAT32): [number, number] {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  return [A.round(Math.atan2(p[2], p[0])), A.round(Math.atan2(p[1], A.sub(s, 1)))];
}

export function torusUv(angles: readonly [number, number], A: Arithmetic = FLOAT32): [number, number] {
  const fract = (x: number) => A.sub(x, Math.floor(x));
  const inverseTwoPi = A.round(1 / (2 * Math.PI));
  return [fract(A.mul(angles[0], inverseTwoPi)), fract(A.mul(angles[1], inverseTwoPi))];
}

/** The point of the R = 1 torus at angles (phi, theta), tube radius rho. */
export function torusPoint(phi: number, theta: number, rho: number): Vec3 {
  const s = 1 + rho * Math.cos(theta);
  return [s * Math.cos(phi), rho * Math.sin(theta), s * Math.sin(phi)];
}

/** Twin of torusUvChange: the change of (u, v) for a small move dp of the surface point p. */
export function torusUvChange(p: Vec3, dp: Vec3, A: Arithmetic = FLOAT32): [number, number] {
  const s = A.sqrt(A.add(A.mul(p[0], p[0]), A.mul(p[2], p[2])));
  const e = A.sub(s, 1);
  const dPhi = A.div(A.sub(A.mul(p[0], dp[2]), A.mul(p[2], dp[0])), A.mul(s, s));
  const radialMove = A.div(A.add(A.mul(p[0], dp[0]), A.mul(p[2], dp[2])), s);
  const dTheta = A.div(A.sub(A.mul(e, dp[1]), A.mul(p[1], radialMove)), A.add(A.mul(e, e), A.mul(p[1], p[1])));
  const inverseTwoPi = A.round(1 / (2 * Math.PI));
  return [A.mul(dPhi, inverseTwoPi), A.mul(dTheta, inverseTwoPi)];
}

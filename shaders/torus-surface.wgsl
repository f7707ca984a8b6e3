// Surface record of a torus hit, in the torus frame (R = 1, axis +Y): the contract's normal, the
// texture angles phi = atan2(z, x) around the axis and theta = atan2(y, s - 1) around the tube
// (0 on the outer equator), s = |p.xz|, mapped to u = fract(phi / 2π), v = fract(theta / 2π),
// and their derivatives, which have no jump where the angles wrap. On a spindle's lemon (side -1)
// the parametric angles are phi + π and atan2(y, -(s + 1)).

const INV_TWO_PI: f32 = 0.15915494309189535;
const PI: f32 = 3.14159265358979;

// Which part of the surface p is on: 1 on the outer part (the ring, a spindle's apple), -1 on the
// lemon, where |p|² + 1 - rho² = -2s < 0 (it is +2s on the outer part). Only fat tubes have one.
fn surfaceSide(p: vec3f, rho: f32) -> f32 {
  if (FAT_TUBE) {
    return select(1.0, -1.0, dot(p, p) + (1.0 - rho) * (1.0 + rho) < 0.0);
  }
  return 1.0;
}

// The contract's unit normal (p - side·(x, 0, z)/s)/rho, i.e. sign(|p|² + 1 - rho²)·∇F/|∇F|: the
// outward normal on the outer part, pointing away from the axis on the lemon; p near the surface.
// On the axis, where a horn or spindle torus has its singular points, +Y (never a NaN).
fn torusNormal(p: vec3f, rho: f32) -> vec3f {
  let s = length(p.xz);
  let side = surfaceSide(p, rho);
  if (FAT_TUBE) {
    let radial = (s - side) / select(s, 1.0, s == 0.0);
    let n = vec3f(p.x * radial, p.y, p.z * radial);
    return normalize(select(n, vec3f(0.0, 1.0, 0.0), dot(n, n) < 1e-30 || s == 0.0));
  }
  let radial = (s - 1.0) / s;
  return normalize(vec3f(p.x * radial, p.y, p.z * radial));
}

// (phi, theta) of p, on the lemon the parametric angles (phi + π, atan2(y, -(s + 1))).
fn torusAngles(p: vec3f, rho: f32) -> vec2f {
  let s = length(p.xz);
  let side = surfaceSide(p, rho);
  if (FAT_TUBE) {
    let phi = atan2(p.z, select(p.x, 1.0, s == 0.0)) + select(0.0, PI, side < 0.0);
    return vec2f(phi, atan2(p.y, side * s - 1.0));
  }
  return vec2f(atan2(p.z, p.x), atan2(p.y, s - 1.0));
}

fn torusUv(angles: vec2f) -> vec2f {
  return fract(angles * INV_TWO_PI);
}

// Changes of (u, v) for a small move dp of the surface point p (analytic, so continuous across
// the wrap lines): ∂phi/∂p = (-z, 0, x)/s², ∂theta/∂p = (-y·side·x/s, e, -y·side·z/s)/(e² + y²),
// e = side·s - 1.
fn torusUvChange(p: vec3f, dp: vec3f, rho: f32) -> vec2f {
  let s = max(length(p.xz), 1e-20);
  let side = surfaceSide(p, rho);
  let e = side * s - 1.0;
  let dPhi = (p.x * dp.z - p.z * dp.x) / (s * s);
  let dTheta = (e * dp.y - side * p.y * (p.x * dp.x + p.z * dp.z) / s) / (e * e + p.y * p.y);
  return vec2f(dPhi, dTheta) * INV_TWO_PI;
}

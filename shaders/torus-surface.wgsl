// Surface record of a torus hit, in the torus frame (R = 1, axis +Y): the outward normal, the
// texture angles phi = atan2(z, x) around the axis and theta = atan2(y, s - 1) around the tube
// (0 on the outer equator), s = |p.xz|, mapped to u = fract(phi / 2π), v = fract(theta / 2π),
// and their derivatives, which have no jump where the angles wrap.

const INV_TWO_PI: f32 = 0.15915494309189535;

// Outward unit normal (p - Q) / |p - Q|, Q the nearest point of the core circle; p near the surface.
fn torusNormal(p: vec3f) -> vec3f {
  let s = length(p.xz);
  let radial = (s - 1.0) / s;
  return normalize(vec3f(p.x * radial, p.y, p.z * radial));
}

fn torusAngles(p: vec3f) -> vec2f {
  let s = length(p.xz);
  return vec2f(atan2(p.z, p.x), atan2(p.y, s - 1.0));
}

fn torusUv(angles: vec2f) -> vec2f {
  return fract(angles * INV_TWO_PI);
}

// Changes of (u, v) for a small move dp of the surface point p (analytic, so continuous across
// the wrap lines): ∂phi/∂p = (-z, 0, x)/s², ∂theta/∂p = (-y·x/s, s - 1, -y·z/s)/((s - 1)² + y²).
fn torusUvChange(p: vec3f, dp: vec3f) -> vec2f {
  let s = length(p.xz);
  let e = s - 1.0;
  let dPhi = (p.x * dp.z - p.z * dp.x) / (s * s);
  let dTheta = (e * dp.y - p.y * (p.x * dp.x + p.z * dp.z) / s) / (e * e + p.y * p.y);
  return vec2f(dPhi, dTheta) * INV_TWO_PI;
}

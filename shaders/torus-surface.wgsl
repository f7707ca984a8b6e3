// Surface record of a torus hit, in the torus frame (R = 1, axis +Y): the outward normal and the
// texture angles phi = atan2(z, x) around the axis and theta = atan2(y, s - 1) around the tube
// (0 on the outer equator), s = |p.xz|, mapped to u = fract(phi / 2π), v = fract(theta / 2π).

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

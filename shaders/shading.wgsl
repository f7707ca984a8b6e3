// Lighting and output encoding. Colours are linear until encodeSrgb; `toLight` and `normal` are
// unit vectors in the same frame.

// Ambient plus Lambertian diffuse: albedo · (ambient + (1 - ambient) · max(n·l, 0)).
fn shadeDiffuse(albedo: vec3f, normal: vec3f, toLight: vec3f, ambient: f32) -> vec3f {
  return albedo * (ambient + (1.0 - ambient) * max(dot(normal, toLight), 0.0));
}

// IEC 61966-2-1 transfer function: the canvas format stores what it is given.
fn encodeSrgb(linear: vec3f) -> vec3f {
  let c = clamp(linear, vec3f(0.0), vec3f(1.0));
  let low = c * 12.92;
  let high = 1.055 * pow(c, vec3f(1.0 / 2.4)) - 0.055;
  return select(high, low, c <= vec3f(0.0031308));
}

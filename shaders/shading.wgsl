// Lighting. Colours are linear (the shaded view renders through an sRGB view of its target, which
// encodes them); `normal`, `toLight` and `toEye` are unit vectors in the same frame, `normal` on
// the side the eye sees.

// Strength of the white Blinn–Phong highlight, over the diffuse term.
const SPECULAR_STRENGTH: f32 = 0.35;

// albedo · (ambient + (1 - ambient) · max(n·l, 0) · lit): Lambertian diffuse and ambient, with the
// direct light scaled by `lit` (0 in shadow).
fn shadeDiffuse(albedo: vec3f, normal: vec3f, toLight: vec3f, ambient: f32, lit: f32) -> vec3f {
  return albedo * (ambient + (1.0 - ambient) * max(dot(normal, toLight), 0.0) * lit);
}

// Blinn–Phong: SPECULAR_STRENGTH · max(n·h, 0)^shininess with h = normalize(l + v), only where the
// light reaches the surface (n·l > 0).
fn shadeSpecular(normal: vec3f, toLight: vec3f, toEye: vec3f, shininess: f32, lit: f32) -> f32 {
  let halfway = normalize(toLight + toEye);
  let facing = select(0.0, lit, dot(normal, toLight) > 0.0);
  return SPECULAR_STRENGTH * pow(max(dot(normal, halfway), 0.0), shininess) * facing;
}

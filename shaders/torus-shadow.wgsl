// Self-shadowing: a ray from the hit point towards the light, traced with the same robust
// intersection. It starts 1e-3·rho off the surface along the normal the eye sees (far above the
// float32 error of the hit point, about 1e-7 in R = 1 units), so the surface it leaves cannot
// shadow itself by rounding (no acne), while any other part of the torus can.

const SHADOW_OFFSET: f32 = 1e-3;

// 1 when the light reaches `hitPos` (torus frame), 0 when the torus is in the way or the surface
// faces away from the light.
fn lightReaches(hitPos: vec3f, normal: vec3f, toLight: vec3f, rho: f32) -> f32 {
  if (dot(normal, toLight) <= 0.0) {
    return 0.0;
  }
  let start = hitPos + normal * (SHADOW_OFFSET * rho);
  let blocked = intersectTorus(rayFromPoint(start, toLight), rho);
  return select(1.0, 0.0, blocked.found);
}

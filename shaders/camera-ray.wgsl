// Primary rays of the pinhole camera, built in the torus frame (R = 1 units).
// The ray starts at its closest approach to the torus centre rather than at the eye, so the
// quartic's coefficients stay O(1) however far away the camera is.

struct TraceRay {
  origin: vec3f,  // closest approach to the centre: dot(origin, dir) == 0 up to rounding
  dir: vec3f,     // unit length
  tMin: f32,      // hits need t > tMin (the eye, or the start of a secondary ray)
}

// How the unit ray direction changes per pixel step along x and along y.
struct RayDifferentials {
  dx: vec3f,
  dy: vec3f,
}

// Ray through the pixel centre `pixel` (framebuffer coordinates, y down), contract formula
//   dir = normalize(forward + sx·right + sy·up).
// `centre` is the torus centre minus the eye along (forward, right, up): the point where the ray
// crosses the plane through the centre facing the camera is then formed without cancellation.
fn primaryRay(pixel: vec2f, viewport: vec2f, tanHalfFov: vec2f,
              right: vec3f, up: vec3f, forward: vec3f, centre: vec3f) -> TraceRay {
  let sx = (2.0 * pixel.x / viewport.x - 1.0) * tanHalfFov.x;
  let sy = (1.0 - 2.0 * pixel.y / viewport.y) * tanHalfFov.y;
  let unnormalised = forward + sx * right + sy * up;
  let stretch = length(unnormalised);
  let dir = unnormalised / stretch;
  let planePoint = (centre.x * sx - centre.y) * right + (centre.x * sy - centre.z) * up;
  let along = dot(planePoint, dir);
  // eye = planePoint - centre.x·stretch·dir
  return TraceRay(planePoint - along * dir, dir, along - centre.x * stretch);
}

// Direction differentials of the primary ray along unit `dir` (Igehy 1999): the unnormalised
// direction D = forward + sx·right + sy·up moves by right·2tan(fovX/2)/W per pixel along x and
// by -up·2tan(fovY/2)/H along y; d(D/|D|) = (dD - dir·(dir·dD))/|D|, and 1/|D| = dir·forward.
fn primaryRayDifferentials(dir: vec3f, viewport: vec2f, tanHalfFov: vec2f,
                           right: vec3f, up: vec3f, forward: vec3f) -> RayDifferentials {
  let inverseStretch = dot(dir, forward);
  let stepX = right * (2.0 * tanHalfFov.x / viewport.x);
  let stepY = up * (-2.0 * tanHalfFov.y / viewport.y);
  return RayDifferentials((stepX - dir * dot(dir, stepX)) * inverseStretch, (stepY - dir * dot(dir, stepY)) * inverseStretch);
}

// Move of the hit point for a change dDir of the direction of a ray from a fixed eye, `distance`
// from it: distance·(dDir - dir·(dDir·n)/(dir·n)). At a silhouette dir·n → 0 and the move grows
// without bound; |dir·n| is kept ≥ 1e-3 so that it stays finite (the texture just blurs there).
fn surfaceStep(distance: f32, dir: vec3f, dDir: vec3f, normal: vec3f) -> vec3f {
  let cosine = dot(dir, normal);
  let guarded = select(min(cosine, -1e-3), max(cosine, 1e-3), cosine >= 0.0);
  return distance * (dDir - dir * (dot(dDir, normal) / guarded));
}

// Ray from `start` along unit `dir`, re-origined at its closest approach to the centre.
fn rayFromPoint(start: vec3f, dir: vec3f) -> TraceRay {
  let along = dot(start, dir);
  return TraceRay(start - along * dir, dir, along);
}

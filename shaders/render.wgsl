// Fragment entry of the torus pass: one primary ray per pixel centre, traced in the torus frame,
// then shaded or written as a debug view (no gamma for debug views, see the scene contract).
// The only function that reads uniforms and textures. The view, the texture switch and the solver
// are pipeline constants, so each pipeline carries only the code it runs.

override VIEW: u32 = 0u;
override TEXTURED: bool = true;
override SPECULAR: bool = true;
override SHADOWS: bool = true;
// Trace with the closed-form baseline instead of the robust solver.
override CLASSIC_SOLVER: bool = false;

const VIEW_SHADED: u32 = 0u;
const VIEW_NORMAL: u32 = 1u;
const VIEW_MASK: u32 = 2u;
const VIEW_UV: u32 = 3u;
const VIEW_DEPTH: u32 = 4u;
const VIEW_SHADOW: u32 = 5u;

fn traceTorus(ray: TraceRay) -> TorusHit {
  if (CLASSIC_SOLVER) {
    let t = classicTorusIntersect(frame.eyeInObject * frame.majorRadius, ray.dir,
                                  vec2f(frame.majorRadius, frame.minorRadius * frame.majorRadius));
    return TorusHit(t > 0.0, ray.tMin + t / frame.majorRadius);
  }
  return intersectTorus(ray, frame.minorRadius);
}

@fragment
fn fragmentMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let ray = primaryRay(fragCoord.xy, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                       frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
  let hit = traceTorus(ray);
  if (VIEW == VIEW_MASK) {
    return select(vec4f(0.0, 0.0, 0.0, 1.0), vec4f(1.0), hit.found);
  }
  let hitPos = ray.origin + hit.t * ray.dir;
  if (VIEW == VIEW_DEPTH) {
    let distance = (hit.t - ray.tMin) * frame.majorRadius;
    return select(vec4f(0.0, 0.0, 0.0, 1.0), vec4f(vec3f(distance / (distance + 1.0)), 1.0), hit.found);
  }
  if (VIEW == VIEW_UV) {
    return select(vec4f(0.0, 0.0, 1.0, 1.0), vec4f(torusUv(torusAngles(hitPos)), 0.0, 1.0), hit.found);
  }
  let normal = torusNormal(hitPos);
  if (VIEW == VIEW_NORMAL) {
    return select(vec4f(0.0, 0.0, 0.0, 1.0), vec4f(0.5 * (frame.worldFromObject * normal) + 0.5, 1.0), hit.found);
  }
  // Seen from inside the tube, light the side that faces the eye.
  let facing = select(normal, -normal, dot(normal, ray.dir) > 0.0);
  var lit = 1.0;
  if (SHADOWS || VIEW == VIEW_SHADOW) {
    lit = lightReaches(hitPos, facing, frame.lightInObject, frame.minorRadius);
  }
  if (VIEW == VIEW_SHADOW) {
    let away = dot(facing, frame.lightInObject) <= 0.0;
    let grey = select(select(0.25, 1.0, lit > 0.0), 0.5, away);
    return select(vec4f(0.0, 0.0, 0.0, 1.0), vec4f(vec3f(grey), 1.0), hit.found);
  }
  var albedo = frame.albedo;
  if (TEXTURED) {
    // Explicit gradients from ray differentials: no seam where u or v wraps, mip levels and
    // anisotropy chosen from the true footprint of the pixel on the surface.
    let uv = torusUv(torusAngles(hitPos));
    let differentials = primaryRayDifferentials(fragCoord.xy, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                                                frame.cameraRight, frame.cameraUp, frame.cameraForward);
    let distance = hit.t - ray.tMin;
    let uvDx = torusUvChange(hitPos, surfaceStep(distance, ray.dir, differentials.dx, normal)) * frame.textureRepeat;
    let uvDy = torusUvChange(hitPos, surfaceStep(distance, ray.dir, differentials.dy, normal)) * frame.textureRepeat;
    albedo = textureSampleGrad(patternTexture, patternSampler, uv * frame.textureRepeat, uvDx, uvDy).rgb;
  }
  var linear = shadeDiffuse(albedo, facing, frame.lightInObject, frame.ambient, lit);
  if (SPECULAR) {
    linear += vec3f(shadeSpecular(facing, frame.lightInObject, -ray.dir, frame.shininess, lit));
  }
  return vec4f(select(frame.background, encodeSrgb(linear), hit.found), 1.0);
}

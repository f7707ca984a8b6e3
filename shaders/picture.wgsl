// What one ray shows: the hit shaded (linear light; the shaded view renders through an sRGB view
// of its target, which encodes) or written as a debug view (stored values, see
// docs/scene-contract.md). View, features and solver are pipeline constants: each pipeline holds
// only the code it runs. These functions are the shared body of the passes' entry points
// (primary, refine, supersample) and, like them, read the frame's uniforms and the pattern; the
// solver, surface and lighting functions they call are pure.

override VIEW: u32 = 0u;
override TEXTURED: bool = true;
override SPECULAR: bool = true;
override SHADOWS: bool = true;
// The nearest filter reads texels directly (level 0, repeat), without a sampler or gradients.
override NEAREST_TEXELS: bool = true;
// Trace with the closed-form baseline instead of the robust solver.
override CLASSIC_SOLVER: bool = false;
// The split picture: the baseline left of the divider, the robust solver right of it.
override COMPARE_SOLVERS: bool = false;

const VIEW_SHADED: u32 = 0u;
const VIEW_NORMAL: u32 = 1u;
const VIEW_MASK: u32 = 2u;
const VIEW_UV: u32 = 3u;
const VIEW_DEPTH: u32 = 4u;
const VIEW_SHADOW: u32 = 5u;

struct PixelSample {
  colour: vec3f,   // linear light in the shaded view; as stored in the debug views (misses too)
  found: bool,
  distance: f32,   // eye to hit, R = 1 units
}

// The primary ray through `point`, a position in the render target (y down): the picture's pixel
// `point + pixelOrigin` (a band of a large export starts below the picture's top).
fn pictureRay(point: vec2f) -> TraceRay {
  return primaryRay(point + frame.pixelOrigin, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                    frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
}

// The classic baseline's hit, as published: never refined.
fn classicHit(ray: TraceRay) -> TorusHit {
  let t = classicTorusIntersect(frame.eyeInObject * frame.majorRadius, ray.dir,
                                vec2f(frame.majorRadius, frame.minorRadius * frame.majorRadius));
  return TorusHit(t > 0.0, ray.tMin + t / frame.majorRadius);
}

// Whether the classic baseline draws the pixel at `point` (a pixel centre of the render target):
// with COMPARE_SOLVERS, a centre left of the divider (compareSplit · the picture's width).
fn classicPixel(point: vec2f) -> bool {
  if (COMPARE_SOLVERS) {
    return point.x + frame.pixelOrigin.x < frame.compareSplit * frame.viewportSize.x;
  }
  return CLASSIC_SOLVER;
}

// The march every pixel runs, or the classic baseline.
fn marchPicture(ray: TraceRay, classic: bool) -> MarchHit {
  if (classic) {
    let hit = classicHit(ray);
    return MarchHit(hit.found, hit.t, true);
  }
  return marchTorus(ray, frame.minorRadius, frame.cutNormal);
}

// The full search, or the classic baseline.
fn searchPicture(ray: TraceRay, classic: bool) -> TorusHit {
  if (classic) {
    return classicHit(ray);
  }
  return searchTorus(ray, frame.minorRadius, frame.cutNormal);
}

fn missSample() -> PixelSample {
  var colour = vec3f(0.0);
  if (VIEW == VIEW_SHADED) {
    colour = frame.background;
  } else if (VIEW == VIEW_UV) {
    colour = vec3f(0.0, 0.0, 1.0);
  }
  return PixelSample(colour, false, -1.0);
}

fn pick(found: bool, hit: PixelSample, miss: PixelSample) -> PixelSample {
  if (found) {
    return hit;
  }
  return miss;
}

// The pattern's colour at `uv`: a texel read for the nearest filter, else a filtered sample
// with explicit gradients from ray differentials (no seam where u or v wraps, mip level and
// anisotropy from the true footprint; `footprint` is the sample's width in pixels).
fn patternColour(ray: TraceRay, hitPos: vec3f, normal: vec3f, distance: f32, footprint: f32) -> vec3f {
  let uv = torusUv(torusAngles(hitPos, frame.minorRadius)) * frame.textureRepeat;
  if (NEAREST_TEXELS) {
    let size = vec2i(textureDimensions(patternTexture, 0));
    let texel = min(vec2i(fract(uv) * vec2f(size)), size - 1);
    return textureLoad(patternTexture, texel, 0).rgb;
  }
  let differentials = primaryRayDifferentials(ray.dir, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                                              frame.cameraRight, frame.cameraUp, frame.cameraForward);
  let scale = footprint * frame.textureRepeat;
  let uvDx = torusUvChange(hitPos, surfaceStep(distance, ray.dir, differentials.dx, normal), frame.minorRadius) * scale;
  let uvDy = torusUvChange(hitPos, surfaceStep(distance, ray.dir, differentials.dy, normal), frame.minorRadius) * scale;
  return textureSampleGrad(patternTexture, patternSampler, uv, uvDx, uvDy).rgb;
}

// The picture of `ray` meeting the torus at `hit` (the miss sample when it does not).
fn shadeHit(ray: TraceRay, hit: TorusHit, footprint: f32) -> PixelSample {
  let distance = hit.t - ray.tMin;
  let miss = missSample();
  if (VIEW == VIEW_MASK) {
    return pick(hit.found, PixelSample(vec3f(1.0), true, distance), miss);
  }
  let hitPos = ray.origin + hit.t * ray.dir;
  if (VIEW == VIEW_DEPTH) {
    let world = distance * frame.majorRadius;
    return pick(hit.found, PixelSample(vec3f(world / (world + 1.0)), true, distance), miss);
  }
  if (VIEW == VIEW_UV) {
    return pick(hit.found, PixelSample(vec3f(torusUv(torusAngles(hitPos, frame.minorRadius)), 0.0), true, distance), miss);
  }
  let normal = torusNormal(hitPos, frame.minorRadius);
  if (VIEW == VIEW_NORMAL) {
    return pick(hit.found, PixelSample(0.5 * (frame.worldFromObject * normal) + 0.5, true, distance), miss);
  }
  // Seen from inside the tube, light the side that faces the eye.
  let facing = select(normal, -normal, dot(normal, ray.dir) > 0.0);
  var lit = 1.0;
  if (SHADOWS || VIEW == VIEW_SHADOW) {
    lit = lightReaches(hitPos, facing, frame.lightInObject, frame.minorRadius, frame.cutNormal);
  }
  if (VIEW == VIEW_SHADOW) {
    let away = dot(facing, frame.lightInObject) <= 0.0;
    let grey = select(select(0.25, 1.0, lit > 0.0), 0.5, away);
    return pick(hit.found, PixelSample(vec3f(grey), true, distance), miss);
  }
  var albedo = frame.albedo;
  if (TEXTURED) {
    albedo = patternColour(ray, hitPos, normal, distance, footprint);
  }
  var linear = shadeDiffuse(albedo, facing, frame.lightInObject, frame.ambient, lit);
  if (SPECULAR) {
    linear += vec3f(shadeSpecular(facing, frame.lightInObject, -ray.dir, frame.shininess, lit));
  }
  return pick(hit.found, PixelSample(linear, true, distance), miss);
}

// What a one-ray pixel stores: light (a miss exactly the pass's clear colour) or the debug value.
fn storedColour(sample: PixelSample) -> vec4f {
  return vec4f(sample.colour, 1.0);
}

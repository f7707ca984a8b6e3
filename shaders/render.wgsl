// Fragment entries of the torus pass: the picture at a point of the image plane, traced in the
// torus frame and shaded or written as a debug view (no gamma for debug views, see the scene
// contract); one ray per pixel centre, with the distance for edge detection, or 16 rays per pixel
// where the edge pass marked an edge (anti-aliasing). The only functions that read uniforms and
// textures. View, features and solver are pipeline constants: each pipeline holds the code it runs.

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

struct PixelSample {
  colour: vec3f,   // linear light in the shaded view; as stored in the debug views (misses too)
  found: bool,
  distance: f32,   // eye to hit, R = 1 units
}

fn missSample() -> PixelSample {
  var colour = vec3f(0.0);
  if (VIEW == VIEW_SHADED) {
    colour = frame.backgroundLinear;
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

// The picture at `point` (framebuffer coordinates, y down); `footprint` is the sample's width in
// pixels, which scales the texture footprint (1 for a pixel, 1/4 for a subsample of 16).
fn samplePicture(point: vec2f, footprint: f32) -> PixelSample {
  let ray = primaryRay(point, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                       frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
  let hit = traceTorus(ray);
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
    return pick(hit.found, PixelSample(vec3f(torusUv(torusAngles(hitPos)), 0.0), true, distance), miss);
  }
  let normal = torusNormal(hitPos);
  if (VIEW == VIEW_NORMAL) {
    return pick(hit.found, PixelSample(0.5 * (frame.worldFromObject * normal) + 0.5, true, distance), miss);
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
    return pick(hit.found, PixelSample(vec3f(grey), true, distance), miss);
  }
  var albedo = frame.albedo;
  if (TEXTURED) {
    // Explicit gradients from ray differentials: no seam where u or v wraps, mip levels and
    // anisotropy chosen from the true footprint of the sample on the surface.
    let uv = torusUv(torusAngles(hitPos));
    let differentials = primaryRayDifferentials(ray.dir, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                                                frame.cameraRight, frame.cameraUp, frame.cameraForward);
    let scale = footprint * frame.textureRepeat;
    let uvDx = torusUvChange(hitPos, surfaceStep(distance, ray.dir, differentials.dx, normal)) * scale;
    let uvDy = torusUvChange(hitPos, surfaceStep(distance, ray.dir, differentials.dy, normal)) * scale;
    albedo = textureSampleGrad(patternTexture, patternSampler, uv * frame.textureRepeat, uvDx, uvDy).rgb;
  }
  var linear = shadeDiffuse(albedo, facing, frame.lightInObject, frame.ambient, lit);
  if (SPECULAR) {
    linear += vec3f(shadeSpecular(facing, frame.lightInObject, -ray.dir, frame.shininess, lit));
  }
  return pick(hit.found, PixelSample(linear, true, distance), miss);
}

// What a one-ray pixel stores: encoded light (a miss exactly the pass's clear colour), or the
// debug view's value.
fn storedColour(sample: PixelSample) -> vec4f {
  if (VIEW == VIEW_SHADED) {
    return vec4f(select(frame.background, encodeSrgb(sample.colour), sample.found), 1.0);
  }
  return vec4f(sample.colour, 1.0);
}

@fragment
fn fragmentMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  return storedColour(samplePicture(fragCoord.xy, 1.0));
}

struct PrimaryOutput {
  @location(0) colour: vec4f,
  @location(1) distance: f32,  // -1 for a miss: read by the edge pass
}

@fragment
fn fragmentMainWithDistance(@builtin(position) fragCoord: vec4f) -> PrimaryOutput {
  let sample = samplePicture(fragCoord.xy, 1.0);
  return PrimaryOutput(storedColour(sample), select(-1.0, sample.distance, sample.found));
}

const AA_SAMPLES: i32 = 16;

// Sample k of 16 in the unit pixel: stratified in 4×4 cells and, within them, in x and in y alone
// (one sample per sixteenth of each axis), so near-horizontal and near-vertical edges resolve too.
fn subsampleOffset(k: i32) -> vec2f {
  let i = f32(k % 4);
  let j = f32(k / 4);
  return vec2f(i + (j + 0.5) / 4.0, j + (i + 0.5) / 4.0) / 4.0;
}

// Edge pixels only (the stencil test): 16 rays, averaged in linear light; the mask view shows the
// covered fraction.
@fragment
fn fragmentMainSupersampled(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let corner = fragCoord.xy - 0.5;
  var sum = vec3f(0.0);
  for (var k = 0; k < AA_SAMPLES; k++) {
    sum += samplePicture(corner + subsampleOffset(k), 0.25).colour;
  }
  let mean = sum / f32(AA_SAMPLES);
  if (VIEW == VIEW_SHADED) {
    return vec4f(encodeSrgb(mean), 1.0);
  }
  return vec4f(mean, 1.0);
}

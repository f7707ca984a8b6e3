// Resources of the torus pass: per-frame uniforms, the pattern texture and its sampler.
// Every @group/@binding of the render pipeline is declared here; `frame` is written from
// src/scene/frame-uniforms.ts through one offset table that a unit test holds to this struct.

struct Frame {
  cameraRight: vec3f,      // camera basis in the torus frame
  tanHalfFovX: f32,
  cameraUp: vec3f,
  tanHalfFovY: f32,
  cameraForward: vec3f,
  minorRadius: f32,        // r / R: the torus frame is scaled so that R = 1
  centreInCamera: vec3f,   // torus centre minus eye along (forward, right, up), R = 1 units
  majorRadius: f32,        // R in world units
  eyeInObject: vec3f,      // R = 1 units
  ambient: f32,
  lightInObject: vec3f,    // unit, towards the light
  view: u32,               // VIEW_* below
  albedo: vec3f,           // linear colour of the untextured surface
  flags: u32,              // FLAG_* below
  worldFromObject: mat3x3f,
  textureRepeat: vec2f,    // whole repeat counts along u and v
  viewportSize: vec2f,     // drawing buffer in pixels
  background: vec3f,       // linear colour
  shininess: f32,
}

const VIEW_SHADED: u32 = 0u;
const VIEW_NORMAL: u32 = 1u;
const VIEW_MASK: u32 = 2u;
const VIEW_UV: u32 = 3u;
const VIEW_DEPTH: u32 = 4u;

const FLAG_TEXTURE: u32 = 1u;

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var patternTexture: texture_2d<f32>;
@group(0) @binding(2) var patternSampler: sampler;

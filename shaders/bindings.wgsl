// Resources every pass of the torus picture shares (group 0): per-frame uniforms, the pattern
// texture and its sampler. A pass's own resources (group 1) are declared beside its entry points.
// `frame` is written from src/scene/frame-uniforms.ts through one offset table that a unit test
// holds to this struct.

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
  shininess: f32,
  albedo: vec3f,           // linear colour of the untextured surface
  worldFromObject: mat3x3f,
  textureRepeat: vec2f,    // whole repeat counts along u and v
  viewportSize: vec2f,     // the camera's picture in pixels (the drawing buffer, or its scaled size)
  background: vec3f,       // linear; what a miss shows (the shaded pass clears to it too)
  pixelOrigin: vec2f,      // where the render target's pixel (0, 0) lies in that picture
  targetSize: vec2f,       // the render pass's viewport in pixels (the picture, or a band of it)
  cutNormal: vec3f,        // the cut plane's unit normal in the torus frame: dot(p, n) ≤ 0 is kept
  compareSplit: f32,       // the split picture's divider, a fraction of the width; -1 without one
}

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var patternTexture: texture_2d<f32>;
@group(0) @binding(2) var patternSampler: sampler;

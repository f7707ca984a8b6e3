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
  shininess: f32,
  albedo: vec3f,           // linear colour of the untextured surface
  worldFromObject: mat3x3f,
  textureRepeat: vec2f,    // whole repeat counts along u and v
  viewportSize: vec2f,     // drawing buffer in pixels
  background: vec3f,       // sRGB-encoded, exactly what a miss writes (and the pass clears to)
  backgroundLinear: vec3f, // the same in linear light, for averaging samples
}

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var patternTexture: texture_2d<f32>;
@group(0) @binding(2) var patternSampler: sampler;

// Anti-aliasing. The edge pass (shaders/aa-edges.wgsl) reads each pixel's distance (-1 for a
// miss) and appends runs of 2×2 blocks holding edge pixels to a list, whose head is the indirect
// draw of the supersampling pass: 6 vertices (a rectangle, two triangles) per listed run, all in
// a single draw of vertexCount = 6 · runs.
struct EdgeList {
  vertexCount: u32,
  instanceCount: u32,
  firstVertex: u32,
  firstInstance: u32,
  pixels: array<u32>,      // a run: first pixel x | y << 13 | blocks << 26
}

struct EdgeListWriter {
  vertexCount: atomic<u32>,
  instanceCount: u32,
  firstVertex: u32,
  firstInstance: u32,
  pixels: array<u32>,
}

@group(1) @binding(0) var<storage, read> edgeList: EdgeList;
@group(2) @binding(0) var primaryDistance: texture_2d<f32>;
@group(2) @binding(1) var<storage, read_write> edgeListWriter: EdgeListWriter;
@group(2) @binding(2) var<uniform> edgeBox: vec4u;  // x, y, width, height of the traced box

// Solver benchmark only (shaders/solver-bench.wgsl): one result per ray.
@group(1) @binding(2) var<storage, read_write> benchDistances: array<f32>;

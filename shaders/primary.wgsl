// The primary pass: one ray through each pixel centre of the traced box, marched in straight-line
// code (shaders/torus-march.wgsl) and shaded. A pixel whose march ends undecided is appended to
// the refine list, which the refine pass (shaders/refine.wgsl) draws, one quad per pixel, with
// the full search; what this pass wrote there is then replaced. With anti-aliasing it also
// writes each pixel's distance for the edge pass.

@group(1) @binding(0) var<storage, read_write> refineWriter: PixelListWriter;

// Lists the pixel at `point` (a pixel centre) for the refine pass. The list has room for every
// pixel of the picture, so it cannot overflow.
fn listForRefine(point: vec2f) {
  let index = atomicAdd(&refineWriter.vertexCount, 6u) / 6u;
  if (index < arrayLength(&refineWriter.entries)) {
    refineWriter.entries[index] = packPixel(vec2u(point));
  }
}

// The pixel's picture from the march; an undecided pixel is listed for the refine pass.
fn primarySample(point: vec2f) -> PixelSample {
  let ray = pictureRay(point);
  let hit = marchPicture(ray, classicPixel(point));
  if (!hit.certain) {
    listForRefine(point);
  }
  return shadeHit(ray, TorusHit(hit.found, hit.t), 1.0);
}

@fragment
fn primaryMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  return vec4f(primarySample(fragCoord.xy).colour, 1.0);
}

struct PictureOutput {
  @location(0) colour: vec4f,
  @location(1) distance: f32,  // -1 for a miss: read by the edge and supersampling passes
}

fn pictureOutput(sample: PixelSample) -> PictureOutput {
  return PictureOutput(vec4f(sample.colour, 1.0), select(-1.0, sample.distance, sample.found));
}

@fragment
fn primaryMainWithDistance(@builtin(position) fragCoord: vec4f) -> PictureOutput {
  return pictureOutput(primarySample(fragCoord.xy));
}

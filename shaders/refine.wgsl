// The refine pass: the pixels the primary pass's march left undecided (grazing rays, an eye inside
// the tube), traced again with the full search (shaders/torus-search.wgsl), which a GPU and a
// software rasteriser alike pay for only here. One indirect draw, a one-pixel quad per entry.

@group(1) @binding(1) var<storage, read> refineList: PixelList;

@vertex
fn refineVertex(@builtin(vertex_index) vertex: u32) -> @builtin(position) vec4f {
  let index = vertex / 6u;
  if (index >= arrayLength(&refineList.entries)) {
    return vec4f(2.0, 2.0, 0.0, 1.0);
  }
  return rectangleCorner(unpackPixel(refineList.entries[index]), 1.0, vertex, frame.targetSize);
}

fn refinedSample(point: vec2f) -> PixelSample {
  let ray = pictureRay(point);
  return shadeHit(ray, searchPicture(ray, classicPixel(point)), 1.0);
}

@fragment
fn refineMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  return vec4f(refinedSample(fragCoord.xy).colour, 1.0);
}

@fragment
fn refineMainWithDistance(@builtin(position) fragCoord: vec4f) -> PictureOutput {
  return pictureOutput(refinedSample(fragCoord.xy));
}

// The supersampling pass of the anti-aliasing: the 2×2 blocks the edge pass listed, each pixel
// traced again with AA_SAMPLES rays and averaged in linear light (the mask view shows the covered
// fraction). Edge rays graze the surface, where the march rarely decides within its steps, so
// they take the full search. One indirect draw, a 2×2 quad per listed block.

@group(1) @binding(2) var<storage, read> edgeList: PixelList;

@vertex
fn edgeBlockVertex(@builtin(vertex_index) vertex: u32) -> @builtin(position) vec4f {
  let index = vertex / 6u;
  if (index >= arrayLength(&edgeList.entries)) {
    return vec4f(2.0, 2.0, 0.0, 1.0);
  }
  return rectangleCorner(unpackPixel(edgeList.entries[index]), 2.0, vertex, frame.targetSize);
}

const AA_SAMPLES: i32 = 16;

// Sample k of 16 in the unit pixel: stratified in 4×4 cells and, within them, in x and in y alone
// (one sample per sixteenth of each axis), so near-horizontal and near-vertical edges resolve too.
fn subsampleOffset(k: i32) -> vec2f {
  let i = f32(k % 4);
  let j = f32(k / 4);
  return vec2f(i + (j + 0.5) / 4.0, j + (i + 0.5) / 4.0) / 4.0;
}

@fragment
fn supersampleMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let corner = fragCoord.xy - 0.5;
  var sum = vec3f(0.0);
  for (var k = 0; k < AA_SAMPLES; k++) {
    let ray = pictureRay(corner + subsampleOffset(k));
    sum += shadeHit(ray, searchPicture(ray), 0.25).colour;
  }
  return vec4f(sum / f32(AA_SAMPLES), 1.0);
}

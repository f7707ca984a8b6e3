// The supersampling pass of the anti-aliasing: the 2×2 blocks the edge pass listed, each pixel
// traced again with AA_SAMPLES rays, each shaded, averaged in linear light (the mask view shows
// the covered fraction). The rays take the march alone: where it ends undecided (a ray grazing a
// tube) its guess stands, an error of at most one ray in the average. One indirect draw, a 2×2
// quad per listed block.

@group(1) @binding(2) var<storage, read> edgeList: PixelList;

@vertex
fn edgeBlockVertex(@builtin(vertex_index) vertex: u32) -> @builtin(position) vec4f {
  let index = vertex / 6u;
  if (index >= arrayLength(&edgeList.entries)) {
    return vec4f(2.0, 2.0, 0.0, 1.0);
  }
  return rectangleCorner(unpackPixel(edgeList.entries[index]), 2.0, vertex, frame.targetSize);
}

const AA_SAMPLES: i32 = 8;

// Sample k of 8 in the unit pixel: the standard 8× multisample pattern, one sample in each row
// and each column of an 8×8 grid, spread so that edges at any angle resolve.
fn subsampleOffset(k: i32) -> vec2f {
  let pattern = array<vec2f, 8>(vec2f(1.0, -3.0), vec2f(-1.0, 3.0), vec2f(5.0, 1.0), vec2f(-3.0, -5.0),
                                vec2f(-5.0, 5.0), vec2f(-7.0, -1.0), vec2f(3.0, 7.0), vec2f(7.0, -7.0));
  return (pattern[k] + 8.0) / 16.0;
}

@fragment
fn supersampleMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let corner = fragCoord.xy - 0.5;
  // Every ray of the pixel takes the solver of the pixel's centre.
  let classic = classicPixel(fragCoord.xy);
  var sum = vec3f(0.0);
  for (var k = 0; k < AA_SAMPLES; k++) {
    let ray = pictureRay(corner + subsampleOffset(k));
    let hit = marchPicture(ray, classic);
    // Each ray stands for an eighth of the pixel: a texture footprint of about 0.35 of its side.
    sum += shadeHit(ray, TorusHit(hit.found, hit.t), 0.35).colour;
  }
  return vec4f(sum / f32(AA_SAMPLES), 1.0);
}

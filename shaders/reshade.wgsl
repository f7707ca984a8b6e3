// The reshade pass: a moving frame whose surface stands where the last anti-aliased frame found it
// (a torus turning about its own axis in a still camera) takes each pixel's eye-to-hit distance
// from that frame instead of solving again, and shades it with this frame's pose, light and
// texture. Only the edges differ from the full picture: each pixel is one ray, not supersampled.
// It draws only the 32×32 tiles that hold a hit: a tile pass marks them once per held geometry,
// and the pass clears the rest to the miss colour, which a software rasteriser then never shades.

@group(1) @binding(3) var heldDistance: texture_2d<f32>;  // R = 1 units; -1 for a miss
@group(1) @binding(5) var tileCover: texture_2d<f32>;     // > 0 where the tile holds a hit

// The tile side; src/gpu/render-targets.ts sizes the tile texture by the same one.
const RESHADE_TILE: u32 = 32u;

// One fragment per tile: whether any of its pixels holds a hit.
@fragment
fn coverTileMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let size = vec2u(textureDimensions(heldDistance, 0));
  let origin = vec2u(fragCoord.xy) * RESHADE_TILE;
  let end = min(origin + vec2u(RESHADE_TILE), size);
  var hit = false;
  for (var y = origin.y; y < end.y; y++) {
    for (var x = origin.x; x < end.x; x++) {
      hit = hit || textureLoad(heldDistance, vec2u(x, y), 0).r >= 0.0;
    }
  }
  return vec4f(select(0.0, 1.0, hit), 0.0, 0.0, 1.0);
}

// Corner `vertex % 6` of tile `vertex / 6` (row by row), or a point off screen for a tile without
// a hit. One draw of 6 vertices per tile, not instances: a software rasteriser sets up each
// instance as a draw of its own.
@vertex
fn reshadeTileVertex(@builtin(vertex_index) vertex: u32) -> @builtin(position) vec4f {
  let columns = textureDimensions(tileCover, 0).x;
  let index = vertex / 6u;
  let tile = vec2u(index % columns, index / columns);
  if (textureLoad(tileCover, tile, 0).r <= 0.0) {
    return vec4f(2.0, 2.0, 0.0, 1.0);
  }
  return rectangleCorner(vec2f(tile * RESHADE_TILE), f32(RESHADE_TILE), vertex, frame.targetSize);
}

@fragment
fn reshadeMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let distance = textureLoad(heldDistance, vec2i(fragCoord.xy), 0).r;
  let ray = pictureRay(fragCoord.xy);
  return vec4f(shadeHit(ray, TorusHit(distance >= 0.0, ray.tMin + distance), 1.0).colour, 1.0);
}

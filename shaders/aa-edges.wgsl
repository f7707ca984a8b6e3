// Edge pass of the anti-aliasing, a compute pass over the traced box in 2×2 blocks (the quads a
// rasteriser shades together): lists each block near an edge, so that only those are traced
// again with 8 rays per pixel. A block is near an edge when the 4×4 window around it (every
// neighbour of its four pixels) holds both hits and misses (a silhouette) or hit distances more
// than 5 % apart (a tube in front of another part of the torus). Distances come from the primary
// and refine passes (-1 a miss). Straight-line code: sixteen loads and a running min and max.

@group(0) @binding(0) var primaryDistance: texture_2d<f32>;
@group(0) @binding(1) var<storage, read_write> edgeWriter: PixelListWriter;
@group(0) @binding(2) var<uniform> edgeBox: vec4u;  // x, y, width, height of the traced box

const EDGE_DISTANCE_JUMP: f32 = 0.05;

// (nearest hit, farthest hit, misses) of a window so far, with the distance `d` taken in.
fn takeIn(window: vec3f, d: f32) -> vec3f {
  let hit = d >= 0.0;
  return vec3f(select(window.x, min(window.x, d), hit), select(window.y, max(window.y, d), hit), window.z + select(1.0, 0.0, hit));
}

fn distanceAt(at: vec2i, size: vec2i) -> f32 {
  return textureLoad(primaryDistance, clamp(at, vec2i(0), size - 1), 0).r;
}

// The window's row `y`: four pixels from x - 1.
fn takeRow(window: vec3f, block: vec2i, y: i32, size: vec2i) -> vec3f {
  let a = takeIn(window, distanceAt(vec2i(block.x - 1, y), size));
  let b = takeIn(a, distanceAt(vec2i(block.x, y), size));
  let c = takeIn(b, distanceAt(vec2i(block.x + 1, y), size));
  return takeIn(c, distanceAt(vec2i(block.x + 2, y), size));
}

@compute @workgroup_size(8, 8)
fn edgeMain(@builtin(global_invocation_id) id: vec3u) {
  // Blocks start on even pixels of the framebuffer, as the rasteriser's quads do.
  let block = (vec2i(edgeBox.xy) & vec2i(-2)) + 2 * vec2i(id.xy);
  let end = vec2i(edgeBox.xy + edgeBox.zw);
  if (block.x >= end.x || block.y >= end.y) {
    return;
  }
  let size = vec2i(textureDimensions(primaryDistance));
  let empty = vec3f(3.4e38, -1.0, 0.0);
  let window = takeRow(takeRow(takeRow(takeRow(empty, block, block.y - 1, size), block, block.y, size), block, block.y + 1, size),
                       block, block.y + 2, size);
  let hits = window.y >= 0.0;
  let silhouette = hits && window.z > 0.0;
  let step = hits && window.y - window.x > EDGE_DISTANCE_JUMP * window.x;
  if (!silhouette && !step) {
    return;
  }
  let index = atomicAdd(&edgeWriter.vertexCount, 6u) / 6u;
  if (index < arrayLength(&edgeWriter.entries)) {
    edgeWriter.entries[index] = packPixel(vec2u(block));
  }
}

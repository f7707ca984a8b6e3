// Edge pass of the anti-aliasing, a compute pass over the traced box in 2×2 blocks (the quads a
// rasteriser shades together): lists each block holding an edge pixel, so that only those are
// traced again with 16 rays per pixel. A pixel is an edge when one of its 8 neighbours differs in
// hit or miss (a silhouette) or, both hits, in distance by more than 5 % (a tube in front of
// another part of the torus). Distances come from the primary and refine passes (-1 a miss).

@group(0) @binding(0) var primaryDistance: texture_2d<f32>;
@group(0) @binding(1) var<storage, read_write> edgeWriter: PixelListWriter;
@group(0) @binding(2) var<uniform> edgeBox: vec4u;  // x, y, width, height of the traced box

const EDGE_DISTANCE_JUMP: f32 = 0.05;

fn differs(own: f32, other: f32) -> bool {
  let silhouette = (own < 0.0) != (other < 0.0);
  let step = own >= 0.0 && other >= 0.0 && abs(own - other) > EDGE_DISTANCE_JUMP * min(own, other);
  return silhouette || step;
}

@compute @workgroup_size(8, 8)
fn edgeMain(@builtin(global_invocation_id) id: vec3u) {
  // Blocks start on even pixels of the framebuffer, as the rasteriser's quads do.
  let block = (vec2i(edgeBox.xy) & vec2i(-2)) + 2 * vec2i(id.xy);
  let end = vec2i(edgeBox.xy + edgeBox.zw);
  if (block.x >= end.x || block.y >= end.y) {
    return;
  }
  // The 4×4 window around the block: every neighbour of its four pixels.
  let size = vec2i(textureDimensions(primaryDistance));
  var window: array<f32, 16>;
  for (var k = 0; k < 16; k++) {
    let at = clamp(block + vec2i(k % 4 - 1, k / 4 - 1), vec2i(0), size - 1);
    window[k] = textureLoad(primaryDistance, at, 0).r;
  }
  var edge = false;
  for (var p = 0; p < 4; p++) {
    let own = 5 + (p % 2) + 4 * (p / 2);
    for (var n = 0; n < 9; n++) {
      edge = edge || differs(window[own], window[own + (n % 3 - 1) + 4 * (n / 3 - 1)]);
    }
  }
  if (!edge) {
    return;
  }
  let index = atomicAdd(&edgeWriter.vertexCount, 6u) / 6u;
  if (index < arrayLength(&edgeWriter.entries)) {
    edgeWriter.entries[index] = packPixel(vec2u(block));
  }
}

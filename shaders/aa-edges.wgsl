// Edge pass of the anti-aliasing, a compute pass over the traced box in 2×2 blocks (the quads a
// rasteriser shades together): lists the runs of consecutive blocks along a row that hold an edge
// pixel, so that only they are traced again with 16 rays per pixel, in as few primitives as
// possible. A pixel is an edge when one of its 8 neighbours differs in hit or miss (a silhouette)
// or, both hits, in distance by more than 5 % (a tube in front of another part of the torus).

const EDGE_DISTANCE_JUMP: f32 = 0.05;

fn isEdge(centre: vec2i, size: vec2i) -> bool {
  let own = textureLoad(primaryDistance, clamp(centre, vec2i(0), size - 1), 0).r;
  var edge = false;
  for (var dy = -1; dy <= 1; dy++) {
    for (var dx = -1; dx <= 1; dx++) {
      let other = textureLoad(primaryDistance, clamp(centre + vec2i(dx, dy), vec2i(0), size - 1), 0).r;
      let silhouette = (own < 0.0) != (other < 0.0);
      let step = own >= 0.0 && other >= 0.0 && abs(own - other) > EDGE_DISTANCE_JUMP * min(own, other);
      edge = edge || silhouette || step;
    }
  }
  return edge;
}

// Longest run listed as one entry (the count has 6 bits).
const MAX_RUN: i32 = 63;

fn isEdgeBlock(block: vec2i, size: vec2i) -> bool {
  return isEdge(block, size) || isEdge(block + vec2i(1, 0), size) || isEdge(block + vec2i(0, 1), size) || isEdge(block + vec2i(1, 1), size);
}

@compute @workgroup_size(8, 8)
fn edgeMain(@builtin(global_invocation_id) id: vec3u) {
  // Blocks start on even pixels of the framebuffer, as the rasteriser's quads do.
  let first = vec2i(edgeBox.xy) & vec2i(-2);
  let block = first + 2 * vec2i(id.xy);
  let end = vec2i(edgeBox.xy + edgeBox.zw);
  if (block.x >= end.x || block.y >= end.y) {
    return;
  }
  let size = vec2i(textureDimensions(primaryDistance));
  // Only the first block of a run lists it, with the run's length.
  if (!isEdgeBlock(block, size) || (block.x - 2 >= first.x && isEdgeBlock(block - vec2i(2, 0), size))) {
    return;
  }
  var count = 1;
  while (count < MAX_RUN && block.x + 2 * count < end.x && isEdgeBlock(block + vec2i(2 * count, 0), size)) {
    count++;
  }
  let index = atomicAdd(&edgeListWriter.vertexCount, 6u) / 6u;
  if (index < arrayLength(&edgeListWriter.pixels)) {
    edgeListWriter.pixels[index] = u32(block.x) | (u32(block.y) << 13u) | (u32(count) << 26u);
  }
}

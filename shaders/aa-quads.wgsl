// Vertices of the supersampling pass: vertices 6i … 6i+5 are a square over the i-th listed 2×2
// block of edge pixels (two triangles), all in one draw, so the 16-ray fragment shader runs on
// edge blocks only.
// A list that overflowed its buffer draws nothing for the pixels it could not hold.

@vertex
fn edgeQuadVertex(@builtin(vertex_index) vertex: u32) -> @builtin(position) vec4f {
  let index = vertex / 6u;
  let corner = vertex % 6u;
  if (index >= arrayLength(&edgeList.pixels)) {
    return vec4f(2.0, 2.0, 0.0, 1.0);
  }
  let packed = edgeList.pixels[index];
  let pixel = vec2f(f32(packed & 0xffffu), f32(packed >> 16u));
  // Corners of the two triangles (0,0) (1,0) (0,1) / (0,1) (1,0) (1,1), in blocks.
  let offsets = array<vec2f, 6>(vec2f(0.0, 0.0), vec2f(1.0, 0.0), vec2f(0.0, 1.0), vec2f(0.0, 1.0), vec2f(1.0, 0.0), vec2f(1.0, 1.0));
  let position = (pixel + 2.0 * offsets[corner]) / frame.viewportSize;
  return vec4f(position.x * 2.0 - 1.0, 1.0 - position.y * 2.0, 0.0, 1.0);
}

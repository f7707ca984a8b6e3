// Vertices of the supersampling pass: vertices 6i … 6i+5 are a rectangle over the i-th listed run
// of 2×2 blocks of edge pixels (two triangles), all in one draw, so the 16-ray fragment shader
// runs on edge blocks only.
// A list that overflowed its buffer draws nothing for the pixels it could not hold.

@vertex
fn edgeQuadVertex(@builtin(vertex_index) vertex: u32) -> @builtin(position) vec4f {
  let index = vertex / 6u;
  let corner = vertex % 6u;
  if (index >= arrayLength(&edgeList.pixels)) {
    return vec4f(2.0, 2.0, 0.0, 1.0);
  }
  let packed = edgeList.pixels[index];
  let pixel = vec2f(f32(packed & 0x1fffu), f32((packed >> 13u) & 0x1fffu));
  let extent = vec2f(2.0 * f32(packed >> 26u), 2.0);
  // Corners of the two triangles (0,0) (1,0) (0,1) / (0,1) (1,0) (1,1), scaled to the run.
  let offsets = array<vec2f, 6>(vec2f(0.0, 0.0), vec2f(1.0, 0.0), vec2f(0.0, 1.0), vec2f(0.0, 1.0), vec2f(1.0, 0.0), vec2f(1.0, 1.0));
  let position = (pixel + extent * offsets[corner]) / frame.viewportSize;
  return vec4f(position.x * 2.0 - 1.0, 1.0 - position.y * 2.0, 0.0, 1.0);
}

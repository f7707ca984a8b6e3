// A list of pixels (or 2×2 blocks) that one pass appends to and a later pass draws: its head is
// the indirect draw of that pass, 6 vertices (a rectangle, two triangles) per entry, all in a
// single draw of vertexCount = 6 · entries. An entry packs x | y << 16.

struct PixelList {
  vertexCount: u32,
  instanceCount: u32,
  firstVertex: u32,
  firstInstance: u32,
  entries: array<u32>,
}

struct PixelListWriter {
  vertexCount: atomic<u32>,
  instanceCount: u32,
  firstVertex: u32,
  firstInstance: u32,
  entries: array<u32>,
}

fn packPixel(pixel: vec2u) -> u32 {
  return pixel.x | (pixel.y << 16u);
}

fn unpackPixel(entry: u32) -> vec2f {
  return vec2f(f32(entry & 0xffffu), f32(entry >> 16u));
}

// Corner `vertex % 6` of the rectangle `extent` pixels wide at `pixel`, in clip space of a
// viewport `viewportSize` pixels large: triangles (0,0) (1,0) (0,1) and (0,1) (1,0) (1,1).
fn rectangleCorner(pixel: vec2f, extent: f32, vertex: u32, viewportSize: vec2f) -> vec4f {
  let corners = array<vec2f, 6>(vec2f(0.0, 0.0), vec2f(1.0, 0.0), vec2f(0.0, 1.0), vec2f(0.0, 1.0), vec2f(1.0, 0.0), vec2f(1.0, 1.0));
  let position = (pixel + extent * corners[vertex % 6u]) / viewportSize;
  return vec4f(position.x * 2.0 - 1.0, 1.0 - position.y * 2.0, 0.0, 1.0);
}

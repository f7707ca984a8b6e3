// The reshade pass: a moving frame whose surface stands where the last anti-aliased frame found it
// (a torus turning about its own axis in a still camera) takes each pixel's eye-to-hit distance
// from that frame instead of solving again, and shades it with this frame's pose, light and
// texture. Only the edges differ from the full picture: each pixel is one ray, not supersampled.

@group(1) @binding(3) var heldDistance: texture_2d<f32>;  // R = 1 units; -1 for a miss

@fragment
fn reshadeMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let distance = textureLoad(heldDistance, vec2i(fragCoord.xy), 0).r;
  let ray = pictureRay(fragCoord.xy);
  return vec4f(shadeHit(ray, TorusHit(distance >= 0.0, ray.tMin + distance), 1.0).colour, 1.0);
}

// Mip generation only: each texel of level L+1 is the average of the 2×2 texels of level L under
// it, read with one bilinear sample at their shared corner through `patternTexture` (bound to a
// view of level L alone) and `patternSampler` (linear). Views are sRGB, so averaging is linear.

@fragment
fn mipmapMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let sourceSize = vec2f(textureDimensions(patternTexture));
  return textureSampleLevel(patternTexture, patternSampler, fragCoord.xy * 2.0 / sourceSize, 0.0);
}

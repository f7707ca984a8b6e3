// The upscale pass of the adaptive render scale: the picture traced into the top-left part of a
// kept target (its viewport, `tracedSize` pixels) stretched over the whole output with bilinear
// filtering, in linear light (both are read and written through sRGB views). Samples stay half a
// texel inside the traced part, so nothing outside it bleeds in.

@group(0) @binding(0) var scaledPicture: texture_2d<f32>;
@group(0) @binding(1) var scaledSampler: sampler;
@group(0) @binding(2) var<uniform> scaledArea: vec4f;  // traced width and height, output width and height

@fragment
fn upscaleMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let traced = scaledArea.xy;
  let texel = clamp(fragCoord.xy * traced / scaledArea.zw, vec2f(0.5), traced - 0.5);
  return textureSampleLevel(scaledPicture, scaledSampler, texel / vec2f(textureDimensions(scaledPicture)), 0.0);
}

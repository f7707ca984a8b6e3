// Benchmark floor only: the cheapest full-screen pass, one constant colour per pixel. The ray
// tracer's cost is reported as a ratio to this pass in the same browser.

@fragment
fn constantColourMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  return vec4f(0.2, 0.3, 0.4, 1.0);
}

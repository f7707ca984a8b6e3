// Benchmark peer only: what most WebGPU and WebGL tori do, as one plain full-screen pass: the
// classic closed-form solve (shaders/classic-torus.wgsl) from the eye for every pixel, Lambert
// light with ambient, the normal from the implicit function, and a gamma of 1/2.2 in the shader.
// No texture, no bounds in screen space, no refinement. The app's frames are timed against it.

@fragment
fn peerMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let ray = primaryRay(fragCoord.xy, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                       frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
  let radii = vec2f(frame.majorRadius, frame.minorRadius * frame.majorRadius);
  let eye = frame.eyeInObject * frame.majorRadius;
  let t = classicTorusIntersect(eye, ray.dir, radii);
  let p = eye + t * ray.dir;
  let normal = normalize(p * (dot(p, p) - radii.y * radii.y - radii.x * radii.x * vec3f(1.0, -1.0, 1.0)));
  let light = frame.albedo * (frame.ambient + (1.0 - frame.ambient) * max(dot(normal, frame.lightInObject), 0.0));
  let colour = select(frame.background, light, t > 0.0);
  return vec4f(pow(colour, vec3f(1.0 / 2.2)), 1.0);
}

// Benchmark only: the intersection alone, in a compute pass, for every pixel ray of the camera in
// `frame` (viewportSize gives the ray count). Each invocation writes its hit distance (or -1) so
// that no work can be optimised away.

// Run the closed-form baseline instead of the robust solver.
override BENCH_CLASSIC: bool = false;

@compute @workgroup_size(128)
fn solverBenchMain(@builtin(global_invocation_id) id: vec3u) {
  let width = u32(frame.viewportSize.x);
  let count = width * u32(frame.viewportSize.y);
  if (id.x >= count) {
    return;
  }
  let pixel = vec2f(f32(id.x % width) + 0.5, f32(id.x / width) + 0.5);
  let ray = primaryRay(pixel, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                       frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
  var distance = -1.0;
  if (BENCH_CLASSIC) {
    distance = classicTorusIntersect(frame.eyeInObject * frame.majorRadius, ray.dir,
                                     vec2f(frame.majorRadius, frame.minorRadius * frame.majorRadius));
  } else {
    let hit = intersectTorus(ray, frame.minorRadius);
    distance = select(-1.0, (hit.t - ray.tMin) * frame.majorRadius, hit.found);
  }
  benchDistances[id.x] = distance;
}

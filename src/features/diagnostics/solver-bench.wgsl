// Benchmark and twin check only: the intersection alone, in compute passes, for every pixel ray of
// the camera in `frame` (viewportSize gives the ray count), with everything the solver needs: the
// march for every ray, then the full search for the rays it left undecided (listed, and
// dispatched indirectly). Each ray's world distance (or -1) is written, so no work can be
// optimised away, with whether the march decided it (1) or the full search (0).

// Run the closed-form baseline instead (one pass, as published).
override BENCH_CLASSIC: bool = false;

struct RayList {
  workgroups: atomic<u32>,  // the indirect dispatch of the second pass: x, y, z
  y: u32,
  z: u32,
  count: atomic<u32>,
  rays: array<u32>,
}

// The list as the second pass reads it, beside its indirect dispatch (which cannot share a pass
// with a writable binding of the same buffer).
struct RayListView {
  workgroups: u32,
  y: u32,
  z: u32,
  count: u32,
  rays: array<u32>,
}

@group(1) @binding(0) var<storage, read_write> benchResults: array<vec2f>;
@group(1) @binding(1) var<storage, read_write> undecided: RayList;
@group(1) @binding(2) var<storage, read> undecidedRays: RayListView;

const BENCH_WORKGROUP: u32 = 64u;

fn benchRay(index: u32) -> TraceRay {
  let width = u32(frame.viewportSize.x);
  let pixel = vec2f(f32(index % width) + 0.5, f32(index / width) + 0.5);
  return primaryRay(pixel, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                    frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
}

fn worldDistance(ray: TraceRay, found: bool, t: f32) -> f32 {
  return select(-1.0, (t - ray.tMin) * frame.majorRadius, found);
}

@compute @workgroup_size(64)
fn benchMarch(@builtin(global_invocation_id) cell: vec3u) {
  // One row of workgroups per row of pixels.
  let width = u32(frame.viewportSize.x);
  if (cell.x >= width || cell.y >= u32(frame.viewportSize.y)) {
    return;
  }
  let index = cell.y * width + cell.x;
  let ray = benchRay(index);
  if (BENCH_CLASSIC) {
    let t = classicTorusIntersect(frame.eyeInObject * frame.majorRadius, ray.dir,
                                  vec2f(frame.majorRadius, frame.minorRadius * frame.majorRadius));
    benchResults[index] = vec2f(select(-1.0, t, t > 0.0), 1.0);
    return;
  }
  let hit = marchTorus(ray, frame.minorRadius, frame.cutNormal);
  benchResults[index] = vec2f(worldDistance(ray, hit.found, hit.t), 1.0);
  if (!hit.certain) {
    let slot = atomicAdd(&undecided.count, 1u);
    if (slot % BENCH_WORKGROUP == 0u) {
      atomicAdd(&undecided.workgroups, 1u);
    }
    undecided.rays[slot] = index;
  }
}

@compute @workgroup_size(64)
fn benchSearch(@builtin(global_invocation_id) id: vec3u) {
  if (id.x >= undecidedRays.count) {
    return;
  }
  let index = undecidedRays.rays[id.x];
  let ray = benchRay(index);
  let hit = searchTorus(ray, frame.minorRadius, frame.cutNormal);
  benchResults[index] = vec2f(worldDistance(ray, hit.found, hit.t), 0.0);
}

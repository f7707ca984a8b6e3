// The split picture's count: for every pixel centre of the picture in `frame`, both solvers, as
// the picture's passes run them (the robust march, the full search where it is undecided; the
// closed form as published), and one count of the pixels where they disagree: a hit against a
// miss, or hit normals more than 2° apart (DISAGREE_COSINE). Also counted: the pixels either one hits.

struct DisagreementCounts {
  disagree: atomic<u32>,
  hitByEither: atomic<u32>,
}

@group(1) @binding(0) var<storage, read_write> counts: DisagreementCounts;

// cos 2°: the angle between two unit normals is above 2° when their dot product is below it.
const DISAGREE_COSINE: f32 = 0.99939082701909573;

// The robust solver's hit on `ray`: the march, else the full search.
fn robustHit(ray: TraceRay) -> TorusHit {
  let march = marchTorus(ray, frame.minorRadius, frame.cutNormal);
  if (march.certain) {
    return TorusHit(march.found, march.t);
  }
  return searchTorus(ray, frame.minorRadius, frame.cutNormal);
}

// The closed form's hit on `ray`, in the ray's own parameter (R = 1 units).
fn closedFormHit(ray: TraceRay) -> TorusHit {
  let t = classicTorusIntersect(frame.eyeInObject * frame.majorRadius, ray.dir,
                                vec2f(frame.majorRadius, frame.minorRadius * frame.majorRadius));
  return TorusHit(t > 0.0, ray.tMin + t / frame.majorRadius);
}

// Whether two hits of `ray` show different pictures: one a hit and the other a miss, or normals
// more than 2° apart.
fn hitsDisagree(ray: TraceRay, a: TorusHit, b: TorusHit) -> bool {
  if (a.found != b.found) {
    return true;
  }
  if (!a.found) {
    return false;
  }
  let na = torusNormal(ray.origin + a.t * ray.dir, frame.minorRadius);
  let nb = torusNormal(ray.origin + b.t * ray.dir, frame.minorRadius);
  return dot(na, nb) < DISAGREE_COSINE;
}

@compute @workgroup_size(8, 8)
fn countDisagreements(@builtin(global_invocation_id) cell: vec3u) {
  if (f32(cell.x) >= frame.viewportSize.x || f32(cell.y) >= frame.viewportSize.y) {
    return;
  }
  let pixel = vec2f(cell.xy) + 0.5;
  let ray = primaryRay(pixel, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                       frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
  let robust = robustHit(ray);
  let classic = closedFormHit(ray);
  if (robust.found || classic.found) {
    atomicAdd(&counts.hitByEither, 1u);
  }
  if (hitsDisagree(ray, robust, classic)) {
    atomicAdd(&counts.disagree, 1u);
  }
}

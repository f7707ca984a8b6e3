// The first-root march every pixel runs: the pieces and the monotone Newton steps of the full
// search (shaders/torus-search.wgsl), but a fixed number of steps in straight-line code, with
// no loop and no early exit. A software rasteriser executes every instruction for every pixel
// whatever the branches, and a GPU runs this in lock-step across a wave. The march moves right
// through the convex pieces (left from the end of the concave piece when F ≤ 0 there) and ends
// with a certificate: a root converged to within the step tolerance, or a proven miss, or
// undecided; undecided pixels get the full search in a second pass over just those pixels.

struct MarchHit {
  found: bool,
  t: f32,
  certain: bool,  // false: the march did not finish; run searchTorus for this ray
}

struct March {
  x: f32,         // where the march stands
  value: vec2f,   // (F, safe step) at x
  slope: f32,     // F'(x)
  end: f32,       // the right end of the piece being searched
  first: bool,    // still in the first convex piece
  backward: bool, // in the concave piece, moving left from its end
  missed: bool,   // the last convex piece has no root either: a proven miss
}

// One step. A convex piece that F leaves without a root (F turned upwards, or the march
// reached the piece's end above zero) hands over to `second`: the concave piece from its end
// if F ≤ 0 there, else the last convex piece. Newton never passes a root from the Fourier side;
// a step that would use a slope of the wrong sign stalls instead (the march then stays
// undecided). For thin tubes a step is at least |h|, which cannot cross the surface.
fn marchStep(m: March, second: March, ray: TraceRay, rho: f32, c: vec3f) -> March {
  let leave = m.value.x > 0.0 && (m.slope >= 0.0 || m.x >= m.end);
  let jump = leave && m.first;
  let x = select(m.x, second.x, jump);
  let value = select(m.value, second.value, jump);
  let slope = select(m.slope, second.slope, jump);
  let end = select(m.end, second.end, jump);
  let newton = select(0.0, -value.x / slope, slope < 0.0);
  let stride = select(-1.0, 1.0, newton >= 0.0) * max(abs(newton), abs(value.y));
  let next = min(x + stride, end);
  return March(next, torusSample(ray, next, rho, c), quarticSlope(next, c), end, m.first && !leave,
               select(m.backward, second.backward, jump), m.missed || (leave && !m.first));
}

// Steps of the march: a pipeline cannot loop without paying for the loop, so they are written
// out; src/scene/solver-constants.ts states the same count (MARCH_STEPS) for the CPU twin, and a
// unit test holds the two together.
fn marchTorus(ray: TraceRay, rho: f32) -> MarchHit {
  let q = torusQuartic(ray, rho);
  let c = q.coefficients;
  // Where the bounds cut the ray F ≥ 0 by construction: a negative value there is rounding.
  let start = torusSample(ray, q.lo, rho, c);
  let clamped = vec2f(select(start.x, max(start.x, 0.0), q.lo > ray.tMin), start.y);
  let end1 = torusSample(ray, q.cut1, rho, c);
  let atEnd = vec2f(select(end1.x, max(end1.x, 0.0), q.cut1 == q.hi), end1.y);
  let concaveRoot = atEnd.x <= 0.0;
  let second = March(q.cut1, atEnd, quarticSlope(q.cut1, c), select(q.hi, q.cut1, concaveRoot), false,
                     concaveRoot, false);
  let m0 = March(q.lo, clamped, quarticSlope(q.lo, c), q.cut0, true, false, false);
  let m1 = marchStep(m0, second, ray, rho, c);
  let m2 = marchStep(m1, second, ray, rho, c);
  let m3 = marchStep(m2, second, ray, rho, c);
  let m = marchStep(m3, second, ray, rho, c);

  let leave = m.value.x > 0.0 && (m.slope >= 0.0 || m.x >= m.end);
  let missed = m.missed || (leave && !m.first);
  // Converged: the next Newton step is within the tolerance; reached: a convex piece's march
  // stepped onto the root (F ≤ 0 by rounding).
  let tolerance = STEP_TOLERANCE * rho + STEP_FLOOR;
  let converged = abs(m.value.x) <= tolerance * abs(m.slope) || m.value.x == 0.0;
  let reached = !m.backward && m.value.x <= 0.0;
  let found = q.bounded && !missed && !leave && (converged || reached);
  // Starting inside the tube (F < 0 at the eye), the first root is where the ray leaves it:
  // the full search handles that.
  let inside = start.x < 0.0 && q.lo <= ray.tMin;
  let certain = !q.bounded || ((missed || found) && !inside);
  return MarchHit(found, m.x, certain);
}

// The first-root march every pixel runs: the pieces and the monotone Newton steps of the full
// search (shaders/torus-search.wgsl), but a fixed number of steps in straight-line code, with no
// loop and no early exit. A software rasteriser executes every instruction for every pixel
// whatever the branches, and a GPU runs this in lock-step across a wave. Two marches, each a
// plain Newton step repeated: one through the first convex piece, then one from the end of the
// concave piece (leftwards into it if F ≤ 0 there, else rightwards through the last piece). It
// ends with a certificate: a root converged to within the step tolerance, or a proven miss, or
// undecided; undecided pixels get the full search in a second pass over just those pixels.

struct MarchHit {
  found: bool,    // for an undecided ray, a guess (see marchGuess)
  t: f32,
  certain: bool,  // false: the march did not finish; run searchTorus for this ray
}

struct March {
  x: f32,
  value: vec2f,   // (F, safe step) at x
  slope: f32,     // F'(x)
  left: bool,     // F turned upwards, or reached `end`, above zero: no root in this convex piece
}

// One Newton step from the Fourier side, never past `end`. Newton never passes a root from that
// side; a step that would use a slope of the wrong sign stalls instead (the march then stays
// undecided). For thin tubes a step is at least |h|, which cannot cross the surface.
fn marchStep(m: March, end: f32, forward: bool, ray: TraceRay, rho: f32, c: vec3f) -> March {
  let left = m.left || (forward && m.value.x > 0.0 && (m.slope >= 0.0 || m.x >= end));
  let newton = select(0.0, -m.value.x / m.slope, m.slope < 0.0);
  var stride = newton;
  if (FACTORED_FIELD) {
    stride = select(-1.0, 1.0, newton >= 0.0) * max(abs(newton), abs(m.value.y));
  }
  let x = min(m.x + stride, end);
  return March(x, torusSample(ray, x, rho, c), torusSlope(ray, x, rho, c), left);
}

// Whether an undecided rightward march in a convex piece will meet a root: the quadratic model at
// its point, F + F'·d + F''·d²/2, dips below zero (F'' = 12t² + 2A). Close to a tangent, where the
// march is slow, that is where the answer lies; anti-aliasing's sub-rays go by it.
fn marchGuess(m: March, c: vec3f) -> bool {
  let curvature = max(12.0 * m.x * m.x + 2.0 * c.x, 1e-30);
  return m.value.x * curvature * 2.0 <= m.slope * m.slope;
}

// Where a converged march ends: its point plus the Newton step it has in hand (no new sample),
// which takes the error from the tolerance to about its square.
fn marchEnd(m: March, tolerance: f32) -> f32 {
  let newton = select(0.0, -m.value.x / m.slope, m.slope != 0.0);
  return m.x + clamp(newton, -tolerance, tolerance);
}

// The steps of the two marches are written out, as a pipeline cannot loop without paying for
// the loop; src/scene/solver-constants.ts states the same counts (MARCH_STEPS, MARCH_STEPS_AFTER)
// for the CPU twin, and a unit test holds the two together.
fn marchTorus(ray: TraceRay, rho: f32, keep: vec3f) -> MarchHit {
  let q = torusQuartic(ray, rho, keep);
  let c = q.coefficients;

  // The first convex piece, rightwards from lo; where the bounds cut the ray F ≥ 0 by
  // construction, so a negative value there is rounding.
  let start = torusSample(ray, q.lo, rho, c);
  let first0 = March(q.lo, vec2f(select(start.x, max(start.x, 0.0), q.loOnBounds), start.y), torusSlope(ray, q.lo, rho, c), false);
  let first1 = marchStep(first0, q.cut0, true, ray, rho, c);
  let first2 = marchStep(first1, q.cut0, true, ray, rho, c);
  let first3 = marchStep(first2, q.cut0, true, ray, rho, c);
  let first = marchStep(first3, q.cut0, true, ray, rho, c);
  let leftFirst = first.left || (first.value.x > 0.0 && (first.slope >= 0.0 || first.x >= q.cut0));

  // Then from the end of the concave piece: leftwards if the root is in it (F ≤ 0 there), else
  // rightwards through the last convex piece, to hi.
  let atEnd = torusSample(ray, q.cut1, rho, c);
  let endOnBounds = q.cut1 == q.hi && q.hiOnBounds;
  let concaveRoot = select(atEnd.x, max(atEnd.x, 0.0), endOnBounds) <= 0.0;
  let end = select(q.hi, q.cut1, concaveRoot);
  let forward = !concaveRoot;
  let last0 = March(q.cut1, vec2f(select(atEnd.x, max(atEnd.x, 0.0), endOnBounds), atEnd.y), torusSlope(ray, q.cut1, rho, c), false);
  let last1 = marchStep(last0, end, forward, ray, rho, c);
  let last2 = marchStep(last1, end, forward, ray, rho, c);
  let last = marchStep(last2, end, forward, ray, rho, c);
  let leftLast = last.left || (forward && last.value.x > 0.0 && (last.slope >= 0.0 || last.x >= end));

  // Converged: the next Newton step is within the tolerance; a rightward march that stepped onto
  // the root (F ≤ 0 by rounding) has reached it.
  let toleranceFirst = stepTolerance(ray, first.x, rho);
  let toleranceLast = stepTolerance(ray, last.x, rho);
  let doneFirst = abs(first.value.x) <= toleranceFirst * abs(first.slope) || first.value.x <= 0.0;
  let doneLast = abs(last.value.x) <= toleranceLast * abs(last.slope) || (forward && last.value.x <= 0.0);
  let inFirst = !leftFirst;
  let decided = select(leftLast || doneLast, doneFirst, inFirst);
  let guess = select(!forward || marchGuess(last, c), marchGuess(first, c), inFirst);
  let found = q.bounded && select(!leftLast, true, inFirst) && (decided || guess);
  // Starting inside the tube (F < 0 at the eye, or where the cut starts the ray), the first root
  // is where the ray leaves it: the full search handles that.
  let inside = start.x < 0.0 && !q.loOnBounds;
  return MarchHit(found, select(marchEnd(last, toleranceLast), marchEnd(first, toleranceFirst), inFirst),
                  !q.bounded || (decided && !inside));
}

// Ray–torus intersection in the torus frame: R = 1, tube radius rho, axis +Y.
//   F(p) = (|p|² + 1 - rho²)² - 4(x² + z²) = g·(g + 4s),  s = |p.xz|,  g = (s - 1)² + y² - rho².
// Along a ray re-origined at its closest approach to the centre (origin ⊥ dir, |dir| = 1), F is
// the depressed quartic t⁴ + A t² + B t + C. Its inflection points ±sqrt(-A/6) split the part
// of the ray inside the bounds into at most three pieces of one convexity. In each piece,
// Newton's method started from the end where F·F'' > 0 moves monotonically towards the root
// (Fourier's condition), so the first root is found left to right with no cubic solve and no
// trig. F is evaluated in its factored form, which keeps its accuracy relative to rho for thin
// tubes, and every step is at least the signed distance |h|, which can never cross the surface.

const ROOT_ITERATIONS: i32 = 24;

struct TorusHit {
  found: bool,
  t: f32,
}

const TORUS_MISS = TorusHit(false, 0.0);

// (F, h) at p: F in factored form, h = distance to the core circle minus rho.
fn torusField(p: vec3f, rho: f32) -> vec2f {
  let s = length(p.xz);
  let e = s - 1.0;
  let coreDistance = sqrt(e * e + p.y * p.y);
  let g = (coreDistance - rho) * (coreDistance + rho);
  return vec2f(g * (g + 4.0 * s), coreDistance - rho);
}

// F'(t) = 4t³ + 2At + B, with coefficients = (A, B).
fn torusSlope(t: f32, coefficients: vec2f) -> f32 {
  return (4.0 * t * t + 2.0 * coefficients.x) * t + coefficients.y;
}

// Parameter interval where |y0 + t·dy| ≤ rho, within the chord [-w, w]. A ray whose height changes
// by less than 1e-4·rho along the whole chord is treated as level (keeps the divisions bounded).
fn slabInterval(y0: f32, dy: f32, rho: f32, w: f32) -> vec2f {
  let levelTolerance = 1e-4 * rho;
  if (abs(dy) * w <= levelTolerance) {
    return select(vec2f(w, -w), vec2f(-w, w), abs(y0) - levelTolerance <= rho);
  }
  let t0 = (-rho - y0) / dy;
  let t1 = (rho - y0) / dy;
  return vec2f(min(t0, t1), max(t0, t1));
}

// First root of F in [a, b], a piece where sign(F'') = sigma; fa, fb = torusField at the ends.
fn rootInPiece(ray: TraceRay, coefficients: vec2f, rho: f32, a: f32, b: f32,
               fa: vec2f, fb: vec2f, sigma: f32) -> TorusHit {
  // Steps below this are converged: 1e-4 of the tube radius, or a few float32 ulps of R.
  let tolerance = 1e-4 * rho + 5e-7;
  if (fa.x == 0.0) {
    return TorusHit(true, a);
  }
  if (fa.x * sigma > 0.0) {
    // |F| grows away from a unless F heads towards zero: march from a, never past the root.
    var x = a;
    var f = fa;
    for (var i = 0; i < ROOT_ITERATIONS; i++) {
      let slope = torusSlope(x, coefficients);
      if (slope * sigma >= 0.0) {
        return TORUS_MISS;
      }
      let step = max(-f.x / slope, abs(f.y));
      x += step;
      if (x >= b) {
        // Passing b means no root before it, unless rounding put the root at b itself.
        return TorusHit(fb.x * sigma <= 0.0, b);
      }
      f = torusField(ray.origin + x * ray.dir, rho);
      if (step <= tolerance || f.x * sigma <= 0.0) {
        return TorusHit(true, x);
      }
    }
    // Still creeping into a near-tangent lobe: a grazing ray; hit only if within 0.1 % of rho.
    return TorusHit(abs(f.y) <= 1e-3 * rho, x);
  }
  // F crosses zero at most once here, and does so only if the far end lies on the sigma side.
  if (fb.x * sigma < 0.0) {
    return TORUS_MISS;
  }
  var x = b;
  var f = fb;
  for (var i = 0; i < ROOT_ITERATIONS; i++) {
    let slope = torusSlope(x, coefficients);
    let newton = select(0.0, f.x / slope, f.x * slope > 0.0);
    let step = max(newton, abs(f.y));
    x = max(x - step, a);
    f = torusField(ray.origin + x * ray.dir, rho);
    if (step <= tolerance || f.x * sigma <= 0.0 || x <= a) {
      break;
    }
  }
  return TorusHit(true, x);
}

// Smallest t > ray.tMin with ray.origin + t·ray.dir on the torus.
fn intersectTorus(ray: TraceRay, rho: f32) -> TorusHit {
  // Bounding sphere |p| ≤ 1 + rho: the chord is [-w, w] around the closest approach.
  let outer = 1.0 + rho;
  let m = dot(ray.origin, ray.origin);
  let chordSquared = outer * outer - m;
  if (chordSquared <= 0.0) {
    return TORUS_MISS;
  }
  let w = sqrt(chordSquared);
  let slab = slabInterval(ray.origin.y, ray.dir.y, rho, w);
  let lo = max(max(-w, ray.tMin), slab.x);
  let hi = min(w, slab.y);
  if (lo >= hi) {
    return TORUS_MISS;
  }

  // Depressed quartic: A = 2k - 4α, B = -8β with k = |o|² + 1 - rho², α = |dir.xz|², β = o.xz·dir.xz.
  let k = m + 1.0 - rho * rho;
  let coefficients = vec2f(2.0 * k - 4.0 * dot(ray.dir.xz, ray.dir.xz), -8.0 * dot(ray.origin.xz, ray.dir.xz));
  var cut0 = hi;
  var cut1 = hi;
  if (coefficients.x < 0.0) {
    let inflection = sqrt(-coefficients.x / 6.0);
    cut0 = clamp(-inflection, lo, hi);
    cut1 = clamp(inflection, lo, hi);
  }

  // Pieces [lo, cut0] convex, [cut0, cut1] concave, [cut1, hi] convex, searched left to right.
  // Where the bounds cut the ray, the torus is outside or touching (F ≥ 0): a negative F there is
  // rounding next to a root, so it counts as 0, a root at that end.
  var a = lo;
  var fa = torusField(ray.origin + a * ray.dir, rho);
  if (lo > ray.tMin) {
    fa.x = max(fa.x, 0.0);
  }
  for (var piece = 0; piece < 3; piece++) {
    var b = hi;
    if (piece == 0) {
      b = cut0;
    } else if (piece == 1) {
      b = cut1;
    }
    if (b > a) {
      var fb = torusField(ray.origin + b * ray.dir, rho);
      if (b == hi) {
        fb.x = max(fb.x, 0.0);
      }
      let hit = rootInPiece(ray, coefficients, rho, a, b, fa, fb, select(1.0, -1.0, piece == 1));
      if (hit.found) {
        return hit;
      }
      a = b;
      fa = fb;
    }
  }
  return TORUS_MISS;
}

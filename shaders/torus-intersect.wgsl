// Ray–torus intersection in the torus frame: R = 1, tube radius rho, axis +Y.
//   F(p) = (|p|² + 1 - rho²)² - 4(x² + z²) = g·(g + 4s),  s = |p.xz|,  g = (s - 1)² + y² - rho².
// Along a ray re-origined at its closest approach to the centre (origin ⊥ dir, |dir| = 1), F is
// the depressed quartic t⁴ + A t² + B t + C. Its inflection points ±sqrt(-A/6) split the part
// of the ray inside the bounds into at most three pieces of one convexity. In each piece,
// Newton's method started from the end where F·F'' > 0 moves monotonically towards the root
// (Fourier's condition), so the first root is found left to right with no cubic solve and no
// trig. For thin tubes F is evaluated in its factored form, which keeps its accuracy relative to
// rho, and every step is at least the signed distance |h|, which can never cross the surface.

// Newton steps allowed in each piece of the search.
const ROOT_ITERATIONS: i32 = 24;

// Pipeline constant, set for thin tubes (r/R < 0.05): evaluate F in its factored form from the
// point, accurate relative to rho. Otherwise F is the depressed quartic in t, whose float32
// rounding (about 1e-6) stays far below the smallest value F takes on a ray that misses the tube
// by 0.1 % of rho (about 8e-3·rho²); it needs no square roots.
override FACTORED_FIELD: bool = true;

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

// (F, safe step) at parameter t: factored F and |h| from the point, or the quartic and 0.
fn torusSample(ray: TraceRay, t: f32, rho: f32, coefficients: vec3f) -> vec2f {
  if (FACTORED_FIELD) {
    return torusField(ray.origin + t * ray.dir, rho);
  }
  let t2 = t * t;
  return vec2f((t2 + coefficients.x) * t2 + coefficients.y * t + coefficients.z, 0.0);
}

// F'(t) = 4t³ + 2At + B, with coefficients = (A, B, C).
fn torusSlope(t: f32, coefficients: vec3f) -> f32 {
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

// Smallest t > ray.tMin with ray.origin + t·ray.dir on the torus.
fn intersectTorus(ray: TraceRay, rho: f32) -> TorusHit {
  // Bounding sphere |p| ≤ 1 + rho: the chord is [-w, w] around the closest approach.
  let outer = 1.0 + rho;
  let m = dot(ray.origin, ray.origin);
  let chordSquared = outer * outer - m;
  let w = sqrt(max(chordSquared, 0.0));
  let slab = slabInterval(ray.origin.y, ray.dir.y, rho, w);
  let lo = max(max(-w, ray.tMin), slab.x);
  let hi = min(w, slab.y);
  if (chordSquared <= 0.0 || lo >= hi) {
    return TORUS_MISS;
  }

  // Depressed quartic t⁴ + At² + Bt + C: A = 2k - 4α, B = -8β, C = k² - 4γ with
  // k = |o|² + 1 - rho², α = |dir.xz|², β = o.xz·dir.xz, γ = |o.xz|².
  let k = m + 1.0 - rho * rho;
  let coefficients = vec3f(2.0 * k - 4.0 * dot(ray.dir.xz, ray.dir.xz), -8.0 * dot(ray.origin.xz, ray.dir.xz),
                           k * k - 4.0 * dot(ray.origin.xz, ray.origin.xz));
  let inflection = sqrt(max(-coefficients.x / 6.0, 0.0));
  let curved = coefficients.x < 0.0;
  // Pieces [lo, cut0] convex, [cut0, cut1] concave, [cut1, hi] convex, searched left to right.
  let cut0 = select(hi, clamp(-inflection, lo, hi), curved);
  let cut1 = select(hi, clamp(inflection, lo, hi), curved);
  // Steps below this are converged: 1e-4 of the tube radius, or a few float32 ulps of R.
  let tolerance = 1e-4 * rho + 5e-7;

  // Where the bounds cut the ray, the torus is outside or touching (F ≥ 0): a negative F there is
  // rounding next to a root, so it counts as 0, a root at that end.
  var a = lo;
  var fa = torusSample(ray, lo, rho, coefficients);
  if (lo > ray.tMin) {
    fa.x = max(fa.x, 0.0);
  }
  for (var piece = 0; piece < 3; piece++) {
    let b = select(select(hi, cut1, piece == 1), cut0, piece == 0);
    if (b > a) {
      var fb = torusSample(ray, b, rho, coefficients);
      if (b == hi) {
        fb.x = max(fb.x, 0.0);
      }
      let sigma = select(1.0, -1.0, piece == 1);
      if (fa.x == 0.0) {
        return TorusHit(true, a);
      }
      // March from a while F heads towards zero there (never past the root); else from b, if F
      // crosses zero in this piece at all.
      var dir = 0.0;
      if (fa.x * sigma > 0.0) {
        dir = 1.0;
      } else if (fb.x * sigma >= 0.0) {
        dir = -1.0;
      }
      var x = select(b, a, dir > 0.0);
      var f = select(fb, fa, dir > 0.0);
      for (var i = 0; i < ROOT_ITERATIONS && dir != 0.0; i++) {
        let slope = torusSlope(x, coefficients);
        if (dir > 0.0 && slope * sigma >= 0.0) {
          break;  // F turns back before reaching zero: no root in this piece
        }
        let divisor = select(1.0, slope, slope != 0.0);
        let newton = select(0.0, -dir * f.x / divisor, -dir * f.x * slope > 0.0);
        let step = max(newton, abs(f.y));
        x += dir * step;
        if (dir > 0.0 && x >= b) {
          // Passing b means no root before it, unless rounding put the root at b itself.
          if (fb.x * sigma <= 0.0) {
            return TorusHit(true, b);
          }
          break;
        }
        if (dir < 0.0) {
          x = max(x, a);
        }
        f = torusSample(ray, x, rho, coefficients);
        if (step <= tolerance || f.x * sigma <= 0.0 || (dir < 0.0 && x <= a)) {
          return TorusHit(true, x);
        }
        if (i == ROOT_ITERATIONS - 1) {
          // Out of steps: marching back always ends at the root; marching forward into a
          // near-tangent lobe is a grazing ray, a hit only within 0.1 % of rho.
          return TorusHit(dir < 0.0 || abs(f.y) <= 1e-3 * rho, x);
        }
      }
      a = b;
      fa = fb;
    }
  }
  return TORUS_MISS;
}

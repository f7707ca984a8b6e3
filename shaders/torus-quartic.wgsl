// The ray–torus quartic in the torus frame: R = 1, tube radius rho, axis +Y,
//   F(p) = (|p|² + 1 - rho²)² - 4(x² + z²) = g·(g + 4s),  s = |p.xz|,  g = (s - 1)² + y² - rho².
// Along a ray re-origined at its closest approach to the centre (origin ⊥ dir, |dir| = 1), F is
// the depressed quartic t⁴ + A t² + B t + C, O(1) however far away the eye is. Its inflection
// points ±sqrt(-A/6) cut the ray's span inside the bounds into at most three pieces of one
// convexity: convex [lo, cut0], concave [cut0, cut1], convex [cut1, hi]. Both searches start here.

// Pipeline constant, set for thin tubes (r/R below FACTORED_FIELD_BELOW): evaluate F in its
// factored form from the point, accurate relative to rho. Otherwise F is the depressed quartic
// in t, whose float32 rounding (about 1e-6) stays far below the smallest value F takes on a ray
// that misses the tube by 0.1 % of rho (about 8e-3·rho²); it needs no square roots.
override FACTORED_FIELD: bool = false;
// Pipeline constant, set for fat tubes (r/R from FAT_TUBE_FROM on: the fattest ring tori, the horn
// and the spindle tori, whose tube reaches or nearly reaches the axis): evaluate F and F' as the
// product of the two circle factors g_out·g_lemon (below), from the point. Near the axis both
// factors are small; each is accurate relative to its own size, where the depressed quartic's
// rounding (about 1e-6) blurs them (next to a singular point, normals 0.003° off instead of 0.3°).
override FAT_TUBE: bool = false;
// Newton steps below STEP_TOLERANCE·rho + STEP_FLOOR are converged: 1e-4 of the tube radius, or
// a few float32 ulps of R. Pipeline constants, from src/scene/solver-constants.ts.
override STEP_TOLERANCE: f32 = 1e-4;
override STEP_FLOOR: f32 = 5e-7;
// Fat tubes, near the axis: there the normal turns by (move)/s for a move across the surface at
// distance s from the axis, so a step also counts as converged only below AXIS_TOLERANCE·s.
override AXIS_TOLERANCE: f32 = 1e-3;

struct TorusHit {
  found: bool,
  t: f32,
}

const TORUS_MISS = TorusHit(false, 0.0);

struct TorusQuartic {
  coefficients: vec3f,  // (A, B, C)
  lo: f32,              // the span inside the bounding sphere and the slab |y| ≤ rho, lo ≥ tMin
  hi: f32,              // (and inside the kept half, with the cut)
  cut0: f32,            // inflection points, clamped to [lo, hi]
  cut1: f32,
  bounded: bool,        // lo < hi: the ray can meet the torus at all
  loOnBounds: bool,     // lo is where the bounds cut the ray, so F ≥ 0 there (not the eye, not the cut)
  hiOnBounds: bool,
}

// F(t) = ((t² + A)·t + B)·t + C.
fn quarticValue(t: f32, c: vec3f) -> f32 {
  return ((t * t + c.x) * t + c.y) * t + c.z;
}

// F'(t) = (4t² + 2A)·t + B.
fn quarticSlope(t: f32, c: vec3f) -> f32 {
  return (4.0 * t * t + 2.0 * c.x) * t + c.y;
}

// (F, h) at p: F in factored form, h = distance to the core circle minus rho (a step of |h|
// cannot cross the surface).
fn torusField(p: vec3f, rho: f32) -> vec2f {
  let s = length(p.xz);
  let e = s - 1.0;
  let coreDistance = sqrt(e * e + p.y * p.y);
  let g = (coreDistance - rho) * (coreDistance + rho);
  return vec2f(g * (g + 4.0 * s), coreDistance - rho);
}

// The circle factors of F at p: F = g_out·g_lemon with
//   g_out = |p|² - 2s + (1 - rho²) = (s - 1)² + y² - rho²    (zero on the outer part),
//   g_lemon = |p|² + 2s + (1 - rho²) = (s + 1)² + y² - rho²  (zero on the lemon, rho > 1).
// Each is a sum of terms no larger than |p|² + 2s + |1 - rho²|, so near the axis it keeps its
// accuracy relative to that size; 1 - rho² is formed as (1 - rho)(1 + rho), exact to rounding.
fn circleFactors(p: vec3f, rho: f32) -> vec2f {
  let s = length(p.xz);
  let m = dot(p, p) + (1.0 - rho) * (1.0 + rho);
  return vec2f(m - 2.0 * s, m + 2.0 * s);
}

// F' along unit `dir` at p from the circle factors: g' = 2 p·dir ∓ 2 (p.xz·dir.xz)/s; the ratio
// is at most |dir.xz| in size, which also bounds it on the axis (s = 0).
fn circleFactorsSlope(p: vec3f, dir: vec3f, rho: f32) -> f32 {
  let g = circleFactors(p, rho);
  let s = length(p.xz);
  let across = clamp(dot(p.xz, dir.xz) / select(s, 1.0, s == 0.0), -1.0, 1.0);
  let along = dot(p, dir);
  return 2.0 * ((along - across) * g.y + (along + across) * g.x);
}

// (F, safe step) at parameter t: factored F and |h| from the point, the circle factors' product
// and 0, or the quartic and 0.
fn torusSample(ray: TraceRay, t: f32, rho: f32, c: vec3f) -> vec2f {
  if (FACTORED_FIELD) {
    return torusField(ray.origin + t * ray.dir, rho);
  }
  if (FAT_TUBE) {
    let g = circleFactors(ray.origin + t * ray.dir, rho);
    return vec2f(g.x * g.y, 0.0);
  }
  return vec2f(quarticValue(t, c), 0.0);
}

// The step below which a Newton step at parameter t is converged.
fn stepTolerance(ray: TraceRay, t: f32, rho: f32) -> f32 {
  let tolerance = STEP_TOLERANCE * rho + STEP_FLOOR;
  if (FAT_TUBE) {
    let s = length((ray.origin + t * ray.dir).xz);
    return min(tolerance, AXIS_TOLERANCE * s + STEP_FLOOR);
  }
  return tolerance;
}

// F'(t): from the circle factors for fat tubes, else the quartic's.
fn torusSlope(ray: TraceRay, t: f32, rho: f32, c: vec3f) -> f32 {
  if (FAT_TUBE) {
    return circleFactorsSlope(ray.origin + t * ray.dir, ray.dir, rho);
  }
  return quarticSlope(t, c);
}

// The span of the ray inside the bounding sphere |p| ≤ 1 + rho (the chord [-w, w] around the
// closest approach) and the slab |y| ≤ rho, after tMin (and, with the cut, inside the half that
// `keep` keeps, shaders/torus-cut.wgsl), and the quartic's pieces within it. A ray whose height
// changes by less than 1e-4·rho along the whole chord counts as level, which keeps the slab's
// divisions bounded; no branch, so the code is the same for every pixel.
fn torusQuartic(ray: TraceRay, rho: f32, keep: vec3f) -> TorusQuartic {
  let outer = 1.0 + rho;
  let m = dot(ray.origin, ray.origin);
  let chordSquared = outer * outer - m;
  let w = sqrt(max(chordSquared, 0.0));
  let levelTolerance = 1e-4 * rho;
  let level = abs(ray.dir.y) * w <= levelTolerance;
  let inverse = 1.0 / select(ray.dir.y, 1.0, level);
  let enter = (-rho - ray.origin.y) * inverse;
  let leave = (rho - ray.origin.y) * inverse;
  let withinSlab = abs(ray.origin.y) - levelTolerance <= rho;
  let slabLo = select(min(enter, leave), select(w, -w, withinSlab), level);
  let slabHi = select(max(enter, leave), select(-w, w, withinSlab), level);
  var lo = max(max(-w, ray.tMin), slabLo);
  var hi = min(w, slabHi);
  var loOnBounds = lo > ray.tMin;
  var hiOnBounds = true;
  if (CUT) {
    let kept = keptSpan(ray.origin, ray.dir, keep);
    loOnBounds = loOnBounds && lo > kept.x;
    hiOnBounds = hi < kept.y;
    lo = max(lo, kept.x);
    hi = min(hi, kept.y);
  }

  // A = 2k - 4α, B = -8β, C = k² - 4γ with k = |o|² + 1 - rho², α = |dir.xz|², β = o.xz·dir.xz,
  // γ = |o.xz|².
  let k = m + 1.0 - rho * rho;
  let c = vec3f(2.0 * k - 4.0 * dot(ray.dir.xz, ray.dir.xz), -8.0 * dot(ray.origin.xz, ray.dir.xz),
                k * k - 4.0 * dot(ray.origin.xz, ray.origin.xz));
  let inflection = sqrt(max(c.x * (-1.0 / 6.0), 0.0));
  let curved = c.x < 0.0;
  let cut0 = select(hi, clamp(-inflection, lo, hi), curved);
  let cut1 = select(hi, clamp(inflection, lo, hi), curved);
  return TorusQuartic(c, lo, hi, cut0, cut1, chordSquared > 0.0 && lo < hi, loOnBounds, hiOnBounds);
}

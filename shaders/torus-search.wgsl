// The full first-root search, for the pixels the straight-line march leaves undecided (and for
// the ray inspector): the pieces of the quartic searched left to right; in each, Newton's method
// started from the end where F·F'' > 0 moves monotonically towards the root and never past it
// (Fourier's condition), so the first root is found with no cubic solve, no trig and no
// bracketing fallback. For thin tubes every step is also at least |h|, which cannot cross the
// surface. Loops and early exits: a GPU pays only for the steps each ray takes.

// Newton steps allowed in each piece (a pipeline constant from src/scene/solver-constants.ts).
override ROOT_ITERATIONS: i32 = 24;
// Out of steps while marching into a near-tangent lobe: a hit only within this fraction of rho.
override GRAZING_HIT: f32 = 1e-3;

// The root of one piece [a, b] of convexity `sigma` (the sign of F''), by Newton's method from
// the Fourier side: rightwards from x = a (dir > 0) while sigma·F > 0 there, or leftwards from
// x = b (dir < 0), where f = F(x). Returns (found, t). Marching right, F turning back (its slope
// changing sign) means no root in the piece; passing b, none before it unless rounding put it at
// b itself (fb = F(b)).
fn pieceRoot(ray: TraceRay, rho: f32, c: vec3f, a: f32, b: f32, fb: vec2f, sigma: f32, dir: f32, x0: f32,
             f0: vec2f) -> vec2f {
  var x = x0;
  var f = f0;
  for (var i = 0; i < ROOT_ITERATIONS; i++) {
    let slope = torusSlope(ray, x, rho, c);
    if (dir > 0.0 && slope * sigma >= 0.0) {
      return vec2f(0.0, x);
    }
    let divisor = select(1.0, slope, slope != 0.0);
    let newton = select(0.0, -dir * f.x / divisor, -dir * f.x * slope > 0.0);
    let step = max(newton, abs(f.y));
    x += dir * step;
    if (dir > 0.0 && x >= b) {
      return vec2f(select(0.0, 1.0, fb.x * sigma <= 0.0), b);
    }
    if (dir < 0.0) {
      x = max(x, a);
    }
    f = torusSample(ray, x, rho, c);
    if (step <= stepTolerance(ray, x, rho) || f.x * sigma <= 0.0 || (dir < 0.0 && x <= a)) {
      return vec2f(1.0, x);
    }
  }
  // Out of steps: marching back always ends at the root; marching forward into a near-tangent
  // lobe is a grazing ray, a hit only within GRAZING_HIT of rho.
  return vec2f(select(0.0, 1.0, dir < 0.0 || abs(f.y) <= GRAZING_HIT * rho), x);
}

// The ends of the pieces of `q`, and the sign of F'' in piece k.
fn pieceEnd(q: TorusQuartic, k: i32) -> f32 {
  return select(select(q.hi, q.cut1, k == 1), q.cut0, k == 0);
}

fn pieceSigma(k: i32) -> f32 {
  return select(1.0, -1.0, k == 1);
}

// F at the end `b` of a piece: where the bounds cut the ray F ≥ 0, so a negative value at hi is
// rounding next to a root, and counts as 0 (not where the cut ends the ray: F < 0 is real there).
fn pieceEndSample(ray: TraceRay, q: TorusQuartic, b: f32, rho: f32) -> vec2f {
  var fb = torusSample(ray, b, rho, q.coefficients);
  if (b == q.hi && q.hiOnBounds) {
    fb.x = max(fb.x, 0.0);
  }
  return fb;
}

// Smallest t > ray.tMin with ray.origin + t·ray.dir on the torus (on its kept half, with the cut).
fn searchTorus(ray: TraceRay, rho: f32, keep: vec3f) -> TorusHit {
  let q = torusQuartic(ray, rho, keep);
  if (!q.bounded) {
    return TORUS_MISS;
  }
  // Where the bounds cut the ray, the torus is outside or touching (F ≥ 0): a negative F there is
  // rounding next to a root, so it counts as 0, a root at that end.
  var a = q.lo;
  var fa = torusSample(ray, q.lo, rho, q.coefficients);
  if (q.loOnBounds) {
    fa.x = max(fa.x, 0.0);
  }
  for (var piece = 0; piece < 3; piece++) {
    let b = pieceEnd(q, piece);
    if (b > a) {
      let fb = pieceEndSample(ray, q, b, rho);
      let sigma = pieceSigma(piece);
      if (fa.x == 0.0) {
        return TorusHit(true, a);
      }
      // March from a while F heads towards zero there (never past the root); else from b, if F
      // crosses zero in this piece at all.
      if (fa.x * sigma > 0.0) {
        let root = pieceRoot(ray, rho, q.coefficients, a, b, fb, sigma, 1.0, a, fa);
        if (root.x > 0.0) {
          return TorusHit(true, root.y);
        }
      } else if (fb.x * sigma >= 0.0) {
        let root = pieceRoot(ray, rho, q.coefficients, a, b, fb, sigma, -1.0, b, fb);
        if (root.x > 0.0) {
          return TorusHit(true, root.y);
        }
      }
      a = b;
      fa = fb;
    }
  }
  return TORUS_MISS;
}

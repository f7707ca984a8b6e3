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

// Smallest t > ray.tMin with ray.origin + t·ray.dir on the torus.
fn searchTorus(ray: TraceRay, rho: f32) -> TorusHit {
  let q = torusQuartic(ray, rho);
  if (!q.bounded) {
    return TORUS_MISS;
  }
  let tolerance = STEP_TOLERANCE * rho + STEP_FLOOR;
  // Where the bounds cut the ray, the torus is outside or touching (F ≥ 0): a negative F there is
  // rounding next to a root, so it counts as 0, a root at that end.
  var a = q.lo;
  var fa = torusSample(ray, q.lo, rho, q.coefficients);
  if (q.lo > ray.tMin) {
    fa.x = max(fa.x, 0.0);
  }
  for (var piece = 0; piece < 3; piece++) {
    let b = select(select(q.hi, q.cut1, piece == 1), q.cut0, piece == 0);
    if (b > a) {
      var fb = torusSample(ray, b, rho, q.coefficients);
      if (b == q.hi) {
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
        let slope = quarticSlope(x, q.coefficients);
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
        f = torusSample(ray, x, rho, q.coefficients);
        if (step <= tolerance || f.x * sigma <= 0.0 || (dir < 0.0 && x <= a)) {
          return TorusHit(true, x);
        }
        if (i == ROOT_ITERATIONS - 1) {
          // Out of steps: marching back always ends at the root; marching forward into a
          // near-tangent lobe is a grazing ray, a hit only within GRAZING_HIT of rho.
          return TorusHit(dir < 0.0 || abs(f.y) <= GRAZING_HIT * rho, x);
        }
      }
      a = b;
      fa = fb;
    }
  }
  return TORUS_MISS;
}

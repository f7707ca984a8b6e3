// Baseline only: the widely copied closed-form ray–torus solver (Quilez's Shadertoy "Torus -
// intersection", after Antonalog), re-implemented from its published description with the axis
// along +Y. It forms the quartic from the eye, reduces it to a resolvent cubic solved by Cardano
// or the trigonometric form, with absolute guards (0.01, 1e-4) and no polishing. Kept to measure
// the robust solver against; never used by default.

// Smallest t > 0 of the ray eye + t·dir (|dir| = 1) on the torus (R, r) = radii, or -1 for a miss.
fn classicTorusIntersect(eye: vec3f, dir: vec3f, radii: vec2f) -> f32 {
  let roots = classicTorusRoots(eye, dir, radii);
  let ahead = select(vec4f(1e20), roots, roots > vec4f(0.0));
  let result = min(min(ahead.x, ahead.y), min(ahead.z, ahead.w));
  return select(-1.0, result, result < 1e20);
}

const CLASSIC_NONE = vec4f(-1.0);

// The four roots the closed form finds (its two quadratics' pairs), -1 where a pair is complex,
// for the ray eye + t·dir on the torus (R, r) = radii.
fn classicTorusRoots(eye: vec3f, dir: vec3f, radii: vec2f) -> vec4f {
  var reciprocal = false;
  let majorSquared = radii.x * radii.x;
  let minorSquared = radii.y * radii.y;
  let m = dot(eye, eye);
  let n = dot(eye, dir);

  // bounding sphere
  let outer = radii.x + radii.y;
  if (n * n - m + outer * outer < 0.0) {
    return CLASSIC_NONE;
  }

  // monic quartic t⁴ + 4k3 t³ + 2k2 t² + 4k1 t + k0 (halved/quartered coefficients)
  let k = (m - minorSquared - majorSquared) / 2.0;
  var k3 = n;
  var k2 = n * n + majorSquared * dir.y * dir.y + k;
  var k1 = k * n + majorSquared * eye.y * dir.y;
  var k0 = k * k + majorSquared * eye.y * eye.y - majorSquared * minorSquared;

  // keep the cubic's c1 away from zero by solving for 1/t instead
  if (abs(k3 * (k3 * k3 - k2) + k1) < 0.01) {
    reciprocal = true;
    let swap = k1;
    k1 = k3;
    k3 = swap;
    k0 = 1.0 / k0;
    k1 = k1 * k0;
    k2 = k2 * k0;
    k3 = k3 * k0;
  }

  // resolvent cubic
  var c2 = 2.0 * k2 - 3.0 * k3 * k3;
  var c1 = k3 * (k3 * k3 - k2) + k1;
  var c0 = k3 * (k3 * (-3.0 * k3 * k3 + 4.0 * k2) - 8.0 * k1) + 4.0 * k0;
  c2 = c2 / 3.0;
  c1 = c1 * 2.0;
  c0 = c0 / 3.0;
  let q = c2 * c2 + c0;
  let rr = 3.0 * c0 * c2 - c2 * c2 * c2 - c1 * c1;
  let discriminant = rr * rr - q * q * q;
  var z: f32;
  if (discriminant < 0.0) {
    let sq = sqrt(q);
    z = 2.0 * sq * cos(acos(rr / (sq * q)) / 3.0);
  } else {
    let sq = pow(sqrt(discriminant) + abs(rr), 1.0 / 3.0);
    z = sign(rr) * abs(sq + q / sq);
  }
  z = c2 - z;

  // the two quadratic factors
  var d1 = z - 3.0 * c2;
  var d2 = z * z - 3.0 * c0;
  if (abs(d1) < 1.0e-4) {
    if (d2 < 0.0) {
      return CLASSIC_NONE;
    }
    d2 = sqrt(d2);
  } else {
    if (d1 < 0.0) {
      return CLASSIC_NONE;
    }
    d1 = sqrt(d1 / 2.0);
    d2 = c1 / d1;
  }

  var roots = CLASSIC_NONE;
  var h = d1 * d1 - z + d2;
  if (h > 0.0) {
    h = sqrt(h);
    var t1 = -d1 - h - k3;
    var t2 = -d1 + h - k3;
    if (reciprocal) {
      t1 = 2.0 / t1;
      t2 = 2.0 / t2;
    }
    roots.x = t1;
    roots.y = t2;
  }
  h = d1 * d1 - z - d2;
  if (h > 0.0) {
    h = sqrt(h);
    var t1 = d1 - h - k3;
    var t2 = d1 + h - k3;
    if (reciprocal) {
      t1 = 2.0 / t1;
      t2 = 2.0 / t2;
    }
    roots.z = t1;
    roots.w = t2;
  }
  return roots;
}

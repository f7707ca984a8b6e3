// The ray inspector's pass: everything about the ray through one pixel centre, computed with the
// functions that draw the picture (the same march and full search, surface and light), in one
// compute invocation: how the pixel was solved, every root the full search finds when it runs on
// to the end of the ray, the closed form's four roots, the surface record and the light terms,
// and whether the pixel's 2×2 block is one the anti-aliasing traces again.

@group(1) @binding(0) var<uniform> inspectPixel: vec4f;  // x, y: the drawing-buffer pixel
@group(1) @binding(1) var<storage, read_write> inspection: array<vec4f, 16>;

// Every root of F on the ray's span, ascending, by the full search run on to the end: in each piece
// sigma·F is convex, so its roots are the ends of the interval where sigma·F ≤ 0, found by
// monotone Newton from the piece's ends. At most four; the count in the last component.
fn allRoots(ray: TraceRay, rho: f32, q: TorusQuartic) -> array<f32, 5> {
  var roots = array<f32, 5>(0.0, 0.0, 0.0, 0.0, 0.0);
  var count = 0;
  if (!q.bounded) {
    return roots;
  }
  let tolerance = 2.0 * (STEP_TOLERANCE * rho + STEP_FLOOR);
  var a = q.lo;
  var fa = torusSample(ray, q.lo, rho, q.coefficients);
  if (q.loOnBounds) {
    fa.x = max(fa.x, 0.0);
  }
  if (fa.x == 0.0) {
    roots[0] = a;
    count = 1;
  }
  for (var piece = 0; piece < 3; piece++) {
    let b = pieceEnd(q, piece);
    if (b > a) {
      let fb = pieceEndSample(ray, q, b, rho);
      let sigma = pieceSigma(piece);
      var inside = fa.x * sigma <= 0.0;
      if (!inside) {
        let left = pieceRoot(ray, rho, q.coefficients, a, b, fb, sigma, 1.0, a, fa);
        inside = left.x > 0.0;
        if (inside && count < 4 && (count == 0 || left.y > roots[count - 1] + tolerance)) {
          roots[count] = left.y;
          count++;
        }
      }
      if (inside && fb.x * sigma > 0.0) {
        let right = pieceRoot(ray, rho, q.coefficients, a, b, fb, sigma, -1.0, b, fb);
        if (right.x > 0.0 && count < 4 && (count == 0 || right.y > roots[count - 1] + tolerance)) {
          roots[count] = right.y;
          count++;
        }
      }
      a = b;
      fa = fb;
    }
  }
  roots[4] = f32(count);
  return roots;
}

// The distance the picture gives the pixel at `point` (-1 a miss): the march, or the full search
// where the march is undecided, as the primary and refine passes draw it.
fn drawnDistance(point: vec2f) -> f32 {
  let ray = pictureRay(point);
  let march = marchPicture(ray, classicPixel(point));
  var hit = TorusHit(march.found, march.t);
  if (!march.certain) {
    hit = searchPicture(ray, classicPixel(point));
  }
  return select(-1.0, hit.t - ray.tMin, hit.found);
}

@compute @workgroup_size(1)
fn inspectMain() {
  let point = floor(inspectPixel.xy) + 0.5;
  let ray = pictureRay(point);
  let rho = frame.minorRadius;
  // Roots over the whole ray ahead of the eye, as the float64 reference has them: the cut changes
  // which one the picture shows, not the roots.
  let q = torusQuartic(ray, rho, vec3f(0.0));
  let march = marchPicture(ray, classicPixel(point));
  let search = searchPicture(ray, classicPixel(point));
  var hit = search;
  if (march.certain) {
    hit = TorusHit(march.found, march.t);
  }
  let roots = allRoots(ray, rho, q);
  let classic = classicTorusRoots(frame.eyeInObject * frame.majorRadius, ray.dir,
                                  vec2f(frame.majorRadius, rho * frame.majorRadius));

  // The surface record and the light at the hit, as shadeHit computes them.
  let hitPos = ray.origin + hit.t * ray.dir;
  let normal = torusNormal(hitPos, rho);
  let facing = select(normal, -normal, dot(normal, ray.dir) > 0.0);
  let angles = torusAngles(hitPos, rho);
  let uv = torusUv(angles);
  let size = vec2f(textureDimensions(patternTexture, 0));
  let texel = fract(uv * frame.textureRepeat) * size;
  var albedo = frame.albedo;
  if (TEXTURED) {
    albedo = patternColour(ray, hitPos, normal, hit.t - ray.tMin, 1.0);
  }
  var lit = 1.0;
  if (SHADOWS || VIEW == VIEW_SHADOW) {
    lit = lightReaches(hitPos, facing, frame.lightInObject, rho, frame.cutNormal);
  }
  let facingAway = dot(facing, frame.lightInObject) <= 0.0;
  let diffuse = (1.0 - frame.ambient) * max(dot(facing, frame.lightInObject), 0.0) * lit;
  var highlight = 0.0;
  if (SPECULAR) {
    highlight = shadeSpecular(facing, frame.lightInObject, -ray.dir, frame.shininess, lit);
  }
  let shown = shadeHit(ray, hit, 1.0).colour;

  // The edge pass's test on the 4×4 window around the pixel's block.
  let block = floor(point * 0.5) * 2.0;
  var nearest = 3.4e38;
  var farthest = -1.0;
  var misses = 0.0;
  for (var k = 0; k < 16; k++) {
    let at = block + vec2f(f32(k % 4 - 1), f32(k / 4 - 1)) + 0.5;
    let inside = all(at >= vec2f(0.0)) && all(at < frame.viewportSize);
    let d = select(-1.0, drawnDistance(at), inside);
    nearest = select(nearest, min(nearest, d), d >= 0.0);
    farthest = max(farthest, d);
    misses += select(0.0, 1.0, d < 0.0 && inside);
  }
  let edgeBlock = farthest >= 0.0 && (misses > 0.0 || farthest - nearest > 0.05 * nearest);

  inspection[0] = vec4f(select(0.0, 1.0, march.found), march.t, select(0.0, 1.0, march.certain), 0.0);
  inspection[1] = vec4f(select(0.0, 1.0, search.found), search.t, 0.0, 0.0);
  inspection[2] = vec4f(roots[0], roots[1], roots[2], roots[3]);
  inspection[3] = vec4f(roots[4], select(0.0, 1.0, edgeBlock), 0.0, 0.0);
  inspection[4] = classic;
  inspection[5] = vec4f(ray.origin, ray.tMin);
  inspection[6] = vec4f(ray.dir, 0.0);
  inspection[7] = vec4f(q.coefficients, select(0.0, 1.0, q.bounded));
  inspection[8] = vec4f(q.lo, q.hi, q.cut0, q.cut1);
  inspection[9] = vec4f(hitPos, select(0.0, 1.0, hit.found));
  inspection[10] = vec4f(normal, select(1.0, -1.0, dot(normal, ray.dir) > 0.0));
  inspection[11] = vec4f(angles, uv);
  inspection[12] = vec4f(texel, size);
  inspection[13] = vec4f(albedo, select(0.0, 1.0, TEXTURED));
  inspection[14] = vec4f(frame.ambient, diffuse, highlight, lit);
  inspection[15] = vec4f(shown, select(0.0, 1.0, facingAway));
}

// Self-shadowing: does the ray from a surface point towards the light meet the torus again? A
// shadow needs any hit, not the nearest, and the ray starts on the surface, so t = 0 is a root of
// F along it: F(p + t·l) = t·G(t) with a cubic G, and the light is blocked exactly when G ≤ 0
// somewhere on t > 0. That is decided in closed form, with no search and no offset from the
// surface (so no acne): G(0) ≤ 0, or G's local minimum lies at t > 0 and is ≤ 0.

// 1 when the light reaches `hitPos` (torus frame, on the surface), 0 when the torus is in the way
// or the surface faces away from the light. `normal` is the unit normal on the side the eye sees,
// `toLight` is unit.
//   F(p + t·l) = t⁴ + 4u·t³ + (4u² + 2k - 4α)·t² + (4uk - 8β)·t + F(p),  F(p) = 0,
//   u = p·l, k = |p|² + 1 - rho², α = |l.xz|², β = p.xz·l.xz.
// G(0) = ∇F·l is 8·s·rho·(n·l) for the outward normal n of the outer part (-8·s·rho·(n·l) with the
// lemon's normal): negative when the light ray goes straight into the solid (F < 0), which then
// always blocks it. With the cut, only the part of the light ray in the kept half can block it:
// G ≤ 0 somewhere on (0, T), T where the ray leaves that half, which on a cubic means G(0) ≤ 0,
// G(T) ≤ 0, or a local minimum ≤ 0 before T.
fn lightReaches(hitPos: vec3f, normal: vec3f, toLight: vec3f, rho: f32, keep: vec3f) -> f32 {
  let u = dot(hitPos, toLight);
  let k = dot(hitPos, hitPos) + 1.0 - rho * rho;
  let g2 = 4.0 * u;
  let g1 = 4.0 * u * u + 2.0 * k - 4.0 * dot(toLight.xz, toLight.xz);
  let g0 = 4.0 * u * k - 8.0 * dot(hitPos.xz, toLight.xz);
  // G'(t) = 3t² + 2·g2·t + g1: its larger root is G's local minimum, where one exists.
  let spread = g2 * g2 - 3.0 * g1;
  let turn = (sqrt(max(spread, 0.0)) - g2) * (1.0 / 3.0);
  let least = ((turn + g2) * turn + g1) * turn + g0;
  var blocked = g0 <= 0.0 || (spread > 0.0 && turn > 0.0 && least <= 0.0);
  if (CUT) {
    let leaves = keptSpan(hitPos, toLight, keep).y;
    let atLeave = ((leaves + g2) * leaves + g1) * leaves + g0;
    blocked = g0 <= 0.0 || (leaves < 3.4e38 && atLeave <= 0.0) ||
              (spread > 0.0 && turn > 0.0 && turn < leaves && least <= 0.0);
  }
  return select(1.0, 0.0, blocked || dot(normal, toLight) <= 0.0);
}

// The cut (`cut=1`): the plane through the torus's axis facing the eye removes the half of space on
// the eye's side, so that the inside of the tube (a spindle torus's lemon) shows. `keep` is the
// plane's unit normal in the torus frame (frame.cutNormal, from src/scene/cut-plane.ts): the kept
// half is dot(p, keep) ≤ 0. The cut face is not drawn: a ray simply starts or ends at the plane.

// Pipeline constant: the cut is on. Off, none of this code is in the pipeline.
override CUT: bool = false;

// The span of t on origin + t·dir inside the kept half: (from, to), with from > to when the ray
// never enters it. A ray parallel to the plane is wholly kept or wholly removed.
fn keptSpan(origin: vec3f, dir: vec3f, keep: vec3f) -> vec2f {
  let height = dot(origin, keep);
  let rate = dot(dir, keep);
  let crossing = -height / select(rate, 1.0, rate == 0.0);
  let parallel = select(vec2f(1.0, -1.0), vec2f(-3.4e38, 3.4e38), height <= 0.0);
  let towards = select(vec2f(crossing, 3.4e38), vec2f(-3.4e38, crossing), rate > 0.0);
  return select(towards, parallel, rate == 0.0);
}

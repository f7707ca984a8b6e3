// The depressed quartic F(t) = t⁴ + A t² + B t + C in double precision: its value, and all its
// real roots, found independently of the shader's algorithm: F' = 4t³ + 2At + B is solved in
// closed form (trigonometric or Cardano), which cuts the line into pieces where F is monotone,
// and each piece whose ends differ in sign holds one root, found by bisection to the last bit.
// The ray inspector's reference roots; F along a ray re-origined at its closest approach to the
// torus centre has this form (see shaders/torus-quartic.wgsl).

export type QuarticCoefficients = readonly [a: number, b: number, c: number];

export function quarticAt(t: number, [a, b, c]: QuarticCoefficients): number {
  return ((t * t + a) * t + b) * t + c;
}

/** Real roots of the depressed cubic x³ + px + q, ascending. */
export function depressedCubicRoots(p: number, q: number): number[] {
  if (p === 0) return [Math.cbrt(-q)];
  const discriminant = (q * q) / 4 + (p * p * p) / 27;
  if (discriminant > 0) {
    const s = Math.sqrt(discriminant);
    return [Math.cbrt(-q / 2 + s) + Math.cbrt(-q / 2 - s)];
  }
  // Three real roots (two may coincide): x = 2·sqrt(-p/3)·cos(φ/3 - 2πk/3).
  const m = 2 * Math.sqrt(-p / 3);
  const phi = Math.acos(Math.max(-1, Math.min(1, (3 * q) / (p * m))));
  return [0, 1, 2].map((k) => m * Math.cos(phi / 3 - (2 * Math.PI * k) / 3)).sort((x, y) => x - y);
}

/** The root of F in [lo, hi], where F(lo) and F(hi) differ in sign (or one is 0), by bisection. */
function bisect(lo: number, hi: number, c: QuarticCoefficients): number {
  let fLo = quarticAt(lo, c);
  for (let k = 0; k < 200; k++) {
    const mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const fMid = quarticAt(mid, c);
    if (fMid === 0) return mid;
    if (Math.sign(fMid) === Math.sign(fLo)) {
      lo = mid;
      fLo = fMid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/** The rounding error of evaluating F at t in double precision, a few units in the last place. */
function roundingAt(t: number, [a, b, c]: QuarticCoefficients): number {
  return 8 * 2 ** -52 * (t ** 4 + Math.abs(a) * t * t + Math.abs(b * t) + Math.abs(c));
}

/**
 * Every real root of t⁴ + At² + Bt + C, ascending. A double root where F touches zero without
 * crossing it counts once (where F at a critical point is 0 to rounding).
 */
export function quarticRealRoots(c: QuarticCoefficients): number[] {
  const [a, b] = c;
  // Every root lies within Cauchy's bound 1 + max |coefficient|.
  const bound = 1 + Math.max(Math.abs(c[0]), Math.abs(c[1]), Math.abs(c[2]));
  // F' = 4t³ + 2At + B = 0  ⇔  t³ + (A/2)t + B/4 = 0
  const critical = depressedCubicRoots(a / 2, b / 4).filter((t) => t > -bound && t < bound);
  const ends = [-bound, ...critical, bound];
  const roots: number[] = [];
  for (let k = 0; k + 1 < ends.length; k++) {
    const lo = ends[k] ?? 0;
    const hi = ends[k + 1] ?? 0;
    const fLo = quarticAt(lo, c);
    const fHi = quarticAt(hi, c);
    const last = roots[roots.length - 1];
    if (k > 0 && Math.abs(fLo) <= roundingAt(lo, c)) {
      if (last === undefined || lo - last > 1e-12 * bound) roots.push(lo);
      continue;
    }
    if (Math.sign(fLo) !== Math.sign(fHi) && fHi !== 0) roots.push(bisect(lo, hi, c));
  }
  return roots;
}

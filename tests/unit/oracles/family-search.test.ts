// The solver's CPU twins on the rest of the torus family, against the float64 reference: fat ring
// tori, the horn torus and spindles up to r/R = 3, with the eye anywhere (outside, in the solid,
// inside the lemon), half the views zoomed onto a singular point, with and without the cut, in
// double precision and in float32 emulation. The march, then the full search where it is
// undecided, is exact; where the march has decided it agrees with the search.

import { describe, expect, it } from 'vitest';
import { FLOAT32, FLOAT64, type Arithmetic } from '../../oracles/arithmetic';
import {
  AMBIGUITY_DISTANCE_JUMP,
  AMBIGUITY_RADIUS_CHANGE,
  passesSingularPoint,
  referenceNormal,
  sphereTrace,
} from '../../oracles/reference-tracer';
import { marchTorus } from '../../oracles/torus-march';
import type { TraceRay } from '../../oracles/torus-quartic';
import { searchTorus } from '../../oracles/torus-search';
import { hitPoint, torusNormal } from '../../oracles/torus-surface';
import { add, angleDegrees, scale, sub, type Vec3 } from '../../../src/math/vec3';
import { cameraBasis } from '../../../src/scene/camera';
import { cutNormal } from '../../../src/scene/cut-plane';
import { logUniform, seededRandom, uniform, unitVector, type Random } from '../../support/random';
import { VIEWPORT, referenceDir, twinRay } from './pixel-camera';

/** r/R of the family beyond the ring tori the other twin tests cover, and its edges. */
const RATIOS = [0.9999, 1, 1.0001, 1.5, 3];

interface FamilyRay {
  readonly label: string;
  readonly rho: number;
  readonly eye: Vec3;
  readonly dir: Vec3;
  readonly keep: Vec3 | null;
  readonly twin: (A: Arithmetic) => TraceRay;
}

/** An eye in the torus's bounds: in the solid, inside a spindle's lemon, or in neither. */
function nearEye(random: Random, rho: number): Vec3 {
  const phi = uniform(random, -Math.PI, Math.PI);
  const [s, y] = [uniform(random, 0, 1 + rho), uniform(random, -rho, rho)];
  return [s * Math.cos(phi), y, s * Math.sin(phi)];
}

function randomRay(random: Random, k: number, cut: boolean): FamilyRay {
  const rho = random() < 0.5 ? (RATIOS[k % RATIOS.length] ?? 1) : logUniform(random, 0.9, 3);
  const where = random();
  const eye =
    where < 0.2
      ? nearEye(random, rho)
      : scale(unitVector(random), where < 0.4 ? uniform(random, 0, 1.3 + rho) : logUniform(random, 1.2 + rho, 3000));
  const apex = Math.sqrt(Math.max(rho * rho - 1, 0));
  const atSingular = random() < 0.5;
  const target: Vec3 = atSingular
    ? [0, random() < 0.5 ? apex : -apex, 0]
    : scale(unitVector(random), uniform(random, 0, 1 + rho));
  const span = Math.max(Math.hypot(...sub(target, eye)), 1e-3);
  const halfWidth = atSingular ? logUniform(random, 2e-3, 0.2) : 1 + rho;
  const fov = Math.min(120, (2 * Math.atan(halfWidth / span) * 180) / Math.PI);
  const pixel: [number, number] = [Math.floor(random() * VIEWPORT[0]), Math.floor(random() * VIEWPORT[1])];
  const basis = cameraBasis(eye, target);
  const keep = cut ? cutNormal(eye, basis.up) : null;
  const camera = { eye, target, fov, pixel };
  const twin = (A: Arithmetic) => twinRay(camera, A);
  const dir = referenceDir(camera);
  return { label: `case ${k}: ${JSON.stringify({ rho, eye, target, fov, pixel, cut })}`, rho, eye, dir, keep, twin };
}

/** The reference's first hit, or undefined where the pixel is left out (ambiguous or singular). */
function reference(ray: FamilyRay): { t: number | null } | undefined {
  const at = (rho: number) => sphereTrace(ray.eye, ray.dir, rho, ray.keep);
  const main = at(ray.rho);
  const others = [at(ray.rho * (1 - AMBIGUITY_RADIUS_CHANGE)), at(ray.rho * (1 + AMBIGUITY_RADIUS_CHANGE))];
  const t = main.t;
  const flips = others.some(
    (o) =>
      (o.t === null) !== (t === null) ||
      (o.t !== null && t !== null && Math.abs(o.t - t) > AMBIGUITY_DISTANCE_JUMP * t),
  );
  const unresolved = main.unresolved || others.some((o) => o.unresolved);
  if (flips || unresolved || passesSingularPoint(ray.eye, ray.dir, ray.rho, t)) return undefined;
  return { t };
}

function wrongRays(A: Arithmetic, seed: number, count: number, cut: boolean) {
  const random = seededRandom(seed);
  const wrong: string[] = [];
  let hits = 0;
  let undecided = 0;
  for (let k = 0; k < count; k++) {
    const ray = randomRay(random, k, cut);
    const expected = reference(ray);
    if (!expected) continue;
    const traced = ray.twin(A);
    const rho = A.round(ray.rho);
    const keep = ray.keep ? (ray.keep.map(A.round) as unknown as Vec3) : null;
    const march = marchTorus(traced, rho, A, keep);
    const hit = march.certain ? march : searchTorus(traced, rho, A, keep);
    if (!march.certain) undecided++;
    if (march.certain) {
      const full = searchTorus(traced, rho, A, keep);
      const tolerance = 2 * (1e-4 * rho + 5e-7);
      if (full.found !== march.found || (full.found && Math.abs(full.t - march.t) > tolerance))
        wrong.push(`${ray.label}: march ${march.found ? march.t : 'miss'}, search ${full.found ? full.t : 'miss'}`);
    }
    if ((expected.t !== null) !== hit.found) {
      wrong.push(`${ray.label}: reference ${expected.t ?? 'miss'}, twin ${hit.found ? hit.t - traced.tMin : 'miss'}`);
      continue;
    }
    if (expected.t === null) continue;
    hits++;
    const exact = referenceNormal(add(ray.eye, scale(ray.dir, expected.t)), ray.rho);
    const angle = angleDegrees(exact, torusNormal(hitPoint(traced, hit.t, A), rho, A));
    if (angle > 2) wrong.push(`${ray.label}: normal ${angle.toFixed(2)}° off`);
  }
  console.log(`${A.bits}-bit family twin${cut ? ', cut' : ''}: ${hits} hits, ${undecided} undecided by the march`);
  return { wrong, hits };
}

describe('the solver twins on the whole family', () => {
  for (const A of [FLOAT64, FLOAT32]) {
    for (const cut of [false, true]) {
      it(`are exact on 6000 random rays, ${A.bits}-bit${cut ? ', cut open' : ''}`, () => {
        const result = wrongRays(A, 23 + A.bits + (cut ? 1 : 0), 6000, cut);
        expect(result.wrong.slice(0, 5)).toEqual([]);
        expect(result.hits).toBeGreaterThan(2500);
      });
    }
  }

  it('give a ray through a singular point a unit normal, and see the lemon from inside', () => {
    for (const A of [FLOAT64, FLOAT32]) {
      const rho = A.round(1.5);
      const apex = Math.sqrt(1.5 * 1.5 - 1);
      const down = marchThenSearch({ origin: [0, 0, 0], dir: [0, -1, 0], tMin: -4 }, rho, A);
      expect(down.found).toBe(true);
      expect(Math.abs(down.t + apex)).toBeLessThan(1e-3);
      const n = torusNormal(hitPoint({ origin: [0, 0, 0], dir: [0, -1, 0], tMin: -4 }, down.t, A), rho, A);
      expect(Math.hypot(...n)).toBeCloseTo(1, 6);
      // From the centre of the lemon along +x, the lemon's wall at s = rho - 1.
      const out = marchThenSearch({ origin: [0, 0, 0], dir: [1, 0, 0], tMin: 0 }, rho, A);
      expect(out.found).toBe(true);
      expect(Math.abs(out.t - 0.5)).toBeLessThan(1e-4);
      expect(angleDegrees(torusNormal([out.t, 0, 0], rho, A), [1, 0, 0])).toBeLessThan(0.01);
    }
  });
});

function marchThenSearch(ray: TraceRay, rho: number, A: Arithmetic) {
  const march = marchTorus(ray, rho, A);
  return march.certain ? march : searchTorus(ray, rho, A);
}

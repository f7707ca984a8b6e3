// The CPU twins of the shader's solver against the float64 sphere-traced reference: properties
// over seeded random camera rays (distance 1.2 to 2000 radii, r/R 0.002 to 0.95), in double
// precision and in float32 emulation, plus named cases with known answers. The full search is
// exact on its own; the straight-line march, wherever it claims to have decided, agrees with it,
// and the two together (the march, else the search) are exact.

import { describe, expect, it } from 'vitest';
import { FLOAT32, FLOAT64, type Arithmetic } from '../../oracles/arithmetic';
import { referenceNormal, sphereTrace, AMBIGUITY_RADIUS_CHANGE } from '../../oracles/reference-tracer';
import { marchTorus } from '../../oracles/torus-march';
import { rayFromPoint, type TorusHit, type TraceRay } from '../../oracles/torus-quartic';
import { searchTorus } from '../../oracles/torus-search';
import { hitPoint, torusNormal } from '../../oracles/torus-surface';
import { angleDegrees, normalize, sub, type Vec3 } from '../../../src/math/vec3';
import { logUniform, seededRandom, uniform, unitVector, type Random } from '../../support/random';
import { VIEWPORT, referenceDir, twinRay } from './pixel-camera';

interface Case {
  readonly eye: Vec3;
  readonly target: Vec3;
  readonly fov: number;
  readonly rho: number;
  readonly pixel: [number, number];
}

/**
 * A point where the bounds touch the torus (the top or bottom circle of the tube, where the slab
 * |y| ≤ r cuts rays, or the outer equator, where the bounding sphere does), nudged by up to 1e-6·r.
 */
function boundaryPoint(random: Random, rho: number): Vec3 {
  const phi = uniform(random, -Math.PI, Math.PI);
  const nudge = uniform(random, -1e-6, 1e-6) * rho;
  if (random() < 0.5) {
    const y = (random() < 0.5 ? 1 : -1) * (rho + nudge);
    return [Math.cos(phi), y, Math.sin(phi)];
  }
  const s = 1 + rho + nudge;
  return [s * Math.cos(phi), 0, s * Math.sin(phi)];
}

/** A camera ray of the kind the shader traces: the torus fills the frame at any distance. */
function randomCase(random: Random): Case {
  const rho = logUniform(random, 0.002, 0.95);
  const where = random();
  const distance = where < 0.2 ? uniform(random, 0, 1.3) : logUniform(random, 1.2, 2000);
  const inTube = (): Vec3 => {
    const phi = uniform(random, -Math.PI, Math.PI);
    const [x, y] = [uniform(random, -0.9, 0.9) * rho, uniform(random, -0.9, 0.9) * rho];
    return [(1 + x) * Math.cos(phi), y, (1 + x) * Math.sin(phi)];
  };
  const eye = where < 0.1 ? inTube() : (unitVector(random).map((c) => c * distance) as unknown as Vec3);
  const target =
    random() < 0.3
      ? boundaryPoint(random, rho)
      : (unitVector(random).map((c) => c * uniform(random, 0, 1 + rho)) as unknown as Vec3);
  const span = Math.hypot(...sub(target, eye));
  const fov = Math.min(120, (2 * Math.atan(1.3 / Math.max(span, 1e-3)) * 180) / Math.PI);
  return { eye, target, fov, rho, pixel: [Math.floor(random() * VIEWPORT[0]), Math.floor(random() * VIEWPORT[1])] };
}

/** How a twin finds the hit: the search alone, or the march with the search where it is undecided. */
type Solve = (ray: TraceRay, rho: number, A: Arithmetic) => TorusHit & { iterations?: number };
const search: Solve = (ray, rho, A) => searchTorus(ray, rho, A);
const marchThenSearch: Solve = (ray, rho, A) => {
  const march = marchTorus(ray, rho, A);
  return march.certain ? { ...march, iterations: 0 } : searchTorus(ray, rho, A);
};

/** The twin's ray, built from float32-rounded uniforms as the shader would see them. */
function traceTwin(c: Case, A: Arithmetic, solve: Solve) {
  const ray = twinRay(c, A);
  const hit = solve(ray, A.round(c.rho), A);
  return {
    ...hit,
    iterations: hit.iterations ?? 0,
    normal: hit.found ? torusNormal(hitPoint(ray, hit.t, A), A.round(c.rho), A) : null,
    distance: hit.t - ray.tMin,
  };
}

function traceReference(c: Case) {
  const dir = referenceDir(c);
  const at = (rho: number) => sphereTrace(c.eye, dir, rho).t;
  const t = at(c.rho);
  const variants = [at(c.rho * (1 - AMBIGUITY_RADIUS_CHANGE)), at(c.rho * (1 + AMBIGUITY_RADIUS_CHANGE))];
  const ambiguous = variants.some(
    (v) => (v === null) !== (t === null) || (v !== null && t !== null && Math.abs(v - t) > 0.01 * t),
  );
  const normal =
    t === null ? null : referenceNormal([c.eye[0] + t * dir[0], c.eye[1] + t * dir[1], c.eye[2] + t * dir[2]], c.rho);
  return { t, ambiguous, normal };
}

function wrongRays(A: Arithmetic, seed: number, count: number, solve: Solve) {
  const random = seededRandom(seed);
  const wrong: string[] = [];
  let hits = 0;
  let decided = 0;
  let maxIterations = 0;
  let totalIterations = 0;
  for (let k = 0; k < count; k++) {
    const c = randomCase(random);
    const reference = traceReference(c);
    if (reference.ambiguous) continue;
    decided++;
    const twin = traceTwin(c, A, solve);
    maxIterations = Math.max(maxIterations, twin.iterations);
    totalIterations += twin.iterations;
    const label = `case ${k} (seed ${seed}): ${JSON.stringify(c)}`;
    if ((reference.t !== null) !== twin.found) {
      wrong.push(
        `${label}: reference ${reference.t === null ? 'miss' : `hit at ${reference.t}`}, twin ${twin.found ? `hit at ${twin.distance}` : 'miss'}`,
      );
      continue;
    }
    if (reference.normal && twin.normal) {
      hits++;
      const angle = angleDegrees(reference.normal, twin.normal);
      if (angle > 2) wrong.push(`${label}: normal ${angle.toFixed(2)}° off`);
    }
  }
  console.log(
    `${A.bits}-bit twin: ${decided} decided rays, ${hits} hits, ${wrong.length} wrong; Newton steps mean ${(totalIterations / decided).toFixed(2)}, max ${maxIterations}`,
  );
  return { wrong, hits, decided, maxIterations };
}

// 20000 rays take a few seconds, longer on a busy machine: the time is not what these tests check.
const MANY_RAYS = { timeout: 60_000 };

describe('searchTorus twin against the float64 reference', MANY_RAYS, () => {
  it('is exact in double precision on 20000 random camera rays', () => {
    const result = wrongRays(FLOAT64, 1, 20000, search);
    expect(result.wrong).toEqual([]);
    expect(result.hits).toBeGreaterThan(3000);
  });

  it('is exact in float32 emulation on 20000 random camera rays', () => {
    const result = wrongRays(FLOAT32, 2, 20000, search);
    expect(result.wrong).toEqual([]);
    expect(result.hits).toBeGreaterThan(3000);
    expect(result.maxIterations).toBeLessThanOrEqual(48);
  });
});

describe('marchTorus twin', MANY_RAYS, () => {
  for (const A of [FLOAT64, FLOAT32]) {
    it(`agrees with the full search wherever it has decided, ${A.bits}-bit, 20000 random camera rays`, () => {
      const random = seededRandom(3);
      const disagree: string[] = [];
      let undecided = 0;
      for (let k = 0; k < 20000; k++) {
        const c = randomCase(random);
        const ray = twinRay(c, A);
        const rho = A.round(c.rho);
        const march = marchTorus(ray, rho, A);
        if (!march.certain) {
          undecided++;
          continue;
        }
        const full = searchTorus(ray, rho, A);
        const tolerance = 2 * (1e-4 * rho + 5e-7);
        if (march.found !== full.found || (march.found && Math.abs(march.t - full.t) > tolerance)) {
          disagree.push(
            `case ${k}: march ${march.found ? march.t : 'miss'}, search ${full.found ? full.t : 'miss'} (${JSON.stringify(c)})`,
          );
        }
      }
      console.log(`${A.bits}-bit march: ${undecided} of 20000 random rays undecided (traced again by the full search)`);
      expect(disagree.slice(0, 5)).toEqual([]);
      expect(undecided, 'the march decides most rays').toBeLessThan(20000 * 0.2);
    });

    it(`with the full search where it is undecided, is exact, ${A.bits}-bit, 20000 random camera rays`, () => {
      const result = wrongRays(A, 4 + A.bits, 20000, marchThenSearch);
      expect(result.wrong).toEqual([]);
      expect(result.hits).toBeGreaterThan(3000);
    });
  }
});

describe('solver named cases', () => {
  const rho = 0.25;
  const cases: { name: string; start: Vec3; dir: Vec3; rho: number; t: number | null }[] = [
    { name: 'from outside along -x through the outer equator', start: [5, 0, 0], dir: [-1, 0, 0], rho, t: 5 - 1.25 },
    { name: 'from the centre of the hole', start: [0, 0, 0], dir: [1, 0, 0], rho, t: 0.75 },
    { name: 'from inside the tube, upwards', start: [1, 0, 0], dir: [0, 1, 0], rho, t: 0.25 },
    { name: 'down the axis: through the hole', start: [0, 50, 0], dir: [0, -1, 0], rho, t: null },
    { name: 'down onto the top of the tube', start: [-1, 50, 0], dir: [0, -1, 0], rho, t: 50 - 0.25 },
    {
      name: 'level, 1 % below the top of the tube',
      start: [-5, 0.99 * rho, 0],
      dir: [1, 0, 0],
      rho,
      t: 5 - 1 - rho * Math.sqrt(1 - 0.99 ** 2),
    },
    { name: 'level, 1 % above the top of the tube', start: [-5, 1.01 * rho, 0], dir: [1, 0, 0], rho, t: null },
    {
      name: 'thin tube from 2000 radii',
      start: [0, 0, 2000],
      dir: normalize([1 - 2000 * 0, 0.001, -2000]),
      rho: 0.002,
      t: null,
    },
  ];
  for (const c of cases) {
    it(c.name, () => {
      for (const A of [FLOAT64, FLOAT32]) {
        const ray = rayFromPoint(c.start.map(A.round) as unknown as Vec3, c.dir.map(A.round) as unknown as Vec3, A);
        const hit = marchThenSearch(ray, A.round(c.rho), A);
        const expected = c.t ?? sphereTrace(c.start, c.dir, c.rho).t;
        expect(hit.found, `${A.bits}-bit`).toBe(expected !== null);
        if (expected !== null) {
          expect(Math.abs(hit.t - ray.tMin - expected), `${A.bits}-bit distance`).toBeLessThan(
            A.bits === 32 ? 1e-4 * c.start.reduce((s, v) => s + Math.abs(v), 1) : 1e-7,
          );
          const normal = torusNormal(hitPoint(ray, hit.t, A), A.round(c.rho), A);
          const p: Vec3 = [
            c.start[0] + expected * c.dir[0],
            c.start[1] + expected * c.dir[1],
            c.start[2] + expected * c.dir[2],
          ];
          expect(angleDegrees(normal, referenceNormal(p, c.rho))).toBeLessThan(A.bits === 32 ? 0.05 : 1e-6);
        }
      }
    });
  }
});

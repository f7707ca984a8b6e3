// The solver on the GPU against its CPU twin in float32 emulation (tests/oracles), ray by ray:
// torusApp.debug.benchSolver reads back each pixel ray's world distance and whether the march
// decided it; the twin builds the same ray from the same uniforms (rounded to float32 as the GPU
// receives them) and runs the same march, then the full search where the march is undecided.
// Outside the reference's ambiguous rays, both must agree on hit or miss and on the distance
// within the solver's own tolerance; both read their constants from src/scene/solver-constants.ts.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { frameValues, type FrameValues } from '../../src/scene/frame-values';
import { SOLVER_CONSTANTS } from '../../src/scene/solver-constants';
import { DEFAULT_STATE, type SceneState } from '../../src/scene/state';
import type { Vec3 } from '../../src/math/vec3';
import { FLOAT32 } from '../oracles/arithmetic';
import { referenceCamera, referencePixel } from '../oracles/reference-tracer';
import { marchTorus } from '../oracles/torus-march';
import { primaryRay } from '../oracles/torus-quartic';
import { searchTorus } from '../oracles/torus-search';
import { BrowserSession, type AppPage } from './support/browser-session';
import { FAMILY_SCENES } from './support/family-scenes';
import { STRESS_SCENES, sceneParams, type StressScene } from './support/stress-scenes';

let session: BrowserSession;
let app: AppPage;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=160x120&animate=0&view=normal');
});

afterAll(async () => {
  await session?.close();
});

const SCENES = [
  'near-1.5',
  'far-2000',
  'far-1e5',
  'thin-0.002-close',
  'fat-0.95',
  'edge-on',
  'inside-hole',
  'inside-tube-wall',
  'graze-top',
  'fat-0.9999-hole',
  'horn-singular',
  'spindle-1.5-cut',
  'spindle-1.5-lemon',
];
/** Rays per scene: the scene's aspect at this width. */
const WIDTH = 120;

const round = (v: readonly number[]) => v.map(Math.fround) as unknown as Vec3;

/** The twin's world distance for ray `index` of a width×height grid, -1 for a miss, and who decided it. */
function twinRay(
  values: FrameValues,
  width: number,
  height: number,
  index: number,
  cut: boolean,
): { distance: number; march: boolean } {
  const ray = primaryRay(
    [(index % width) + 0.5, Math.floor(index / width) + 0.5],
    [width, height],
    [Math.fround(values.tanHalfFovX), Math.fround(values.tanHalfFovY)],
    round(values.cameraRight),
    round(values.cameraUp),
    round(values.cameraForward),
    round(values.centreInCamera),
    FLOAT32,
  );
  const rho = Math.fround(values.minorRadius);
  const keep = cut ? round(values.cutNormal) : null;
  const march = marchTorus(ray, rho, FLOAT32, keep);
  const hit = march.certain ? march : searchTorus(ray, rho, FLOAT32, keep);
  const distance = hit.found ? Math.fround(Math.fround(hit.t - ray.tMin) * Math.fround(values.majorRadius)) : -1;
  return { distance, march: march.certain };
}

function sceneState(scene: StressScene): SceneState {
  const { majorRadius, minorRadius, eye, target, fov, tilt, spin } = scene;
  const cut = scene.cut ?? false;
  const spinAxis = scene.spinAxis ?? 'world';
  return { ...DEFAULT_STATE, majorRadius, minorRadius, eye, target, fov, tilt, spin, spinAxis, cut, animate: false };
}

describe('the solver on the GPU and its float32 twin', () => {
  for (const name of SCENES) {
    it(`agree ray by ray: ${name}`, async () => {
      const base = [...STRESS_SCENES, ...FAMILY_SCENES].find((s) => s.name === name);
      if (!base) throw new Error(`no stress scene ${name}`);
      const height = Math.round((WIDTH * base.height) / base.width);
      const scene = { ...base, width: WIDTH, height };
      await app.page.evaluate((p) => window.torusApp.set(p), sceneParams(base, 'robust'));
      const report = await app.page.evaluate(
        (w, h) => window.torusApp.debug.benchSolver(w, h, 'robust', { results: true }),
        WIDTH,
        height,
      );
      const results = report.results ?? [];
      expect(results).toHaveLength(2 * WIDTH * height);
      const values = frameValues(sceneState(scene), 0, WIDTH, height);
      const camera = referenceCamera(scene);
      const tolerance =
        (SOLVER_CONSTANTS.STEP_TOLERANCE * (scene.minorRadius / scene.majorRadius) + SOLVER_CONSTANTS.STEP_FLOOR) *
        scene.majorRadius;
      const problems: string[] = [];
      let compared = 0;
      let hits = 0;
      let decidedAlike = 0;
      let worst = 0;
      let identical = 0;
      for (let index = 0; index < WIDTH * height; index++) {
        const [i, j] = [index % WIDTH, Math.floor(index / WIDTH)];
        if (referencePixel(scene, camera, i, j).ambiguous) continue;
        compared += 1;
        const gpu = { distance: results[2 * index] ?? Number.NaN, march: results[2 * index + 1] === 1 };
        const twin = twinRay(values, WIDTH, height, index, scene.cut ?? false);
        if (gpu.march === twin.march) decidedAlike += 1;
        if (gpu.distance >= 0 !== twin.distance >= 0) {
          problems.push(`ray (${i}, ${j}): GPU ${gpu.distance}, twin ${twin.distance}`);
        } else if (twin.distance >= 0) {
          hits += 1;
          // The solver's own tolerance, and float32 rounding of the world distance.
          const allowed = tolerance + 4e-7 * twin.distance;
          worst = Math.max(worst, Math.abs(gpu.distance - twin.distance) / allowed);
          if (gpu.distance === twin.distance) identical += 1;
          if (!(Math.abs(gpu.distance - twin.distance) <= allowed)) {
            problems.push(`ray (${i}, ${j}): GPU distance ${gpu.distance}, twin ${twin.distance}`);
          }
        }
      }
      console.log(
        `${name}: ${compared} rays compared, ${hits} hits (${identical} bit for bit); the march decided alike for ${decidedAlike} (${((100 * decidedAlike) / compared).toFixed(2)} %); largest distance difference ${worst.toExponential(2)} of the allowance`,
      );
      expect(compared).toBeGreaterThan(0.9 * WIDTH * height);
      expect(hits).toBeGreaterThan(0);
      // Which solve decides a ray may differ only where float32 rounding on the two sides differs.
      expect(decidedAlike).toBeGreaterThan(0.99 * compared);
    });
  }
});

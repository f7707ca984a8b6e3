// torusApp.inspect against float64: for a grid of pixels across scenes near, 2 000 radii away,
// r/R = 0.002 and inside the hole, outside ambiguous pixels, the GPU's distance (from the solve
// that drew the pixel) matches the reference tracer's within 1e-5 relative, its roots (the robust
// search run to the end) match the float64 quartic's in number and value, and the float64 quartic's
// first root is the reference tracer's distance (an independent check of the inspector's ray).
// Misses say why, and a point off the picture is refused in words.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { RayInspection } from '../../src/features/inspector/inspection';
import { quarticRealRoots } from '../../src/features/inspector/depressed-quartic';
import { pixelRay } from '../../src/features/inspector/pixel-ray';
import { DEFAULT_STATE, type SceneState } from '../../src/scene/state';
import { add, scale } from '../../src/math/vec3';
import { FLOAT64 } from '../oracles/arithmetic';
import { referenceCamera, referencePixel, type ReferenceScene } from '../oracles/reference-tracer';
import { torusAngles, torusUv } from '../oracles/torus-surface';
import { BrowserSession, type AppPage } from './support/browser-session';
import { readCanvas } from './support/images';
import { ROOT_DIR } from './support/golden';
import { readTexture } from './support/texture-reference';
import { encodeSrgb } from '../../src/scene/colour';
import { resolve } from 'node:path';
import { FAMILY_SCENES } from './support/family-scenes';
import { STRESS_SCENES, sceneParams, type StressScene } from './support/stress-scenes';

let session: BrowserSession;
let app: AppPage;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=240x180&animate=0&view=normal');
});

afterAll(async () => {
  await session?.close();
});

/**
 * Scenes and the distance agreement each is held to: 1e-5 of the distance. Closer than about
 * 0.02 R to the surface float32 itself cannot: a point's coordinates round to about 6e-8 R, and
 * the thin-0.002-close eye is 0.008–0.02 R from the tube, so there 1e-4 (docs/inspector.md).
 */
const GRID_SCENES: readonly { scene: StressScene; relative: number }[] = [
  { scene: stressScene('near-1.5'), relative: 1e-5 },
  { scene: stressScene('near-3'), relative: 1e-5 },
  { scene: stressScene('far-2000'), relative: 1e-5 },
  { scene: stressScene('far-2000-thin'), relative: 1e-5 },
  {
    scene: {
      ...stressScene('thin-0.002-whole'),
      name: 'thin-0.002-tube',
      what: 'r/R 0.002 from 2.2 radii, the tube filling the view',
      target: [0, 0, 1],
      fov: 0.22,
    },
    relative: 1e-5,
  },
  { scene: stressScene('inside-hole'), relative: 1e-5 },
  { scene: stressScene('inside-hole-off'), relative: 1e-5 },
  { scene: stressScene('thin-0.002-close'), relative: 1e-4 },
  { scene: stressScene('horn-near'), relative: 1e-5 },
  { scene: stressScene('spindle-1.5-solid'), relative: 1e-5 },
  { scene: stressScene('spindle-1.5-lemon'), relative: 1e-5 },
];
const GRID = [16, 12] as const;

function stressScene(name: string): StressScene {
  const scene = [...STRESS_SCENES, ...FAMILY_SCENES].find((s) => s.name === name);
  if (!scene) throw new Error(`no stress scene ${name}`);
  return scene;
}

/** The grid's pixels: GRID[0]×GRID[1] pixel centres spread over the picture. */
function gridPixels(scene: ReferenceScene): [number, number][] {
  const pixels: [number, number][] = [];
  for (let b = 0; b < GRID[1]; b++) {
    for (let a = 0; a < GRID[0]; a++) {
      pixels.push([Math.floor(((a + 0.5) * scene.width) / GRID[0]), Math.floor(((b + 0.5) * scene.height) / GRID[1])]);
    }
  }
  return pixels;
}

async function inspectAll(params: Record<string, string>, pixels: [number, number][]): Promise<RayInspection[]> {
  await app.page.evaluate((p) => window.torusApp.set(p), params);
  return app.page.evaluate(async (list) => Promise.all(list.map(([x, y]) => window.torusApp.inspect(x, y))), pixels);
}

/** The scene as app state, for the float64 ray of src/scene/pixel-ray.ts. */
function sceneState(scene: ReferenceScene, minorRadius = scene.minorRadius): SceneState {
  const { majorRadius, eye, target, fov, tilt, spin } = scene;
  return {
    ...DEFAULT_STATE,
    majorRadius,
    minorRadius,
    eye,
    target,
    fov,
    tilt,
    spin,
    spinAxis: scene.spinAxis ?? 'world',
    animate: false,
  };
}

/** Roots ahead of the eye of pixel (i, j)'s float64 quartic with the tube radius scaled by `factor`. */
function rootsAhead(scene: ReferenceScene, i: number, j: number, factor: number): number[] {
  const ray = pixelRay(sceneState(scene, scene.minorRadius * factor), 0, scene.width, scene.height, i, j);
  return quarticRealRoots(ray.coefficients).filter((t) => t > ray.tMin);
}

describe('torusApp.inspect', () => {
  it('refuses a point off the picture in words', async () => {
    const messages = await app.page.evaluate(async () => {
      const tries: [number, number][] = [
        [-1, 5],
        [5, 180],
        [240, 0],
        [Number.NaN, 3],
      ];
      return Promise.all(
        tries.map(([x, y]) =>
          window.torusApp.inspect(x, y).then(
            () => 'resolved',
            (error: Error) => error.message,
          ),
        ),
      );
    });
    for (const message of messages) expect(message).toMatch(/is not a pixel of the 240×180 picture/);
  });

  for (const { scene, relative } of GRID_SCENES) {
    it(`matches float64 across a grid of pixels: ${scene.name} (${scene.what})`, async () => {
      const pixels = gridPixels(scene);
      const inspections = await inspectAll(sceneParams(scene, 'robust'), pixels);
      const picture = await readCanvas(app.page);
      const camera = referenceCamera(scene);
      const close = (value: number, expected: number) => Math.abs(value - expected) <= relative * expected;
      let compared = 0;
      let hits = 0;
      let worst = 0;
      const problems: string[] = [];
      inspections.forEach((inspection, k) => {
        const [i, j] = pixels[k] ?? [0, 0];
        const at = `pixel (${i}, ${j})`;
        const reference = referencePixel(scene, camera, i, j);
        // Ambiguous: the first hit flips or jumps, or the number of roots changes, with r scaled by 1 ± 1e-3.
        const counts = [1 - 1e-3, 1, 1 + 1e-3].map((f) => rootsAhead(scene, i, j, f).length);
        if (reference.ambiguous || counts.some((n) => n !== counts[1])) return;
        compared += 1;
        const { roots } = inspection;
        // The picture drew the same answer (the normal view's background is black).
        const drawn = [0, 1, 2].some((c) => (picture.data[4 * (j * picture.width + i) + c] ?? 0) > 0);
        if (drawn !== inspection.hit) problems.push(`${at}: the picture shows ${drawn ? 'a hit' : 'a miss'}`);
        if (inspection.hit !== reference.hit) problems.push(`${at}: hit ${inspection.hit}, reference ${reference.hit}`);
        if (reference.hit && reference.normal) {
          hits += 1;
          const t = inspection.t ?? Number.NaN;
          worst = Math.max(worst, Math.abs(t - reference.distance) / reference.distance);
          if (!close(t, reference.distance)) problems.push(`${at}: t ${t}, reference ${reference.distance}`);
          const first = roots.reference[0] ?? Number.NaN;
          if (!close(first, reference.distance)) {
            problems.push(`${at}: float64 quartic's first root ${first}, sphere trace ${reference.distance}`);
          }
          const normal = inspection.normal ?? [0, 0, 0];
          const cosine = normal.reduce((sum, c, n) => sum + c * (reference.normal?.[n] ?? 0), 0);
          if (!(cosine > Math.cos(1e-3)))
            problems.push(`${at}: normal ${normal.join(', ')}, reference ${reference.normal.join(', ')}`);
          const ray = camera.ray(i, j);
          const point = add(ray.origin, scale(ray.dir, reference.distance / scene.majorRadius));
          const uv = torusUv(torusAngles(point, scene.minorRadius / scene.majorRadius, FLOAT64), FLOAT64);
          const [u, v] = inspection.uv ?? [Number.NaN, Number.NaN];
          const wrapped = (x: number, y: number) => Math.abs(x - y - Math.round(x - y));
          if (!(wrapped(u, uv[0]) < 1e-4 && wrapped(v, uv[1]) < 1e-4))
            problems.push(`${at}: uv ${u}, ${v}, reference ${uv.join(', ')}`);
        } else if (inspection.miss === null) {
          problems.push(`${at}: a miss without a reason`);
        }
        if (roots.robust.length !== roots.reference.length) {
          problems.push(`${at}: robust roots [${roots.robust.join(', ')}], reference [${roots.reference.join(', ')}]`);
        } else {
          roots.robust.forEach((root, n) => {
            const expected = roots.reference[n] ?? Number.NaN;
            if (!close(root, expected)) problems.push(`${at}: robust root ${n + 1} ${root}, reference ${expected}`);
          });
        }
        if (inspection.disagreements.some((words) => words.includes('robust'))) {
          problems.push(`${at}: the inspector reports ${inspection.disagreements.join('; ')}`);
        }
      });
      console.log(
        `${scene.name}: ${compared} of ${pixels.length} pixels compared, ${hits} hits, worst distance error ${worst.toExponential(2)} relative`,
      );
      // The grid is meant to cover the torus, not only the background.
      expect(compared).toBeGreaterThan(0.8 * pixels.length);
      expect(hits).toBeGreaterThanOrEqual(12);
    });
  }

  it('says why a ray misses', async () => {
    // Eyes inside the bound (the sphere and the slab |y| ≤ r), outside the tube: outwards past the
    // tube, its roots are behind the eye; up through the hole's edge there are none; from outside
    // the sphere, looking away, the ray never meets the bound.
    const cases = [
      { eye: '1.3,0.3,0', target: '2.3,0.3,0', miss: 'roots only behind the eye' },
      { eye: '0.58,0.2,0', target: '0.58,1.2,0', miss: 'no real root' },
      { eye: '0,0,3', target: '0,0,6', miss: 'outside the bound' },
    ];
    for (const { eye, target, miss } of cases) {
      await app.page.evaluate((p) => window.torusApp.set(p), {
        eye,
        target,
        R: '1',
        r: '0.4',
        tilt: '0',
        spin: '0',
        fov: '1',
      });
      const inspection = await app.page.evaluate(() => window.torusApp.inspect(120, 90));
      expect({ eye, hit: inspection.hit, t: inspection.t, miss: inspection.miss }).toEqual({
        eye,
        hit: false,
        t: null,
        miss,
      });
    }
  });

  it('reports the light, the texel and the colour that the pixel shows', async () => {
    await app.page.evaluate(() =>
      window.torusApp.set({
        view: 'shaded',
        pattern: 'geometric',
        eye: '',
        target: '0,0,0',
        fov: '45',
        tilt: '20',
        spin: '30',
        R: '1',
        r: '0.4',
      }),
    );
    const picture = await readCanvas(app.page);
    const scene = { width: picture.width, height: picture.height } as ReferenceScene;
    const pattern = readTexture(resolve(ROOT_DIR, 'textures/geometric.png'));
    const inspections = await app.page.evaluate(
      async (list) => Promise.all(list.map(([x, y]) => window.torusApp.inspect(x, y))),
      gridPixels(scene),
    );
    const lit = inspections.filter((inspection) => inspection.hit && !inspection.antialiased);
    expect(lit.length).toBeGreaterThan(30);
    expect(lit.some((inspection) => inspection.light?.inShadow)).toBe(true);
    for (const inspection of lit) {
      const { colour, light, texel } = inspection;
      if (!colour || !light || !texel)
        throw new Error(`pixel ${inspection.pixel.join(', ')}: a hit without its details`);
      // Ambient and diffuse light the pattern's colour, and the highlight adds white.
      const expected = colour.sampled.map((c) => c * (light.ambient + light.diffuse) + light.highlight);
      colour.shown.forEach((c, n) => expect(c).toBeCloseTo(expected[n] ?? 0, 4));
      if (light.inShadow || light.facingAway) expect(light.diffuse).toBe(0);
      // Nearest filtering: the sample is the texel the coordinate falls in.
      const [tx, ty] = texel.coordinate.map(Math.floor);
      expect(texel.size).toEqual([pattern.width, pattern.height]);
      const at = 3 * ((ty ?? 0) * pattern.width + (tx ?? 0));
      colour.sampled.forEach((c, n) => expect(c).toBeCloseTo(pattern.linear[at + n] ?? -1, 3));
      // What the picture shows there, one sRGB step of rounding apart.
      const [x, y] = inspection.pixel;
      const drawn = [0, 1, 2].map((c) => picture.data[4 * (y * picture.width + x) + c] ?? 0);
      drawn.forEach((byte, n) =>
        expect(Math.abs(byte - encodeSrgb(Math.min(1, colour.shown[n] ?? 0)) * 255)).toBeLessThanOrEqual(1),
      );
      for (const root of [...inspection.roots.classic, ...inspection.roots.robust]) expect(root).toBeGreaterThan(0);
    }
  });
});

// Texture filtering against a supersampled float64 reference of the textured picture (8×8 samples
// per pixel, bilinear lookups averaged in linear light). Per filter mode: a seam detector on views
// centred on each wrap line (with a smooth test image, a seam is a line of pixels far worse than
// the rest), an exact symmetry check of the u seam (spinning the torus by one texture period must
// not change the picture), and an aliasing measure far away and at grazing angles.

import { resolve } from 'node:path';
import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { ReferenceScene } from '../oracles/reference-tracer';
import { fromAzimuthElevation, type Vec3 } from '../../src/math/vec3';
import { FILTERS, type Filter } from '../../src/scene/state';
import { BrowserSession, type AppPage } from './support/browser-session';
import { OUTPUT_DIR, ROOT_DIR, saveScreenshot } from './support/golden';
import { compareImages, readCanvas, writePng, type Image } from './support/images';
import { imageFixtures } from './support/image-files';
import { readTexture, renderTexturedReference, type TexturedReference } from './support/texture-reference';
import { waitInPage } from './support/waits';

const LIGHT = [30, 40] as const;
const SIZE = [160, 120] as const;

interface View {
  readonly name: string;
  readonly eye: Vec3;
  readonly target: Vec3;
  readonly fov: number;
}

const SEAM_VIEWS: readonly View[] = [
  { name: 'u-seam', eye: [4, 1.2, 0.3], target: [1.2, 0, 0], fov: 30 },
  { name: 'v-seam', eye: [3.5, 0.15, 1.6], target: [1.3, 0, 0.6], fov: 25 },
];
const ALIASING_VIEWS: readonly View[] = [
  { name: 'far', eye: [0, 14, 25], target: [0, 0, 0], fov: 7 },
  { name: 'grazing', eye: [0, 0.45, 4.2], target: [0, 0, 0], fov: 32 },
];

let session: BrowserSession;
let app: AppPage;
const files = imageFixtures();
const results: string[] = [];

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open(
    `size=${SIZE[0]}x${SIZE[1]}&animate=0&tilt=0&spin=0&light=${LIGHT.join(',')}&lightFrame=world&specular=0&shadows=0&aa=0`,
  );
});
afterAll(async () => {
  await session?.close();
  if (results.length)
    console.log(`\nTexture filtering against the supersampled reference (sRGB levels):\n${results.join('\n')}`);
});

const scene = (view: View): ReferenceScene => ({
  majorRadius: 1,
  minorRadius: 0.4,
  eye: view.eye,
  target: view.target,
  fov: view.fov,
  tilt: 0,
  spin: 0,
  width: SIZE[0],
  height: SIZE[1],
});

async function render(page: Page, view: View, filter: Filter, extra: Record<string, string> = {}): Promise<Image> {
  await page.evaluate((p) => window.torusApp.set(p), {
    eye: view.eye.join(','),
    target: view.target.join(','),
    fov: String(view.fov),
    filter,
    ...extra,
  });
  return readCanvas(page);
}

/** Largest channel difference from the reference per pixel (NaN off the torus's interior). */
function errorMap(image: Image, reference: TexturedReference): Float64Array {
  const out = new Float64Array(reference.interior.length).fill(Number.NaN);
  for (let k = 0; k < out.length; k++) {
    if (!reference.interior[k]) continue;
    let e = 0;
    for (let c = 0; c < 3; c++)
      e = Math.max(e, Math.abs((image.data[k * 4 + c] ?? 0) - (reference.image.data[k * 4 + c] ?? 0)));
    out[k] = e;
  }
  return out;
}

/**
 * Seam pixels far worse than the pixels around them (the non-seam interior pixels within two
 * pixels): worse than max(12, 3 × their median + 6) levels. A seam is a line of such pixels;
 * filtering that is merely blurrier than the reference is blurrier all around and shows none.
 */
function seamOutliers(
  errors: Float64Array,
  reference: TexturedReference,
  width: number,
): { seam: number; outliers: number } {
  let seam = 0;
  let outliers = 0;
  const height = errors.length / width;
  for (let k = 0; k < errors.length; k++) {
    if (!reference.seam[k] || Number.isNaN(errors[k] ?? NaN)) continue;
    seam++;
    const [i, j] = [k % width, Math.floor(k / width)];
    const around: number[] = [];
    for (let dj = -2; dj <= 2; dj++) {
      for (let di = -2; di <= 2; di++) {
        const [x, y] = [i + di, j + dj];
        const q = y * width + x;
        if (x < 0 || y < 0 || x >= width || y >= height || reference.seam[q] || Number.isNaN(errors[q] ?? NaN))
          continue;
        around.push(errors[q] ?? 0);
      }
    }
    const local = around.length > 0 ? percentile(around, 0.5) : 0;
    if ((errors[k] ?? 0) > Math.max(12, 3 * local + 6)) outliers++;
  }
  return { seam, outliers };
}

const percentile = (values: number[], p: number) =>
  [...values].sort((a, b) => a - b)[Math.floor((values.length - 1) * p)] ?? 0;
const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);

describe('no seam where u or v wraps', () => {
  let smooth: ReturnType<typeof readTexture>;
  beforeAll(async () => {
    smooth = readTexture(files.smooth);
    await (await app.page.$('input#image-file'))!.uploadFile(files.smooth);
    await waitInPage(
      app.page,
      'the smooth test image to be chosen',
      () => window.torusApp.state().pattern === 'image-1',
      [],
    );
  });

  for (const view of SEAM_VIEWS) {
    it(`${view.name}: no line of outlier pixels in any filter mode`, async () => {
      const reference = renderTexturedReference(scene(view), smooth, fromAzimuthElevation(...LIGHT));
      writePng(resolve(OUTPUT_DIR, 'filtering', `${view.name}.reference.png`), reference.image);
      for (const filter of FILTERS) {
        const image = await render(app.page, view, filter);
        saveScreenshot(`filter-${view.name}-${filter}`, image);
        const { seam, outliers } = seamOutliers(errorMap(image, reference), reference, SIZE[0]);
        results.push(`${view.name} ${filter}: ${seam} seam pixels, ${outliers} far worse than their neighbours`);
        expect(seam, 'the view straddles the wrap line').toBeGreaterThan(50);
        expect(outliers / seam, `${filter}: share of seam pixels far worse than their neighbours`).toBeLessThanOrEqual(
          0.03,
        );
      }
    });
  }

  it('u-seam: spinning the torus by one texture period leaves the picture unchanged', async () => {
    await app.page.evaluate(() => window.torusApp.set({ pattern: 'checkered' }));
    const view = SEAM_VIEWS[0]!;
    const period = 360 / 3;
    for (const filter of ['trilinear', 'anisotropic'] as const) {
      const a = await render(app.page, view, filter, { spin: '10' });
      const b = await render(app.page, view, filter, { spin: String(10 + period) });
      const { differing, maxDelta } = compareImages(a, b, 3);
      expect(differing, `${filter}: pixels more than 3/255 apart (max ${maxDelta})`).toBeLessThanOrEqual(5);
    }
    await app.page.evaluate(() => window.torusApp.set({ spin: '0' }));
  });
});

describe('aliasing', () => {
  const checkered = readTexture(resolve(ROOT_DIR, 'textures/checkered.png'));
  for (const view of ALIASING_VIEWS) {
    it(`${view.name}: mipmapped modes alias least`, async () => {
      await app.page.evaluate(() => window.torusApp.set({ pattern: 'checkered' }));
      const reference = renderTexturedReference(scene(view), checkered, fromAzimuthElevation(...LIGHT));
      writePng(resolve(OUTPUT_DIR, 'filtering', `${view.name}.reference.png`), reference.image);
      const meanError: Record<string, number> = {};
      for (const filter of FILTERS) {
        const image = await render(app.page, view, filter);
        saveScreenshot(`filter-${view.name}-${filter}`, image);
        meanError[filter] = mean([...errorMap(image, reference)].filter((e) => !Number.isNaN(e)));
      }
      results.push(`${view.name}: mean error ${FILTERS.map((f) => `${f} ${meanError[f]?.toFixed(2)}`).join(', ')}`);
      const e = meanError as Record<Filter, number>;
      expect(e.anisotropic).toBeLessThanOrEqual(e.trilinear);
      expect(e.trilinear).toBeLessThan(0.6 * e.nearest);
      expect(e.linear).toBeLessThanOrEqual(e.nearest);
      expect(e.anisotropic).toBeLessThan(3);
    });
  }
});

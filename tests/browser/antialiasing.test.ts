// Anti-aliasing against a 16×16-supersampled float64 reference of the mask view's coverage, on
// five scenes: the mean coverage error over edge pixels (reference coverage strictly between 0
// and 1) must drop at least 4× with aa=1, and no pixel may be off by more than 1/4. The shaded
// colour of the same edge pixels is held to the same targets against the shaded picture rendered
// 8×8 larger without anti-aliasing and averaged down in linear light.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { ReferenceScene } from '../oracles/reference-tracer';
import { BrowserSession, type AppPage } from './support/browser-session';
import { saveScreenshot } from './support/golden';
import { readCanvas } from './support/images';
import { renderCoverageReference } from './support/coverage-reference';
import { referenceSceneParams } from './support/stress-scenes';

const SIZE = [160, 120] as const;

const scene = (name: string, extra: Partial<ReferenceScene>): ReferenceScene & { name: string } => ({
  name,
  majorRadius: 1,
  minorRadius: 0.4,
  eye: [0, 2.2, 3.9],
  target: [0, 0, 0],
  fov: 45,
  tilt: 28,
  spin: 20,
  width: SIZE[0],
  height: SIZE[1],
  ...extra,
});

const SCENES = [
  scene('default', {}),
  scene('close-up', { eye: [0.3, 0.55, 1.2], target: [0.3, 0.2, 0], tilt: 0, spin: 0 }),
  scene('far', { eye: [0, 1000, 1732], fov: 0.08, tilt: 10 }),
  scene('nearly-edge-on', { eye: [0, 0.5, 4.5], minorRadius: 0.25, tilt: 3, spin: 40 }),
  scene('inside-hole', { eye: [0, 0.1, 0], target: [1, 0, 0.3], fov: 100, tilt: 0, spin: 0 }),
];

let session: BrowserSession;
let app: AppPage;
const rows: string[] = [];

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open(`size=${SIZE[0]}x${SIZE[1]}&animate=0&view=mask`);
});
afterAll(async () => {
  await session?.close();
  if (rows.length)
    console.log(`\nAnti-aliasing: coverage error against the 16×16 float64 reference (mask view)\n${rows.join('\n')}`);
});

async function coverage(aa: boolean, s: (typeof SCENES)[number]): Promise<Float64Array> {
  await app.page.evaluate((p) => window.torusApp.set(p), { ...referenceSceneParams(s), aa: aa ? '1' : '0' });
  const image = await readCanvas(app.page);
  saveScreenshot(`aa-${s.name}-${aa ? 'on' : 'off'}`, image);
  const out = new Float64Array(image.width * image.height);
  for (let k = 0; k < out.length; k++) out[k] = (image.data[k * 4] ?? 0) / 255;
  return out;
}

describe('anti-aliasing coverage', () => {
  for (const s of SCENES) {
    it(`${s.name}: mean edge error down at least 4×, no pixel off by more than 1/4`, async () => {
      const reference = renderCoverageReference(s);
      const score = (picture: Float64Array) => {
        let sum = 0;
        let edges = 0;
        let worst = 0;
        for (let k = 0; k < reference.length; k++) {
          const error = Math.abs((picture[k] ?? 0) - (reference[k] ?? 0));
          worst = Math.max(worst, error);
          const ref = reference[k] ?? 0;
          if (ref > 0 && ref < 1) {
            sum += error;
            edges++;
          }
        }
        return { mean: sum / Math.max(1, edges), worst, edges };
      };
      const before = score(await coverage(false, s));
      const after = score(await coverage(true, s));
      rows.push(
        `${s.name}: ${after.edges} edge pixels; mean ${before.mean.toFixed(3)} → ${after.mean.toFixed(3)} (${(before.mean / after.mean).toFixed(1)}×); max ${before.worst.toFixed(3)} → ${after.worst.toFixed(3)}`,
      );
      expect(after.edges).toBeGreaterThan(50);
      expect(before.mean / after.mean).toBeGreaterThanOrEqual(4);
      expect(after.worst).toBeLessThanOrEqual(0.25);
    });
  }
});

/** sRGB byte to linear light and back (IEC 61966-2-1). */
const toLinear = (byte: number) => {
  const c = byte / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
};

/** The shaded picture of `s` at `factor`× its size without anti-aliasing, averaged down in linear light. */
async function shadedReference(s: (typeof SCENES)[number], extra: Record<string, string>, factor: number) {
  const size = `${SIZE[0] * factor}x${SIZE[1] * factor}`;
  await app.page.evaluate((p) => window.torusApp.set(p), {
    ...referenceSceneParams(s),
    ...extra,
    view: 'shaded',
    aa: '0',
    size,
  });
  const big = await readCanvas(app.page);
  const out = new Float64Array(SIZE[0] * SIZE[1] * 3);
  for (let y = 0; y < big.height; y++) {
    for (let x = 0; x < big.width; x++) {
      const at = (Math.floor(y / factor) * SIZE[0] + Math.floor(x / factor)) * 3;
      for (let c = 0; c < 3; c++)
        out[at + c] = (out[at + c] ?? 0) + toLinear(big.data[(y * big.width + x) * 4 + c] ?? 0);
    }
  }
  const encode = (l: number) => (l <= 0.0031308 ? 12.92 * l : 1.055 * l ** (1 / 2.4) - 0.055);
  return out.map((sum) => encode(sum / (factor * factor)));
}

const colourRows: string[] = [];
afterAll(() => {
  if (colourRows.length)
    console.log(
      `\nAnti-aliasing: shaded colour at edge pixels against the 8×8 supersampled picture\n${colourRows.join('\n')}`,
    );
});

describe('anti-aliasing of the shaded colour', () => {
  const cases: { s: (typeof SCENES)[number]; extra: Record<string, string> }[] = [
    { s: SCENES[0]!, extra: { texture: '0' } },
    { s: SCENES[1]!, extra: { texture: '0', light: '200,20', lightFrame: 'world' } },
    { s: SCENES[3]!, extra: { texture: '1', filter: 'trilinear' } },
  ];
  for (const { s, extra } of cases) {
    it(`${s.name} (${Object.entries(extra)
      .map(([k, v]) => `${k}=${v}`)
      .join(' ')}): colour error at edges down at least 4×, no pixel off by more than 1/4`, async () => {
      const reference = renderCoverageReference(s);
      const colour = await shadedReference(s, extra, 8);
      const shaded = async (aa: boolean) => {
        await app.page.evaluate((p) => window.torusApp.set(p), {
          ...referenceSceneParams(s),
          ...extra,
          view: 'shaded',
          aa: aa ? '1' : '0',
        });
        const image = await readCanvas(app.page);
        saveScreenshot(`aa-colour-${s.name}-${aa ? 'on' : 'off'}`, image);
        return image;
      };
      const score = (image: Awaited<ReturnType<typeof shaded>>) => {
        let sum = 0;
        let edges = 0;
        let worst = 0;
        for (let k = 0; k < reference.length; k++) {
          const cover = reference[k] ?? 0;
          if (cover <= 0 || cover >= 1) continue;
          let error = 0;
          for (let c = 0; c < 3; c++)
            error = Math.max(error, Math.abs((image.data[k * 4 + c] ?? 0) / 255 - (colour[k * 3 + c] ?? 0)));
          sum += error;
          edges++;
          worst = Math.max(worst, error);
        }
        return { mean: sum / Math.max(1, edges), worst, edges };
      };
      const before = score(await shaded(false));
      const after = score(await shaded(true));
      colourRows.push(
        `${s.name}: ${after.edges} edge pixels; mean ${before.mean.toFixed(3)} → ${after.mean.toFixed(3)} (${(before.mean / after.mean).toFixed(1)}×); max ${before.worst.toFixed(3)} → ${after.worst.toFixed(3)}`,
      );
      expect(after.edges).toBeGreaterThan(50);
      expect(before.mean / after.mean).toBeGreaterThanOrEqual(4);
      expect(after.worst).toBeLessThanOrEqual(0.25);
    });
  }
});

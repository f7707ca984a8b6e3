// Anti-aliasing against a 16×16-supersampled float64 reference of the mask view's coverage, on
// five scenes: the mean coverage error over edge pixels (reference coverage strictly between 0
// and 1) must drop at least 4× with aa=1, and no pixel may be off by more than 1/4.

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

  it('caused no page or console errors', () => {
    expect(app.problems).toEqual([]);
  });
});

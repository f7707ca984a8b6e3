// Self-shadowing against the float64 reference shadow mask, in the `shadow` view (lit 1, facing
// away 0.5, shadowed by the torus 0.25, miss 0): away from the reference's own boundaries (a
// pixel with a neighbour of another class) every pixel must agree, so there is no shadow acne
// (isolated shadowed pixels on lit surface) and no light leaking into shadows.

import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Lighting, renderReference, renderReferenceShadows } from '../oracles/reference-tracer';
import { apply, transpose, worldFromObject } from '../../src/math/rotation';
import { fromAzimuthElevation, type Vec3 } from '../../src/math/vec3';
import { BrowserSession, type AppPage } from './support/browser-session';
import { OUTPUT_DIR, saveScreenshot } from './support/golden';
import { readCanvas, writePng, type Image } from './support/images';
import { referenceSceneParams, type StressScene } from './support/stress-scenes';

interface ShadowScene extends StressScene {
  readonly light: readonly [number, number];
  readonly lightFrame: 'object' | 'world';
}

const scene = (name: string, what: string, extra: Partial<ShadowScene>): ShadowScene => ({
  name,
  what,
  majorRadius: 1,
  minorRadius: 0.4,
  eye: [0, 2.2, 3.4],
  target: [0, 0, 0],
  fov: 45,
  tilt: 0,
  spin: 0,
  width: 200,
  height: 150,
  light: [30, 15],
  lightFrame: 'world',
  ...extra,
});

const SCENES: readonly ShadowScene[] = [
  scene('low-sun', 'light 15° above the plane: the ring shadows its inside', {}),
  scene('grazing-sun', 'light 4° above the plane', { light: [100, 4] }),
  scene('from-below', 'light from below, tilted torus', { light: [-60, -25], tilt: 35, spin: 20 }),
  scene('fat-tube', 'r/R 0.8 under a low light', { minorRadius: 0.8, light: [200, 10], eye: [0, 3, 4] }),
  scene('thin-tube', 'r/R 0.12 seen close', {
    minorRadius: 0.12,
    eye: [0.5, 0.45, 1.6],
    target: [0, 0, 0.6],
    light: [170, 6],
  }),
  scene('object-light', 'light in the torus frame, tilted and spun', {
    lightFrame: 'object',
    light: [250, 20],
    tilt: 60,
    spin: -30,
  }),
  scene('horn', 'horn torus (r/R 1) under a low light', { minorRadius: 1, light: [40, 20], eye: [0, 3.5, 5] }),
  scene('spindle-cut', 'spindle r/R 1.5 cut open: the kept apple shadows the lemon, the removed half nothing', {
    minorRadius: 1.5,
    eye: [0.5, 3, 5],
    light: [150, 35],
    cut: true,
  }),
];

const CODES: [number, number, number][] = [
  [Lighting.Miss, 0, 10],
  [Lighting.Shadowed, 40, 90],
  [Lighting.FacingAway, 100, 160],
  [Lighting.Lit, 200, 256],
];

function decode(image: Image): Uint8Array {
  const out = new Uint8Array(image.width * image.height);
  for (let k = 0; k < out.length; k++) {
    const grey = image.data[k * 4] ?? 0;
    const code = CODES.find(([, lo, hi]) => grey >= lo && grey < hi);
    if (!code) throw new Error(`pixel ${k}: grey ${grey} is no shadow-view class`);
    out[k] = code[0];
  }
  return out;
}

let session: BrowserSession;
let app: AppPage;
beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=200x150&animate=0&view=shadow');
});
afterAll(async () => session?.close());

describe('self-shadowing against the float64 shadow mask', () => {
  for (const s of SCENES) {
    it(`${s.name}: ${s.what}`, async () => {
      const pose = worldFromObject(s.tilt, s.spin);
      const light = fromAzimuthElevation(s.light[0], s.light[1]);
      const toLight: Vec3 = s.lightFrame === 'object' ? light : apply(transpose(pose), light);
      const reference = renderReferenceShadows(s, toLight);
      const ambiguous = renderReference(s).ambiguous;
      await app.page.evaluate((p) => window.torusApp.set(p), {
        ...referenceSceneParams(s),
        light: s.light.join(','),
        lightFrame: s.lightFrame,
      });
      const image = await readCanvas(app.page);
      saveScreenshot(`shadow-${s.name}`, image);
      const ours = decode(image);
      const { width, height } = s;
      const nearBoundary = (i: number, j: number) => {
        const own = reference[j * width + i];
        for (let dj = -1; dj <= 1; dj++) {
          for (let di = -1; di <= 1; di++) {
            const x = i + di;
            const y = j + dj;
            if (x >= 0 && y >= 0 && x < width && y < height && reference[y * width + x] !== own) return true;
          }
        }
        return false;
      };
      const marks = new Uint8Array(width * height * 4);
      const wrong: string[] = [];
      let shadowed = 0;
      for (let j = 0; j < height; j++) {
        for (let i = 0; i < width; i++) {
          const k = j * width + i;
          if (reference[k] === Lighting.Shadowed) shadowed++;
          const grey = ours[k] === Lighting.Miss ? 0 : 90;
          marks.set([grey, grey, grey, 255], k * 4);
          if (ambiguous[k] || nearBoundary(i, j) || ours[k] === reference[k]) continue;
          wrong.push(`(${i}, ${j}) ours ${ours[k]} reference ${reference[k]}`);
          marks.set([255, 0, 0, 255], k * 4);
        }
      }
      writePng(resolve(OUTPUT_DIR, 'shadows', `${s.name}.mistakes.png`), { width, height, data: marks });
      expect(shadowed, 'the scene has cast shadows to check').toBeGreaterThan(50);
      expect(wrong.slice(0, 10), `${wrong.length} pixels disagree`).toEqual([]);
    });
  }
});

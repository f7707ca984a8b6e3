// Golden images: tests/goldens/<name>.png, changed only by `npm run golden:update`
// (GOLDEN_UPDATE=1). Every rendered picture is also written to tests/output/screenshots/ to be
// looked at; a failing comparison writes actual, expected and diff PNGs to
// tests/output/golden-failures/.

import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { assertNotBlank, compareImages, readPng, writePng, type Image } from './images';

const ROOT = resolve(import.meta.dirname, '../../..');
export const ROOT_DIR = ROOT;
export const GOLDEN_DIR = resolve(ROOT, 'tests/goldens');
export const OUTPUT_DIR = resolve(ROOT, 'tests/output');
export const UPDATING = process.env.GOLDEN_UPDATE === '1';

/**
 * SwiftShader renders deterministically, so the tolerance is tight: a channel may differ by at
 * most 2/255 (rounding in a different CPU's code path), and at most 0.05 % of the pixels may
 * differ by more (a nearest-filtered texel boundary flipping on a different CPU).
 */
export const CHANNEL_TOLERANCE = 2;
export const OUTLIER_FRACTION = 0.0005;

export function saveScreenshot(name: string, image: Image): string {
  const path = resolve(OUTPUT_DIR, 'screenshots', `${name}.png`);
  writePng(path, image);
  return path;
}

/** Compares `image` with its golden (or writes the golden when updating). */
export function expectGolden(name: string, image: Image, path = resolve(GOLDEN_DIR, `${name}.png`)): void {
  assertNotBlank(image);
  saveScreenshot(name, image);
  if (UPDATING) {
    writePng(path, image);
    return;
  }
  if (!existsSync(path)) throw new Error(`No golden ${path}: run "npm run golden:update" and look at the picture.`);
  const expected = readPng(path);
  const { differing, maxDelta, diff } = compareImages(image, expected, CHANNEL_TOLERANCE);
  const allowed = Math.floor(OUTLIER_FRACTION * image.width * image.height);
  if (differing > allowed) {
    const dir = resolve(OUTPUT_DIR, 'golden-failures');
    writePng(resolve(dir, `${name}.actual.png`), image);
    writePng(resolve(dir, `${name}.expected.png`), expected);
    writePng(resolve(dir, `${name}.diff.png`), diff);
    throw new Error(
      `${name}: ${differing} pixels differ by more than ${CHANNEL_TOLERANCE}/255 (max ${maxDelta}; ${allowed} allowed); see ${dir}`,
    );
  }
}

// Generates the built-in pattern images in textures/ (npm run textures). Every pattern is periodic
// over the image so that repeat addressing tiles it without a seam. Edges are 4×4 supersampled.

import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';

const SIZE = 512;
const SUBSAMPLES = 4;

const hex = (text) => [1, 3, 5].map((i) => parseInt(text.slice(i, i + 2), 16));

/** Writes textures/<name>.png from `colourAt(x, y)` over [0, SIZE)², colours as sRGB [r, g, b]. */
function writePattern(name, colourAt) {
  const png = new PNG({ width: SIZE, height: SIZE, colorType: 2 });
  for (let y = 0; y < SIZE; y++) {
    for (let x = 0; x < SIZE; x++) {
      const sum = [0, 0, 0];
      for (let sy = 0; sy < SUBSAMPLES; sy++) {
        for (let sx = 0; sx < SUBSAMPLES; sx++) {
          const c = colourAt(x + (sx + 0.5) / SUBSAMPLES, y + (sy + 0.5) / SUBSAMPLES);
          for (let k = 0; k < 3; k++) sum[k] += c[k];
        }
      }
      const at = (y * SIZE + x) * 4;
      for (let k = 0; k < 3; k++) png.data[at + k] = Math.round(sum[k] / SUBSAMPLES ** 2);
      png.data[at + 3] = 255;
    }
  }
  writeFileSync(new URL(`../textures/${name}.png`, import.meta.url), PNG.sync.write(png, { colorType: 2 }));
}

// Checkered: 8 × 8 squares.
const CREAM = hex('#f2ecdf');
const BRICK = hex('#a3342b');
writePattern('checkered', (x, y) => ((Math.floor(x / 64) + Math.floor(y / 64)) % 2 === 0 ? CREAM : BRICK));

// Geometric: a 128-pixel tile of a ring, a diamond and corner quarter-discs.
const NAVY = hex('#1d2a4a');
const GOLD = hex('#e2a93b');
const TEAL = hex('#2f9c95');
const ROSE = hex('#d8576b');
writePattern('geometric', (x, y) => {
  const u = (x % 128) - 64;
  const v = (y % 128) - 64;
  const r = Math.hypot(u, v);
  if (Math.abs(u) + Math.abs(v) < 30) return TEAL;
  if (r > 38 && r < 50) return GOLD;
  const corner = Math.hypot(64 - Math.abs(u), 64 - Math.abs(v));
  if (corner < 22) return ROSE;
  return NAVY;
});

// Waves: bands that run around the tube, bent by a sine around the ring.
const PALETTE = ['#0f3057', '#00587a', '#008891', '#e7e7de'].map(hex);
writePattern('waves', (x, y) => {
  const phase = (4 * y) / SIZE + 0.18 * Math.sin((2 * Math.PI * 3 * x) / SIZE);
  const band = Math.floor((((phase % 1) + 1) % 1) * PALETTE.length);
  return PALETTE[band];
});

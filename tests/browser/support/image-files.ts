// Image files for the upload tests, written to tests/output/fixtures/ when first asked for: real
// PNGs made with pngjs, and broken ones (truncated, empty, text named .png, a format the browser
// cannot decode, an SVG with script, an image wider than the GPU allows).

import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { PNG } from 'pngjs';
import { OUTPUT_DIR } from './golden';

const DIR = resolve(OUTPUT_DIR, 'fixtures');

export function pngBytes(width: number, height: number, colourAt: (x: number, y: number) => [number, number, number]): Buffer {
  const png = new PNG({ width, height });
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const [r, g, b] = colourAt(x, y);
      png.data.set([r, g, b, 255], (y * width + x) * 4);
    }
  }
  return PNG.sync.write(png);
}

/** Green and blue stripes: unmistakable on the torus. */
export const stripes = (x: number, y: number): [number, number, number] => ((x >> 4) % 2 === 0 ? [20, 200, 60] : [30, 60, 220]);

function write(name: string, bytes: Buffer | string): string {
  mkdirSync(DIR, { recursive: true });
  const path = resolve(DIR, name);
  writeFileSync(path, bytes);
  return path;
}

/** Smooth colour waves, periodic over the image: no edge anywhere, least of all at the wrap lines. */
export const smoothWaves = (x: number, y: number): [number, number, number] => {
  const wave = (a: number) => Math.round(255 * (0.5 + 0.35 * Math.sin(2 * Math.PI * a)));
  return [wave((2 * x) / 256), wave((3 * y) / 256 + 0.1), wave((x + y) / 256 + 0.3)];
};

export function imageFixtures() {
  const good = pngBytes(128, 64, stripes);
  return {
    good: write('stripes.png', good),
    second: write('red.png', pngBytes(32, 32, () => [220, 30, 30])),
    truncated: write('truncated.png', good.subarray(0, Math.floor(good.length / 2))),
    empty: write('empty.png', Buffer.alloc(0)),
    text: write('notes.png', 'This is a text file, not a picture.\n'),
    tiff: write('scan.tiff', Buffer.concat([Buffer.from('II*\0'), Buffer.alloc(64, 7)])),
    svg: write('script.svg', '<svg xmlns="http://www.w3.org/2000/svg" width="64" height="64"><script>window.__svgRan = 1</script><rect width="64" height="64" fill="red"/></svg>'),
    wide: write('wide.png', pngBytes(9000, 8, stripes)),
    smooth: write('smooth-waves.png', pngBytes(256, 256, smoothWaves)),
  };
}

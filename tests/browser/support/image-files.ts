// Image files for the upload tests, written to tests/output/fixtures/ when first asked for: real
// PNGs made with pngjs, and broken ones (truncated, empty, text named .png, a format the browser
// cannot decode, an SVG with script, an image wider than the GPU allows).

import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { deflateSync } from 'node:zlib';
import { resolve } from 'node:path';
import { PNG } from 'pngjs';
import { OUTPUT_DIR } from './golden';

const DIR = resolve(OUTPUT_DIR, 'fixtures');

export function pngBytes(
  width: number,
  height: number,
  colourAt: (x: number, y: number) => [number, number, number],
): Buffer {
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
export const stripes = (x: number, _y: number): [number, number, number] =>
  (x >> 4) % 2 === 0 ? [20, 200, 60] : [30, 60, 220];

const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

function crc32(bytes: Buffer): number {
  let c = 0xffffffff;
  for (const b of bytes) c = (CRC_TABLE[(c ^ b) & 0xff] ?? 0) ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type: string, data: Buffer): Buffer {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, 'ascii');
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
  return Buffer.concat([head, data, crc]);
}

/** A grey RGB PNG of any size, written row by row without holding the RGBA image (16000² fits). */
function greyPng(width: number, height: number): Buffer {
  const row = width * 3 + 1;
  const raw = Buffer.alloc(row * height, 128);
  for (let y = 0; y < height; y++) raw[y * row] = 0;
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 2, 0, 0, 0], 8);
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', header),
    chunk('IDAT', deflateSync(raw, { level: 9 })),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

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

/** A 16000×16000 PNG (768 MB of pixels, under a megabyte of file), made once. */
export function hugePng(): string {
  const path = resolve(DIR, 'huge-16000.png');
  return existsSync(path) ? path : write('huge-16000.png', greyPng(16000, 16000));
}

export function imageFixtures() {
  const good = pngBytes(128, 64, stripes);
  return {
    good: write('stripes.png', good),
    second: write(
      'red.png',
      pngBytes(32, 32, () => [220, 30, 30]),
    ),
    truncated: write('truncated.png', good.subarray(0, Math.floor(good.length / 2))),
    empty: write('empty.png', Buffer.alloc(0)),
    text: write('notes.png', 'This is a text file, not a picture.\n'),
    tiff: write('scan.tiff', Buffer.concat([Buffer.from('II*\0'), Buffer.alloc(64, 7)])),
    svg: write(
      'script.svg',
      '<svg xmlns="http://www.w3.org/2000/svg" width="64" height="64"><script>window.__svgRan = 1</script><rect width="64" height="64" fill="red"/></svg>',
    ),
    wide: write('wide.png', pngBytes(9000, 8, stripes)),
    smooth: write('smooth-waves.png', pngBytes(256, 256, smoothWaves)),
    corrupt: write('corrupt.png', Buffer.concat([good.subarray(0, 33), Buffer.alloc(good.length - 33, 0x5a)])),
  };
}

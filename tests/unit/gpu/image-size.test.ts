// Image sizes read from file headers, so that a huge image is decoded straight to a size that
// fits the GPU: PNG, GIF, BMP, JPEG and the three WebP variants; unknown data gives null.

import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { imageSizeFromHeader } from '../../../src/gpu/image-size';

const view = (bytes: number[] | Uint8Array) => new DataView(Uint8Array.from(bytes).buffer);

describe('imageSizeFromHeader', () => {
  it('reads a PNG', () => {
    const png = PNG.sync.write(new PNG({ width: 321, height: 123 }));
    expect(imageSizeFromHeader(view(png))).toEqual({ width: 321, height: 123 });
  });

  it('reads a GIF', () => {
    expect(imageSizeFromHeader(view([0x47, 0x49, 0x46, 0x38, 0x39, 0x61, 0x40, 0x01, 0xf0, 0x00]))).toEqual({
      width: 320,
      height: 240,
    });
  });

  it('reads a BMP, top-down or bottom-up', () => {
    const bmp = new Uint8Array(26);
    bmp.set([0x42, 0x4d]);
    new DataView(bmp.buffer).setInt32(18, 640, true);
    new DataView(bmp.buffer).setInt32(22, -480, true);
    expect(imageSizeFromHeader(new DataView(bmp.buffer))).toEqual({ width: 640, height: 480 });
  });

  it('reads a JPEG frame header after other segments', () => {
    const bytes = [
      0xff, 0xd8, 0xff, 0xe0, 0x00, 0x04, 0x00, 0x00, 0xff, 0xc4, 0x00, 0x02, 0xff, 0xc0, 0x00, 0x11, 0x08, 0x3e, 0x80,
      0x1f, 0x40, 0x03,
    ];
    expect(imageSizeFromHeader(view(bytes))).toEqual({ width: 8000, height: 16000 });
  });

  it('reads WebP: lossy, lossless and extended', () => {
    const riff = (chunk: string, body: number[]) =>
      [...'RIFF']
        .map((c) => c.charCodeAt(0))
        .concat(
          [0, 0, 0, 0],
          [...`WEBP${chunk}`].map((c) => c.charCodeAt(0)),
          body,
        );
    const vp8 = riff('VP8 ', [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x20, 0x03, 0x58, 0x02]);
    expect(imageSizeFromHeader(view(vp8))).toEqual({ width: 800, height: 600 });
    const bits = (799 & 0x3fff) | ((599 & 0x3fff) << 14);
    const vp8l = riff('VP8L', [
      0,
      0,
      0,
      0,
      0x2f,
      bits & 0xff,
      (bits >> 8) & 0xff,
      (bits >> 16) & 0xff,
      (bits >>> 24) & 0xff,
    ]);
    expect(imageSizeFromHeader(view(vp8l))).toEqual({ width: 800, height: 600 });
    const vp8x = riff('VP8X', [0, 0, 0, 0, 0, 0, 0, 0, 0x7f, 0x3e, 0x00, 0x7f, 0x3e, 0x00]);
    expect(imageSizeFromHeader(view(vp8x))).toEqual({ width: 16000, height: 16000 });
  });

  it('gives null for anything else', () => {
    expect(imageSizeFromHeader(view([...'This is text'].map((c) => c.charCodeAt(0))))).toBeNull();
    expect(imageSizeFromHeader(view([]))).toBeNull();
  });
});

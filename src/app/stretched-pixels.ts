// A read-back picture stretched bilinearly to a larger size, as the compositor shows a drawing
// buffer presented smaller than its box: what a copy of such a loop frame holds. Sample centres
// map onto sample centres, clamped at the edges.

import type { Pixels } from '../gpu/canvas-readback';

/** `pixels` at `width`×`height` (the same object where the size already matches). */
export function stretchPixels(pixels: Pixels, width: number, height: number): Pixels {
  if (pixels.width === width && pixels.height === height) return pixels;
  const data = new Uint8Array(width * height * 4);
  const from = pixels.data;
  /** The two source samples either side of an output sample's centre, and the far one's weight. */
  const taps = (i: number, outSize: number, inSize: number): [number, number, number] => {
    const at = Math.min(Math.max(((i + 0.5) * inSize) / outSize - 0.5, 0), inSize - 1);
    const near = Math.floor(at);
    return [near, Math.min(near + 1, inSize - 1), at - near];
  };
  const columns = Array.from({ length: width }, (_, x) => taps(x, width, pixels.width));
  for (let y = 0; y < height; y++) {
    const [y0, y1, wy] = taps(y, height, pixels.height);
    const row0 = y0 * pixels.width;
    const row1 = y1 * pixels.width;
    for (let x = 0; x < width; x++) {
      const [x0, x1, wx] = columns[x] as [number, number, number];
      for (let c = 0; c < 4; c++) {
        const top = (from[(row0 + x0) * 4 + c] ?? 0) * (1 - wx) + (from[(row0 + x1) * 4 + c] ?? 0) * wx;
        const bottom = (from[(row1 + x0) * 4 + c] ?? 0) * (1 - wx) + (from[(row1 + x1) * 4 + c] ?? 0) * wx;
        data[(y * width + x) * 4 + c] = Math.round(top * (1 - wy) + bottom * wy);
      }
    }
  }
  return { width, height, data };
}

// Reads a saved video back with mediabunny in Chromium (WebCodecs decodes it): the track's codec and
// size, the file's duration, every frame's timestamp and the RGBA pixels of chosen frames. Runs in
// a page of its own (the static server's favicon, a document without the app's security policy),
// with mediabunny's own bundle from node_modules.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserSession } from './browser-session';
import { ROOT_DIR } from './golden';
import type { Image } from './images';

export interface DecodedVideo {
  readonly codec: string | null;
  readonly width: number;
  readonly height: number;
  /** Seconds, as the container states it (the end of the last frame). */
  readonly duration: number;
  /** Presentation times of the decoded frames, seconds, in order. */
  readonly timestamps: readonly number[];
  /** The frames asked for, by index. */
  readonly frames: ReadonlyMap<number, Image>;
}

const bundle = resolve(ROOT_DIR, 'node_modules/mediabunny/dist/bundles/mediabunny.min.mjs');

export async function decodeVideo(session: BrowserSession, bytes: Uint8Array, wanted: number[]): Promise<DecodedVideo> {
  const page = await session.context.newPage();
  try {
    await page.goto(`${session.server.url}favicon.svg`);
    const result = await page.evaluate(
      async (source: string, base64: string, indices: number[]) => {
        type Mediabunny = typeof import('mediabunny');
        const url = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
        // Built from text so that the test runner's transform leaves this page's import alone.
        // eslint-disable-next-line @typescript-eslint/no-implied-eval -- runs in the reader page only, which has no policy against it
        const load = new Function('url', 'return import(url)') as (url: string) => Promise<Mediabunny>;
        const mb = await load(url);
        const data = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        const input = new mb.Input({ source: new mb.BufferSource(data.buffer), formats: mb.ALL_FORMATS });
        const track = await input.getPrimaryVideoTrack();
        if (!track) throw new Error('the file has no video track');
        const timestamps: number[] = [];
        const frames: { index: number; width: number; height: number; base64: string }[] = [];
        let index = 0;
        for await (const sample of new mb.VideoSampleSink(track).samples()) {
          timestamps.push(sample.timestamp);
          if (indices.includes(index)) {
            const canvas = new OffscreenCanvas(sample.displayWidth, sample.displayHeight);
            const context = canvas.getContext('2d');
            if (!context) throw new Error('no 2D canvas');
            sample.draw(context, 0, 0);
            const rgba = context.getImageData(0, 0, canvas.width, canvas.height).data;
            let binary = '';
            for (let i = 0; i < rgba.length; i += 0x8000)
              binary += String.fromCharCode(...rgba.subarray(i, i + 0x8000));
            frames.push({ index, width: canvas.width, height: canvas.height, base64: btoa(binary) });
          }
          sample.close();
          index++;
        }
        return {
          codec: track.codec,
          width: track.displayWidth,
          height: track.displayHeight,
          duration: await input.computeDuration(),
          timestamps,
          frames,
        };
      },
      readFileSync(bundle, 'utf8'),
      Buffer.from(bytes).toString('base64'),
      wanted,
    );
    const frames = new Map<number, Image>(
      result.frames.map((f) => [
        f.index,
        { width: f.width, height: f.height, data: new Uint8Array(Buffer.from(f.base64, 'base64')) },
      ]),
    );
    return { ...result, frames };
  } finally {
    await page.close();
  }
}

// The Blob-parts file a muxer writes by position: random writes at the end, past it and back over
// earlier bytes give the same bytes as writing into one array, and a muxer's StreamTarget can
// drive it through its WritableStream.

import { describe, expect, it } from 'vitest';
import { BlobFile } from '../../../../src/features/video/blob-file';
import { seededRandom } from '../../../support/random';

async function bytes(blob: Blob): Promise<Uint8Array> {
  return new Uint8Array(await blob.arrayBuffer());
}

describe('BlobFile', () => {
  it('holds what positioned writes make of a plain byte array', async () => {
    for (const seed of [1, 2, 3, 4, 5, 6, 7, 8]) {
      const random = seededRandom(seed);
      const file = new BlobFile('video/webm');
      let reference = new Uint8Array(0);
      for (let write = 0; write < 200; write++) {
        const length = 1 + Math.floor(random() * 64);
        const where = random();
        // Mostly appends, some patches back into the file, a few gaps past its end.
        const position =
          where < 0.6 ? reference.length : where < 0.9 ? Math.floor(random() * reference.length) : reference.length + 5;
        const data = Uint8Array.from({ length }, () => Math.floor(random() * 256));
        file.write(position, data);
        if (position + length > reference.length) {
          const grown = new Uint8Array(position + length);
          grown.set(reference);
          reference = grown;
        }
        reference.set(data, position);
        expect(file.size, `seed ${seed}, write ${write}`).toBe(reference.length);
      }
      expect(await bytes(file.finish()), `seed ${seed}`).toEqual(reference);
    }
  });

  it('takes chunks through its writable stream and keeps the file type', async () => {
    const file = new BlobFile('video/mp4');
    const writer = file.writable.getWriter();
    await writer.write({ type: 'write', data: new Uint8Array([1, 2, 3, 4]), position: 0 });
    await writer.write({ type: 'write', data: new Uint8Array([9]), position: 1 });
    await writer.write({ type: 'write', data: new Uint8Array([7, 7]), position: 3 });
    await writer.close();
    const blob = file.finish();
    expect(blob.type).toBe('video/mp4');
    expect(await bytes(blob)).toEqual(new Uint8Array([1, 9, 3, 7, 7]));
  });

  it('refuses a position that is not a byte offset', () => {
    const file = new BlobFile('video/webm');
    expect(() => file.write(-1, new Uint8Array(1))).toThrow(RangeError);
    expect(() => file.write(0.5, new Uint8Array(1))).toThrow(RangeError);
  });
});

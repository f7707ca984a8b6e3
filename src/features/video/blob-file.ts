// A file written by positioned chunks (the WritableStream a mediabunny StreamTarget feeds) and kept
// as Blob parts: bytes written at the end become a new part, held by the browser's blob store (which
// moves large blobs to disk) rather than the script's heap; the few writes back into the file (sizes
// and indexes a muxer learns only at the end) are kept as patches and laid over the parts at finish().

import type { StreamTargetChunk } from 'mediabunny';

interface Patch {
  readonly position: number;
  readonly data: Uint8Array<ArrayBuffer>;
}

export class BlobFile {
  private readonly parts: Blob[] = [];
  private readonly patches: Patch[] = [];
  private length = 0;
  readonly writable: WritableStream<StreamTargetChunk>;

  constructor(private readonly type: string) {
    this.writable = new WritableStream<StreamTargetChunk>({ write: (chunk) => this.write(chunk.position, chunk.data) });
  }

  /** Bytes written so far. */
  get size(): number {
    return this.length;
  }

  /** Writes `data` at byte `position`: over earlier bytes, at the end, or past it (a gap of zeros). */
  write(position: number, data: Uint8Array<ArrayBuffer>): void {
    if (!Number.isInteger(position) || position < 0) throw new RangeError(`BlobFile.write at ${position}`);
    if (position > this.length) this.append(new Uint8Array(position - this.length));
    const overlap = Math.min(data.byteLength, this.length - position);
    if (overlap > 0) this.patches.push({ position, data: data.slice(0, overlap) });
    if (overlap < data.byteLength) this.append(data.subarray(Math.max(0, overlap)));
  }

  /** The whole file, every patch applied in the order written. */
  finish(): Blob {
    let file = new Blob(this.parts, { type: this.type });
    for (const { position, data } of this.patches) {
      file = new Blob([file.slice(0, position), data, file.slice(position + data.byteLength)], { type: this.type });
    }
    return file;
  }

  private append(data: Uint8Array<ArrayBuffer>): void {
    this.parts.push(new Blob([data]));
    this.length += data.byteLength;
  }
}

// GPU time of a frame from timestamp queries, from the start of its first pass to the end of its
// last. One query set and one readback buffer, made once; a frame whose readback is still in
// flight simply goes untimed.

/** Where a frame's passes write their timestamps: at the start of the first, the end of the last. */
export interface FrameTimestamps {
  readonly querySet: GPUQuerySet;
  readonly beginIndex: number;
  readonly endIndex: number;
}

/**
 * The timestamp writes of one pass of a timed frame: at its start if it is the frame's `first`
 * pass, at its end if it is the `last` (a frame of one pass is both, the default); none for a
 * pass in between or an untimed frame.
 */
export function passTimestamps(
  timestamps: FrameTimestamps | undefined,
  pass: { first?: boolean; last?: boolean } = { first: true, last: true },
): Pick<GPURenderPassDescriptor, 'timestampWrites'> {
  if (!timestamps || !(pass.first || pass.last)) return {};
  return {
    timestampWrites: {
      querySet: timestamps.querySet,
      ...(pass.first ? { beginningOfPassWriteIndex: timestamps.beginIndex } : {}),
      ...(pass.last ? { endOfPassWriteIndex: timestamps.endIndex } : {}),
    },
  };
}

export class FrameTimer {
  private readonly querySet: GPUQuerySet;
  private readonly resolveBuffer: GPUBuffer;
  private readonly readBuffer: GPUBuffer;
  private reading = false;
  private pending = false;

  constructor(device: GPUDevice) {
    this.querySet = device.createQuerySet({ label: 'FrameTimer.querySet', type: 'timestamp', count: 2 });
    this.resolveBuffer = device.createBuffer({
      label: 'FrameTimer.resolve',
      size: 16,
      usage: GPUBufferUsage.QUERY_RESOLVE | GPUBufferUsage.COPY_SRC,
    });
    this.readBuffer = device.createBuffer({
      label: 'FrameTimer.read',
      size: 16,
      usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
    });
  }

  /** Timestamps for the next frame, or undefined while the previous reading is in flight. */
  frameTimestamps(): FrameTimestamps | undefined {
    if (this.reading) return undefined;
    this.pending = true;
    return { querySet: this.querySet, beginIndex: 0, endIndex: 1 };
  }

  /** Call after the timed pass, in the same encoder. */
  resolve(encoder: GPUCommandEncoder): boolean {
    if (!this.pending) return false;
    this.pending = false;
    encoder.resolveQuerySet(this.querySet, 0, 2, this.resolveBuffer, 0);
    encoder.copyBufferToBuffer(this.resolveBuffer, 0, this.readBuffer, 0, 16);
    this.reading = true;
    return true;
  }

  /** After submit: the pass's GPU time in milliseconds, or null if the timestamps were unusable. */
  async read(): Promise<number | null> {
    try {
      await this.readBuffer.mapAsync(GPUMapMode.READ);
      const [begin = 0n, end = 0n] = new BigUint64Array(this.readBuffer.getMappedRange());
      this.readBuffer.unmap();
      return end > begin ? Number(end - begin) / 1e6 : null;
    } catch {
      return null;
    } finally {
      this.reading = false;
    }
  }
}

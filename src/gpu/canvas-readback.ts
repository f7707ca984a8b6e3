// Reads the canvas texture back as RGBA8 rows, top row first: the picture exactly as rendered,
// with no compositor in between. The staging buffer is kept and only remade when the size changes.

export interface Pixels {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

export class CanvasReadback {
  private buffer: GPUBuffer | null = null;
  private bytesPerRow = 0;
  private width = 0;
  private height = 0;

  constructor(private readonly device: GPUDevice) {}

  /** Encodes the copy of `texture` (a COPY_SRC canvas texture) into the staging buffer. */
  copy(encoder: GPUCommandEncoder, texture: GPUTexture): void {
    const bytesPerRow = Math.ceil((texture.width * 4) / 256) * 256;
    if (!this.buffer || this.width !== texture.width || this.height !== texture.height) {
      this.buffer?.destroy();
      this.buffer = this.device.createBuffer({
        label: 'CanvasReadback.staging',
        size: bytesPerRow * texture.height,
        usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
      });
      this.width = texture.width;
      this.height = texture.height;
      this.bytesPerRow = bytesPerRow;
    }
    encoder.copyTextureToBuffer({ texture }, { buffer: this.buffer, bytesPerRow }, [texture.width, texture.height]);
  }

  /** Frees the staging buffer. */
  destroy(): void {
    this.buffer?.destroy();
    this.buffer = null;
  }

  /** After submit: the copied pixels as RGBA, whatever the canvas format's channel order. */
  async read(format: GPUTextureFormat): Promise<Pixels> {
    const buffer = this.buffer;
    if (!buffer) throw new Error('CanvasReadback.read called before copy');
    await buffer.mapAsync(GPUMapMode.READ);
    const rows = new Uint8Array(buffer.getMappedRange());
    const data = new Uint8Array(this.width * this.height * 4);
    for (let y = 0; y < this.height; y++) {
      data.set(rows.subarray(y * this.bytesPerRow, y * this.bytesPerRow + this.width * 4), y * this.width * 4);
    }
    buffer.unmap();
    if (format.startsWith('bgra')) {
      for (let i = 0; i < data.length; i += 4) {
        const blue = data[i] ?? 0;
        data[i] = data[i + 2] ?? 0;
        data[i + 2] = blue;
      }
    }
    return { width: this.width, height: this.height, data };
  }
}

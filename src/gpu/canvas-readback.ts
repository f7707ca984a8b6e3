// Reads a picture back as RGBA8 rows, top row first: exactly as rendered, with no compositor in
// between. A picture may arrive in bands (large exports), each copied into its rows of one
// staging buffer; the buffer is kept and only remade when the size changes.

export interface Pixels {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/** Rows `rows` of a texture, from its row `sourceY`, land at row `targetY` of the picture. */
export interface BandCopy {
  readonly sourceY: number;
  readonly targetY: number;
  readonly rows: number;
}

export class CanvasReadback {
  private buffer: GPUBuffer | null = null;
  private bytesPerRow = 0;
  private width = 0;
  private height = 0;

  constructor(private readonly device: GPUDevice) {}

  /** Encodes the copy of `texture` (COPY_SRC), or of one band of it, into the staging buffer. */
  copy(encoder: GPUCommandEncoder, texture: GPUTexture, band?: BandCopy, pictureHeight = texture.height): void {
    const buffer = this.allocate(texture.width, pictureHeight);
    const { sourceY, targetY, rows } = band ?? { sourceY: 0, targetY: 0, rows: texture.height };
    encoder.copyTextureToBuffer(
      { texture, origin: [0, sourceY] },
      { buffer, bytesPerRow: this.bytesPerRow, offset: targetY * this.bytesPerRow },
      [texture.width, rows],
    );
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

  private allocate(width: number, height: number): GPUBuffer {
    if (this.buffer && this.width === width && this.height === height) return this.buffer;
    this.buffer?.destroy();
    this.bytesPerRow = Math.ceil((width * 4) / 256) * 256;
    this.buffer = this.device.createBuffer({
      label: 'CanvasReadback.staging',
      size: this.bytesPerRow * height,
      usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
    });
    this.width = width;
    this.height = height;
    return this.buffer;
  }
}

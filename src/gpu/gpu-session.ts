// A session on one GPU device: the device, the canvas context and every resource the app draws
// with, built once and rebuilt as a whole when the device is lost. A frame is one command encoder
// and one submit into the canvas texture; off-screen pictures (exports, video frames) render
// band by band into a texture of their own and are read back whole.

import { CanvasReadback, type Pixels } from './canvas-readback';
import { FrameTimer, type FrameTimestamps } from './frame-timer';
import { GpuUnavailableError, requestGpu, type GpuContext } from './gpu-context';
import { MipmapGenerator } from './mipmaps';
import { PATTERN_FORMAT, fallbackTexture, type TextureUploader } from './textures';
import type { PictureFormats } from './torus-pipelines';
import { TorusRenderer } from './torus-renderer';
import type { PixelRect } from '../scene/screen-bound';
import type { ShaderVariant } from '../scene/shader-variant';

export interface FrameResult {
  readonly milliseconds: number;
  /** The milliseconds are GPU time from timestamp queries (else wall time). */
  readonly gpu: boolean;
  readonly pixels: Pixels | null;
}

/** Encodes a frame's passes into `output` (the canvas texture). */
export type EncodeFrame = (
  encoder: GPUCommandEncoder,
  output: GPUTexture,
  timestamps: FrameTimestamps | undefined,
) => void;

/** Encodes the part `area` of an off-screen picture into `output`, a band-sized texture. */
export type EncodeBand = (encoder: GPUCommandEncoder, output: GPUTexture, area: PixelRect) => void;

/** What off-screen pictures of one width are rendered into and read back from; reusable. */
export interface OffscreenTarget {
  readonly band: GPUTexture;
  readonly readback: CanvasReadback;
  destroy(): void;
}

/** Rows per band of an off-screen picture: small enough to report progress, large enough to stay efficient. */
const BAND_ROWS = 256;
/**
 * Rows traced above and below each band and then dropped, so that the band's edge pixels see all
 * their neighbours; even, so that the 2×2 blocks of anti-aliasing fall as on a whole picture.
 */
const BAND_MARGIN = 2;

/** The sRGB view format of a canvas format (rgba8unorm → rgba8unorm-srgb). */
export function srgbFormat(format: GPUTextureFormat): GPUTextureFormat {
  return `${format}-srgb` as GPUTextureFormat;
}

export class GpuSession {
  /** Set when the app itself destroys the device: that loss is not recovered from. */
  private closing = false;

  private constructor(
    readonly context: GpuContext,
    readonly formats: PictureFormats,
    readonly renderer: TorusRenderer,
    private readonly canvasContext: GPUCanvasContext,
    private readonly timer: FrameTimer | null,
    private readonly readback: CanvasReadback,
    /** Shown when a pattern cannot be loaded. */
    readonly fallback: GPUTexture,
    private readonly mipmaps: MipmapGenerator,
  ) {}

  /** `onLost` hears of every loss of the device except the one `close()` causes. */
  static async create(
    canvas: HTMLCanvasElement,
    first: ShaderVariant,
    onLost: (info: GPUDeviceLostInfo) => void,
  ): Promise<GpuSession> {
    const context = await requestGpu();
    performance.mark('torus:gpu-device');
    const { device } = context;
    device.addEventListener('uncapturederror', (event) => console.error(`WebGPU error: ${event.error.message}`));
    let session: GpuSession | null = null;
    void device.lost.then((info) => {
      if (!session?.closing) onLost(info);
    });
    const formats = { plain: context.canvasFormat, srgb: srgbFormat(context.canvasFormat) };
    const canvasContext = canvas.getContext('webgpu');
    if (!canvasContext) throw new GpuUnavailableError('The canvas could not provide a WebGPU context.');
    // The shaded picture is written through the sRGB view, which encodes; debug views through the plain one.
    canvasContext.configure({
      device,
      format: formats.plain,
      viewFormats: [formats.srgb],
      alphaMode: 'opaque',
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    const [renderer, mipmaps] = await Promise.all([
      TorusRenderer.create(device, formats, first),
      MipmapGenerator.create(device, PATTERN_FORMAT),
    ]);
    const timer = context.timestamps ? new FrameTimer(device) : null;
    session = new GpuSession(
      context,
      formats,
      renderer,
      canvasContext,
      timer,
      new CanvasReadback(device),
      fallbackTexture(device),
      mipmaps,
    );
    return session;
  }

  /** Test hook: loses the device as a GPU reset would; resolves once the loss was reported. */
  async loseForTest(): Promise<void> {
    this.device.destroy();
    await this.device.lost;
  }

  /** The app's own teardown: the device goes, and no recovery follows. */
  close(): void {
    this.closing = true;
    this.device.destroy();
  }

  /** What pattern textures are uploaded with. */
  get uploader(): TextureUploader {
    return { device: this.device, mipmaps: this.mipmaps };
  }

  get device(): GPUDevice {
    return this.context.device;
  }

  /** Largest texture side this device takes. */
  get maxTextureSize(): number {
    return this.device.limits.maxTextureDimension2D;
  }

  /** Encodes one frame into the canvas texture, submits it and waits for the GPU. */
  async submit(encode: EncodeFrame, options: { readPixels: boolean; timed: boolean }): Promise<FrameResult> {
    const { device } = this;
    const output = this.canvasContext.getCurrentTexture();
    const encoder = device.createCommandEncoder({ label: 'GpuSession.frame' });
    const timestamps = options.timed ? this.timer?.frameTimestamps() : undefined;
    encode(encoder, output, timestamps);
    const timed = timestamps ? (this.timer?.resolve(encoder) ?? false) : false;
    if (options.readPixels) this.readback.copy(encoder, output);
    const submittedAt = performance.now();
    device.queue.submit([encoder.finish()]);
    const pixels = options.readPixels ? this.readback.read(this.context.canvasFormat) : null;
    await device.queue.onSubmittedWorkDone();
    const wall = performance.now() - submittedAt;
    const gpuMs = timed && this.timer ? await this.timer.read() : null;
    return { milliseconds: gpuMs ?? wall, gpu: gpuMs !== null, pixels: pixels ? await pixels : null };
  }

  /** A band texture and readback for off-screen pictures `width` wide (as tall as a band). */
  createOffscreenTarget(width: number): OffscreenTarget {
    const band = this.device.createTexture({
      label: 'GpuSession.offscreenBand',
      size: [width, BAND_ROWS + 2 * BAND_MARGIN],
      format: this.formats.plain,
      viewFormats: [this.formats.srgb],
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    const readback = new CanvasReadback(this.device);
    return {
      band,
      readback,
      destroy: () => {
        band.destroy();
        readback.destroy();
      },
    };
  }

  /**
   * Renders a width×height picture band by band, one submit each (`encodeBand` draws a band with
   * its margins), and reads it back whole. The target is `kept` (for a series of pictures of one
   * size) or made for this picture alone.
   */
  async renderOffscreen(
    width: number,
    height: number,
    encodeBand: EncodeBand,
    onProgress: (fraction: number) => void,
    kept?: OffscreenTarget,
  ): Promise<Pixels> {
    const offscreen = kept ?? this.createOffscreenTarget(width);
    const { band, readback } = offscreen;
    try {
      for (let top = 0; top < height; top += BAND_ROWS) {
        const rows = Math.min(BAND_ROWS, height - top);
        const first = Math.max(0, top - BAND_MARGIN);
        const area = { x: 0, y: first, width, height: Math.min(height, top + rows + BAND_MARGIN) - first };
        const encoder = this.device.createCommandEncoder({ label: 'GpuSession.offscreenBand' });
        encodeBand(encoder, band, area);
        readback.copy(encoder, band, { sourceY: top - first, targetY: top, rows }, height);
        this.device.queue.submit([encoder.finish()]);
        await this.device.queue.onSubmittedWorkDone();
        onProgress(Math.min(1, (top + rows) / height));
      }
      return await readback.read(this.context.canvasFormat);
    } finally {
      if (!kept) offscreen.destroy();
    }
  }
}

// The GPU side of the app: device, canvas context and every GPU resource, built once. A frame is
// one command encoder and one submit into the canvas texture; exports render into a texture of
// their own, tile by tile. Rebuilt as a whole when the device is lost.

import { CanvasReadback, type Pixels } from '../gpu/canvas-readback';
import { FloorRenderer } from '../gpu/floor-renderer';
import { FrameTimer } from '../gpu/frame-timer';
import { GpuUnavailableError, requestGpu, type GpuContext } from '../gpu/gpu-context';
import { ShaderCompileError, assembleShader, compileShader, type ShaderPart } from '../gpu/shader-source';
import { SolverBench, type SolverBenchResult } from '../gpu/solver-bench';
import { MipmapGenerator } from '../gpu/mipmaps';
import { PATTERN_FORMAT, fallbackTexture, type TextureUploader } from '../gpu/textures';
import type { AntialiasTargets } from '../gpu/edge-pass';
import { TorusRenderer } from '../gpu/torus-renderer';
import type { FrameValues } from '../scene/frame-uniforms';
import type { PixelRect } from '../scene/screen-bound';
import type { ShaderVariant } from '../scene/shader-variant';
import type { Solver } from '../scene/state';

export interface FrameResult {
  readonly milliseconds: number;
  /** The milliseconds are GPU time from timestamp queries (else wall time). */
  readonly gpu: boolean;
  readonly pixels: Pixels | null;
}

export type EncodePass = (
  encoder: GPUCommandEncoder,
  target: GPUTextureView,
  timestamps: GPURenderPassTimestampWrites | undefined,
  targets: AntialiasTargets,
) => void;

/** What an off-screen picture is rendered into and read back from; one per size, reusable. */
export interface OffscreenTarget {
  readonly texture: GPUTexture;
  readonly view: GPUTextureView;
  readonly readback: CanvasReadback;
  readonly targets: AntialiasTargets;
  destroy(): void;
}

/** Canvas sizes whose anti-aliasing targets are kept. */
const KEPT_TARGET_SIZES = 4;

/** Rows per export tile: small enough to report progress, large enough to stay efficient. */
const EXPORT_TILE_ROWS = 256;

export class GpuScene {
  private floor: Promise<FloorRenderer> | null = null;
  private solverBench: Promise<SolverBench> | null = null;
  /**
   * Distance targets and edge lists for the last few canvas sizes, so that switching between
   * sizes reuses them; older ones are destroyed.
   */
  private readonly canvasTargets = new Map<string, AntialiasTargets>();
  /** Set when the app itself destroys the device: that loss is not recovered from. */
  private closing = false;

  private constructor(
    readonly context: GpuContext,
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
  ): Promise<GpuScene> {
    const context = await requestGpu();
    const { device } = context;
    device.addEventListener('uncapturederror', (event) => console.error(`WebGPU error: ${event.error.message}`));
    let scene: GpuScene | null = null;
    void device.lost.then((info) => {
      if (!scene?.closing) onLost(info);
    });
    const renderer = await TorusRenderer.create(device, context.canvasFormat, first);
    const canvasContext = canvas.getContext('webgpu');
    if (!canvasContext) throw new GpuUnavailableError('The canvas could not provide a WebGPU context.');
    canvasContext.configure({
      device,
      format: context.canvasFormat,
      alphaMode: 'opaque',
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    const timer = context.timestamps ? new FrameTimer(device) : null;
    const mipmaps = await MipmapGenerator.create(device, PATTERN_FORMAT);
    scene = new GpuScene(
      context,
      renderer,
      canvasContext,
      timer,
      new CanvasReadback(device),
      fallbackTexture(device),
      mipmaps,
    );
    return scene;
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

  /** Encodes one pass into the canvas texture, submits it and waits for the GPU. */
  async submit(encodePass: EncodePass, options: { readPixels: boolean; timed: boolean }): Promise<FrameResult> {
    const { device } = this;
    const target = this.canvasContext.getCurrentTexture();
    const encoder = device.createCommandEncoder({ label: 'GpuScene.frame' });
    const timestamps = options.timed ? this.timer?.passTimestamps() : undefined;
    encodePass(encoder, target.createView(), timestamps, this.targetsFor(target.width, target.height));
    const timed = timestamps ? (this.timer?.resolve(encoder) ?? false) : false;
    if (options.readPixels) this.readback.copy(encoder, target);
    const submittedAt = performance.now();
    device.queue.submit([encoder.finish()]);
    const pixels = options.readPixels ? this.readback.read(this.context.canvasFormat) : null;
    await device.queue.onSubmittedWorkDone();
    const wall = performance.now() - submittedAt;
    const gpuMs = timed && this.timer ? await this.timer.read() : null;
    return { milliseconds: gpuMs ?? wall, gpu: gpuMs !== null, pixels: pixels ? await pixels : null };
  }

  private targetsFor(width: number, height: number): AntialiasTargets {
    const key = `${width}x${height}`;
    let targets = this.canvasTargets.get(key);
    if (targets) {
      this.canvasTargets.delete(key);
    } else {
      targets = this.renderer.createTargets(width, height);
      while (this.canvasTargets.size >= KEPT_TARGET_SIZES) {
        const [oldest, old] = this.canvasTargets.entries().next().value as [string, AntialiasTargets];
        old.destroy();
        this.canvasTargets.delete(oldest);
      }
    }
    this.canvasTargets.set(key, targets);
    return targets;
  }

  /** The benchmark floor: a constant-colour full-screen pass; its milliseconds. */
  async floorFrame(): Promise<number> {
    this.floor ??= FloorRenderer.create(this.device, this.context.canvasFormat);
    const floor = await this.floor;
    return (
      await this.submit((encoder, target, timestamps) => floor.encode(encoder, target, timestamps), {
        readPixels: false,
        timed: true,
      })
    ).milliseconds;
  }

  /** Intersections alone, in a compute pass, for every pixel ray of `values`. */
  async benchSolver(values: FrameValues, solver: Solver, factoredField: boolean): Promise<SolverBenchResult> {
    this.solverBench ??= SolverBench.create(this.device, this.context.timestamps);
    return (await this.solverBench).run(values, solver, factoredField);
  }

  /** Compiles WGSL parts on this device; the errors as `file:line:column: ...`, none if it compiles. */
  async shaderErrors(parts: readonly ShaderPart[]): Promise<readonly string[]> {
    try {
      await compileShader(this.device, 'GpuScene.shaderCheck', assembleShader(parts));
      return [];
    } catch (error) {
      if (error instanceof ShaderCompileError) return error.messages;
      throw error;
    }
  }

  /** A texture, readback and anti-aliasing targets for off-screen pictures of width×height. */
  createOffscreenTarget(width: number, height: number): OffscreenTarget {
    const texture = this.device.createTexture({
      label: 'GpuScene.export',
      size: [width, height],
      format: this.context.canvasFormat,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    const readback = new CanvasReadback(this.device);
    const targets = this.renderer.createTargets(width, height);
    return {
      texture,
      view: texture.createView(),
      readback,
      targets,
      destroy: () => {
        texture.destroy();
        readback.destroy();
        targets.destroy();
      },
    };
  }

  /**
   * Renders a width×height picture into a texture, one band of rows per submit (`encodeTile` draws
   * the band, clearing the texture on the first), and reads it back. The texture is `kept` (its
   * size) or made for this picture alone.
   */
  async renderOffscreen(
    width: number,
    height: number,
    encodeTile: (
      encoder: GPUCommandEncoder,
      target: GPUTextureView,
      band: PixelRect,
      first: boolean,
      targets: AntialiasTargets,
    ) => void,
    onProgress: (fraction: number) => void,
    kept?: OffscreenTarget,
  ): Promise<Pixels> {
    const offscreen = kept ?? this.createOffscreenTarget(width, height);
    const { texture, view, readback, targets } = offscreen;
    try {
      for (let y = 0; y < height; y += EXPORT_TILE_ROWS) {
        const encoder = this.device.createCommandEncoder({ label: 'GpuScene.exportTile' });
        // Each band reaches a row into its neighbours, so its edge pixels see every neighbour.
        const top = Math.max(0, y - 1);
        const band = { x: 0, y: top, width, height: Math.min(height, y + EXPORT_TILE_ROWS + 1) - top };
        encodeTile(encoder, view, band, y === 0, targets);
        if (y + EXPORT_TILE_ROWS >= height) readback.copy(encoder, texture);
        this.device.queue.submit([encoder.finish()]);
        await this.device.queue.onSubmittedWorkDone();
        onProgress(Math.min(1, (y + EXPORT_TILE_ROWS) / height));
      }
      return await readback.read(this.context.canvasFormat);
    } finally {
      if (!kept) offscreen.destroy();
    }
  }
}

// The running app: owns the scene state, the GPU resources and the render-on-demand loop, and
// implements what window.torusApp offers (set, frame, pixels, state). Knows nothing of the DOM
// controls; they talk to it through `set` and `subscribe`.

import { CanvasReadback, type Pixels } from '../gpu/canvas-readback';
import { FloorRenderer } from '../gpu/floor-renderer';
import { FrameTimer } from '../gpu/frame-timer';
import { SolverBench, type SolverBenchResult } from '../gpu/solver-bench';
import { GpuUnavailableError, requestGpu, type GpuContext } from '../gpu/gpu-context';
import { fallbackTexture } from '../gpu/textures';
import { ShaderCompileError, assembleShader, compileShader, type ShaderPart } from '../gpu/shader-source';
import { TorusRenderer } from '../gpu/torus-renderer';
import { framePlan, frameValues, resolveEye } from '../scene/frame-values';
import { shaderVariant, variantKey } from '../scene/shader-variant';
import { applyParams, formatState, type ParamInput } from '../scene/params';
import { MAX_CANVAS_SIZE, poseAt, type SceneState, type Solver } from '../scene/state';
import { AnimationClock } from './animation-clock';
import { CanvasSizer } from './canvas-sizer';
import { PatternLibrary } from './pattern-library';

interface Gpu {
  readonly context: GpuContext;
  readonly renderer: TorusRenderer;
  readonly canvasContext: GPUCanvasContext;
  readonly timer: FrameTimer | null;
  readonly readback: CanvasReadback;
  readonly fallback: GPUTexture;
}

interface FrameResult {
  readonly milliseconds: number;
  /** The milliseconds are GPU time from timestamp queries (else wall time). */
  readonly gpu: boolean;
  readonly pixels: Pixels | null;
}

/** Angles folded into (-180, 180] so that a long session keeps short, exact URL values. */
const wrapDegrees = (a: number): number => a - 360 * Math.ceil((a - 180) / 360);

export class TorusApp {
  private gpu: Gpu | null = null;
  private texture: GPUTexture | null = null;
  private textureRequest = 0;
  private sizer: CanvasSizer | null = null;
  private readonly clock = new AnimationClock();
  private readonly listeners = new Set<(state: SceneState) => void>();
  /** Told of every frame the animation loop draws: milliseconds, and whether they are GPU time. */
  onFrame: ((milliseconds: number, gpu: boolean) => void) | null = null;
  private serial: Promise<unknown> = Promise.resolve();
  private scheduled = false;
  private submittedFrames = 0;
  private floor: Promise<FloorRenderer> | null = null;
  private solverBench: Promise<SolverBench> | null = null;
  readonly patterns = new PatternLibrary();

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly notify: (message: string) => void,
    private state: SceneState,
  ) {}

  /** Acquires the GPU, builds every resource and draws the first frame. */
  async start(): Promise<void> {
    const context = await requestGpu();
    const { device } = context;
    const renderer = await TorusRenderer.create(device, context.canvasFormat, shaderVariant(this.state));
    const canvasContext = this.canvas.getContext('webgpu');
    if (!canvasContext) throw new GpuUnavailableError('The canvas could not provide a WebGPU context.');
    canvasContext.configure({
      device,
      format: context.canvasFormat,
      alphaMode: 'opaque',
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    device.addEventListener('uncapturederror', (event) => console.error(`WebGPU error: ${event.error.message}`));
    this.gpu = {
      context,
      renderer,
      canvasContext,
      timer: context.timestamps ? new FrameTimer(device) : null,
      readback: new CanvasReadback(device),
      fallback: fallbackTexture(device),
    };
    this.state = this.validate(this.state, this.state);
    const maxSide = Math.min(MAX_CANVAS_SIZE, device.limits.maxTextureDimension2D);
    const sized = new Promise<void>((resolve) => {
      this.sizer = new CanvasSizer(this.canvas, maxSide, () => {
        resolve();
        this.requestRender();
      });
    });
    this.sizer?.apply(this.state.size);
    await Promise.race([sized, new Promise((resolve) => setTimeout(resolve, 500))]);
    await renderer.preparePipeline(shaderVariant(this.state));
    await this.showPattern(this.state.pattern);
    if (this.state.animate) this.clock.start();
    await this.frame();
    if (this.state.animate) this.requestRender();
  }

  getState(): SceneState {
    return this.state;
  }

  subscribe(listener: (state: SceneState) => void): void {
    this.listeners.add(listener);
  }

  /** Frames submitted to the GPU so far (render on demand keeps this still when idle). */
  get frameCount(): number {
    return this.submittedFrames;
  }

  /** Compiles WGSL parts on this device; the errors as `file:line:column: ...`, none if it compiles. */
  async shaderErrors(parts: readonly ShaderPart[]): Promise<readonly string[]> {
    if (!this.gpu) throw new Error('The GPU is not ready.');
    try {
      await compileShader(this.gpu.context.device, 'TorusApp.shaderCheck', assembleShader(parts));
      return [];
    } catch (error) {
      if (error instanceof ShaderCompileError) return error.messages;
      throw error;
    }
  }

  /** The state with the pose at this moment folded in and the camera made explicit. */
  describe(): Record<string, string> {
    const folded = this.foldPose(this.state);
    return formatState({ ...folded, eye: resolveEye(folded, this.aspect()) });
  }

  /** Applies URL-style parameters as if the user had changed them; resolves once in effect. */
  async set(params: ParamInput): Promise<void> {
    const entries = Object.entries(params ?? {});
    const previous = this.state;
    let result = applyParams(previous, entries);
    if (!result.state.animate && this.clock.running) {
      // Pausing keeps the pose of this moment: fold it in, then apply the parameters on top.
      result = applyParams(this.foldPose(previous), entries);
      this.clock.stop();
    }
    for (const warning of result.warnings) console.warn(warning);
    const next = this.validate(result.state, previous);
    if (next.animate) this.clock.start();
    this.state = next;
    for (const listener of this.listeners) listener(next);
    const waits: Promise<unknown>[] = [];
    if (this.gpu) {
      if (variantKey(shaderVariant(next)) !== variantKey(shaderVariant(previous))) {
        waits.push(this.gpu.renderer.preparePipeline(shaderVariant(next)));
      }
      if (next.pattern !== previous.pattern) waits.push(this.showPattern(next.pattern));
      if (next.size?.width !== previous.size?.width || next.size?.height !== previous.size?.height) {
        this.sizer?.apply(next.size);
      }
    }
    await Promise.all(waits);
    this.requestRender();
  }

  /** Draws one frame now; resolves with its GPU milliseconds (wall time without timestamps). */
  frame(): Promise<number> {
    return this.enqueue(async () => {
      await this.gpu?.renderer.preparePipeline(shaderVariant(this.state));
      return (await this.render(false)).milliseconds;
    });
  }

  /** Draws one frame and reads the canvas texture back. */
  pixels(): Promise<Pixels> {
    return this.enqueue(async () => {
      await this.gpu?.renderer.preparePipeline(shaderVariant(this.state));
      const { pixels } = await this.render(true);
      if (!pixels) throw new Error('no pixels were read');
      return pixels;
    });
  }

  /** Draws the benchmark floor (a constant-colour full-screen pass) now; its GPU milliseconds. */
  floorFrame(): Promise<number> {
    return this.enqueue(async () => {
      const gpu = this.gpu;
      if (!gpu) throw new Error('The renderer is not ready.');
      this.floor ??= FloorRenderer.create(gpu.context.device, gpu.context.canvasFormat);
      const floor = await this.floor;
      return (await this.submit((encoder, target, timestamps) => floor.encode(encoder, target.createView(), timestamps), false, true)).milliseconds;
    });
  }

  /** Intersects every pixel ray of the current camera at width×height with `solver`, alone. */
  benchSolver(width: number, height: number, solver: Solver): Promise<SolverBenchResult> {
    return this.enqueue(async () => {
      const gpu = this.gpu;
      if (!gpu) throw new Error('The renderer is not ready.');
      this.solverBench ??= SolverBench.create(gpu.context.device, gpu.context.timestamps);
      const values = frameValues(this.state, this.clock.seconds(), width, height);
      return (await this.solverBench).run(values, solver, shaderVariant(this.state).factoredField);
    });
  }

  private enqueue<T>(task: () => Promise<T>): Promise<T> {
    const run = this.serial.then(task, task);
    this.serial = run.catch(() => undefined);
    return run;
  }

  /** Values the app cannot use are replaced by what it had, with a console warning. */
  private validate(state: SceneState, base: SceneState): SceneState {
    let next = state;
    if (!this.patterns.has(next.pattern)) {
      console.warn(`Unknown pattern ${JSON.stringify(next.pattern)}; keeping ${base.pattern}.`);
      next = { ...next, pattern: this.patterns.has(base.pattern) ? base.pattern : 'checkered' };
    }
    const limit = this.gpu?.context.device.limits.maxTextureDimension2D ?? MAX_CANVAS_SIZE;
    if (next.size && Math.max(next.size.width, next.size.height) > limit) {
      console.warn(`Canvas size ${next.size.width}x${next.size.height} exceeds this device's limit of ${limit}.`);
      next = { ...next, size: base.size && Math.max(base.size.width, base.size.height) <= limit ? base.size : null };
    }
    return next;
  }

  private foldPose(state: SceneState): SceneState {
    const seconds = this.clock.seconds();
    if (seconds === 0) return state;
    const pose = poseAt(state, seconds);
    return { ...state, tilt: wrapDegrees(pose.tilt), spin: wrapDegrees(pose.spin), light: [wrapDegrees(pose.light[0]), pose.light[1]] };
  }

  private aspect(): number {
    return this.canvas.width / Math.max(1, this.canvas.height);
  }

  private async showPattern(name: string): Promise<void> {
    const gpu = this.gpu;
    if (!gpu) return;
    const request = ++this.textureRequest;
    let texture = gpu.fallback;
    try {
      const image = await this.patterns.texture(gpu.context.device, name);
      if (image.downscaledFrom) {
        const { width, height } = image.downscaledFrom;
        this.notify(`The image was ${width}×${height}, larger than this GPU allows; it was scaled down to fit.`);
      }
      texture = image.texture;
    } catch (error) {
      this.notify(`The ${name} pattern could not be loaded (${(error as Error).message}); showing a placeholder.`);
    }
    if (request !== this.textureRequest) return;
    gpu.renderer.prepareTexture(texture);
    this.texture = texture;
  }

  private requestRender(): void {
    if (this.scheduled || !this.gpu || !this.texture) return;
    this.scheduled = true;
    requestAnimationFrame(() => {
      this.scheduled = false;
      // A frame whose pipeline is still being built is skipped; set() asks again once it is ready.
      if (this.gpu?.renderer.isReady(shaderVariant(this.state))) {
        this.render(false, false)
          .then((frame) => this.onFrame?.(frame.milliseconds, frame.gpu))
          .catch((error: unknown) => console.error(error));
      }
      if (this.state.animate) this.requestRender();
    });
  }

  /** `timedAlways`: a frame asked for through the API, whose time is its result. */
  private render(readPixels: boolean, timedAlways = true): Promise<FrameResult> {
    const texture = this.texture;
    if (!this.gpu || !texture) return Promise.reject(new Error('The renderer is not ready.'));
    const plan = framePlan(this.state, this.clock.seconds(), this.canvas.width, this.canvas.height);
    const { renderer } = this.gpu;
    return this.submit(
      (encoder, target, timestamps) => renderer.encode(encoder, target.createView(), plan, texture, timestamps),
      readPixels,
      timedAlways,
    );
  }

  /** Encodes one pass into the canvas texture, submits it and waits for the GPU. */
  private async submit(
    encodePass: (encoder: GPUCommandEncoder, target: GPUTexture, timestamps: GPURenderPassTimestampWrites | undefined) => void,
    readPixels: boolean,
    timedAlways: boolean,
  ): Promise<FrameResult> {
    const gpu = this.gpu;
    if (!gpu) throw new Error('The renderer is not ready.');
    const { device } = gpu.context;
    const target = gpu.canvasContext.getCurrentTexture();
    const encoder = device.createCommandEncoder({ label: 'TorusApp.frame' });
    // Frames of the animation loop are timed only for the frame-time display.
    const timestamps = timedAlways || this.state.stats ? gpu.timer?.passTimestamps() : undefined;
    encodePass(encoder, target, timestamps);
    const timed = timestamps ? (gpu.timer?.resolve(encoder) ?? false) : false;
    if (readPixels) gpu.readback.copy(encoder, target);
    const submittedAt = performance.now();
    device.queue.submit([encoder.finish()]);
    this.submittedFrames += 1;
    const pixels = readPixels ? gpu.readback.read(gpu.context.canvasFormat) : null;
    await device.queue.onSubmittedWorkDone();
    const wall = performance.now() - submittedAt;
    const gpuMs = timed && gpu.timer ? await gpu.timer.read() : null;
    return { milliseconds: gpuMs ?? wall, gpu: gpuMs !== null, pixels: pixels ? await pixels : null };
  }
}

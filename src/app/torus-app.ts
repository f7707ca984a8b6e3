// The running app: owns the scene state, the render-on-demand loop and the GPU scene, and
// implements what window.torusApp and the controls offer. Knows nothing of the DOM controls; they
// talk to it through `set`, the camera and image methods, and hear of it through `on` (app-events.ts).
// Kept whole here: a state change and the GPU work that follows it, every task in turn with the
// frames. Apart: one canvas frame (canvas-frame.ts), off-screen pictures (offscreen-pictures.ts),
// the pattern on show (shown-pattern.ts) and device-loss retries (device-recovery.ts).

import type { Pixels } from '../gpu/canvas-readback';
import { GpuSession, type OffscreenTarget } from '../gpu/gpu-session';
import type { Vec3 } from '../math/vec3';
import { resolveEye } from '../scene/frame-values';
import { applyParams, type ParamInput, type ParamWarning } from '../scene/params';
import { shaderVariant, variantKey, withoutAntialiasing } from '../scene/shader-variant';
import { DEFAULT_STATE, MAX_CANVAS_SIZE, foldPose, type SceneState } from '../scene/state';
import { AnimationClock } from './animation-clock';
import { EventHub, type AppEventKind, type AppEventOf, type AppEvents, type Unsubscribe } from './app-events';
import { CanvasSizer } from './canvas-sizer';
import { drawCanvasFrame, type RenderedFrame } from './canvas-frame';
import { DeviceRecovery } from './device-recovery';
import { FrameLoop } from './frame-loop';
import { checkPictureSize, renderPicture, type ImageSeries } from './offscreen-pictures';
import { FULL_QUALITY, QualityController, type LoopQuality } from './quality-controller';
import { PatternLibrary } from './pattern-library';
import type { RayInspection } from './ray-inspection';
import { ShownPattern } from './shown-pattern';
import { usableState } from './usable-state';

/** The speeds of the animated pose. */
function speedsChanged(a: SceneState, b: SceneState): boolean {
  return a.spinSpeed !== b.spinSpeed || a.tiltSpeed !== b.tiltSpeed || a.lightSpeed !== b.lightSpeed;
}

export class TorusApp implements AppEvents {
  private gpu: GpuSession | null = null;
  private sizer: CanvasSizer | null = null;
  private readonly clock = new AnimationClock();
  private readonly events = new EventHub();
  private submittedFrames = 0;
  private lastLoopQuality: LoopQuality = FULL_QUALITY;
  private readonly loop = new FrameLoop(
    {
      // A frame whose pipeline is still being built is skipped; commit() asks again once it is ready.
      canDraw: () =>
        this.gpu !== null && this.shown.texture !== null && this.gpu.renderer.isReady(shaderVariant(this.state)),
      animating: () => this.state.animate && this.gpu !== null,
      // Debug views are always drawn at full quality.
      reducible: () => this.state.view === 'shaded',
      drawLoopFrame: async (quality) => {
        const frame = await this.render({ readPixels: false, asked: false, quality });
        this.lastLoopQuality = frame.quality;
        const { milliseconds, gpu } = frame;
        this.events.emit({ kind: 'frame', milliseconds, gpu, scale: frame.quality.scale });
        return frame.full;
      },
    },
    new QualityController(window.devicePixelRatio || 1),
  );
  private readonly recovery = new DeviceRecovery(
    () => this.restore(),
    (message) => this.events.emit({ kind: 'fatal', message }),
  );
  readonly patterns = new PatternLibrary();
  private readonly shown = new ShownPattern(this.patterns, (message) =>
    this.events.emit({ kind: 'notice', message, about: 'pattern' }),
  );

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private state: SceneState,
  ) {}

  on<K extends AppEventKind>(kind: K, listener: (event: AppEventOf<K>) => void): Unsubscribe {
    return this.events.on(kind, listener);
  }

  /** Acquires the GPU, builds every resource and draws the first frame. */
  async start(): Promise<void> {
    this.gpu = await this.createScene();
    performance.mark('torus:gpu-session');
    const asked = this.state;
    this.state = this.validate(asked, asked);
    // The listeners (the menus) saw the asked-for state; tell them what replaced it.
    if (this.state !== asked) this.announce(this.state);
    const sized = new Promise<void>((resolve) => {
      this.sizer = new CanvasSizer(this.canvas, this.maxCanvasSide(), () => {
        resolve();
        this.prepareCanvasTargets();
        this.requestRender();
      });
    });
    this.sizer?.apply(this.state.size);
    await Promise.race([sized, new Promise((resolve) => setTimeout(resolve, 500))]);
    performance.mark('torus:canvas-sized');
    await this.showPattern(this.state.pattern);
    performance.mark('torus:pattern');
    if (this.state.animate) this.clock.start();
    // The session was made with this state's pipelines; frame() waits for any the sizing changed.
    await this.frame();
    performance.mark('torus:first-frame');
    if (this.state.animate) this.requestRender();
    this.prepareLoopPipelines();
  }

  /** What the loop draws while the picture moves, built off the first frame's path. */
  private prepareLoopPipelines(): void {
    void this.gpu?.renderer.preparePipeline(withoutAntialiasing(shaderVariant(this.state))).catch(() => undefined);
  }

  private createScene(): Promise<GpuSession> {
    return GpuSession.create(this.canvas, shaderVariant(this.state), (info) => this.deviceLost(info));
  }

  /** The lost device's resources are gone; calls wait until restore() has rebuilt them. */
  private deviceLost(info: GPUDeviceLostInfo): void {
    this.gpu = null;
    this.shown.texture = null;
    this.recovery.lost(info);
  }

  /** A new adapter and device, every resource rebuilt: the same state and picture as before the loss. */
  private async restore(): Promise<void> {
    this.patterns.forgetTextures();
    const gpu = await this.createScene();
    await gpu.renderer.preparePipeline(shaderVariant(this.state));
    this.gpu = gpu;
    await this.showPattern(this.state.pattern);
    this.prepareCanvasTargets();
    this.events.emit({ kind: 'notice', message: 'The GPU was reset; the picture has been restored.' });
    this.requestRender();
    this.prepareLoopPipelines();
  }

  /** Test hook: loses the GPU device as a reset would; resolves once the app has recovered. */
  async simulateDeviceLoss(): Promise<void> {
    await this.ready().loseForTest();
    await this.recovery.pending;
  }

  getState(): SceneState {
    return this.state;
  }

  /** The quality the animation loop drew its last frame at. */
  get loopQuality(): LoopQuality {
    return this.lastLoopQuality;
  }

  /** Frames submitted to the GPU so far (render on demand keeps this still when idle). */
  get frameCount(): number {
    return this.submittedFrames;
  }

  /** No frame scheduled, no GPU task queued, no device rebuild (a change still loading may yet ask). */
  get idle(): boolean {
    return this.loop.idle && this.recovery.pending === null;
  }

  /** Largest picture side the device can render (for exports). */
  get maxImageSize(): number {
    return this.gpu?.maxTextureSize ?? MAX_CANVAS_SIZE;
  }

  /** The camera position in use: the state's, or the fitted view for this canvas. */
  currentEye(): Vec3 {
    return resolveEye(this.state, this.aspect());
  }

  /**
   * This moment's picture as a state that stands still: the pose of this moment folded in. A fitted
   * camera stays fitted (a link refits it on another screen) unless `explicitEye` fixes it as shown.
   */
  stillState(options: { explicitEye?: boolean } = {}): SceneState {
    const folded = this.foldPose(this.state);
    return options.explicitEye ? { ...folded, eye: resolveEye(folded, this.aspect()) } : folded;
  }

  /** Applies URL-style parameters as if the user had changed them; resolves once in effect. */
  async set(params: ParamInput): Promise<void> {
    const entries = Object.entries(params ?? {});
    const previous = this.state;
    let result = applyParams(previous, entries);
    if (this.clock.running && (!result.state.animate || speedsChanged(previous, result.state))) {
      // Pausing, or a new speed, keeps the pose of this moment: fold it in, then apply the
      // parameters on top (the clock restarts from it), so that nothing jumps.
      result = applyParams(this.foldPose(previous), entries);
      this.clock.stop();
    }
    for (const warning of result.warnings) this.warn(warning);
    await this.commit(this.validate(result.state, previous));
  }

  /** Back to the default camera: the fitted view from the default direction. */
  resetView(): Promise<void> {
    return this.commit({ ...this.state, eye: DEFAULT_STATE.eye, target: DEFAULT_STATE.target, fov: DEFAULT_STATE.fov });
  }

  /**
   * Decodes a user's image; if it can be used it joins the patterns and is shown. Rejects with a
   * readable message (and the current texture stays) when it cannot be used at all.
   */
  async addImage(image: Blob, fileName: string): Promise<string> {
    await this.recovery.pending;
    const { pattern } = await this.patterns.addImage(this.ready().uploader, image, fileName);
    // The menu lists the new pattern before the state moves to it.
    this.announce(this.state);
    await this.set({ pattern: pattern.name });
    return pattern.name;
  }

  /** Draws one frame now; resolves with its GPU milliseconds (wall time without timestamps). */
  frame(): Promise<number> {
    return this.enqueue(
      async () => (await this.render({ readPixels: false, asked: true, quality: FULL_QUALITY })).milliseconds,
    );
  }

  /** Draws one frame and reads the canvas texture back. */
  pixels(): Promise<Pixels> {
    return this.enqueue(async () => {
      const { pixels } = await this.render({ readPixels: true, asked: true, quality: FULL_QUALITY });
      if (!pixels) throw new Error('no pixels were read');
      return pixels;
    });
  }

  /** This moment's picture at width×height (camera as on screen), rendered off screen. */
  renderImage(
    width: number,
    height: number,
    onProgress: (fraction: number) => void = () => undefined,
  ): Promise<Pixels> {
    return this.enqueue(async () => {
      const gpu = this.ready();
      const state = { ...this.state, eye: this.currentEye(), size: null };
      const scene = { state, texture: this.shown.texture ?? gpu.fallback, seconds: this.clock.seconds() };
      return renderPicture(gpu, scene, { width, height }, { onProgress });
    });
  }

  /**
   * Pictures at width×height of this moment's settings (camera as on screen; later changes are not
   * followed) at chosen animated times, rendered off screen into one target kept until `close()`.
   */
  imageSeries(width: number, height: number): ImageSeries {
    checkPictureSize(width, height, this.maxImageSize);
    const owner = this.ready();
    const state = { ...this.state, eye: this.currentEye(), size: null };
    const texture = this.shown.texture ?? owner.fallback;
    let target: OffscreenTarget | null = null;
    return {
      renderAt: (seconds) =>
        this.enqueue(() => {
          if (this.ready() !== owner) throw new Error('The GPU was reset while the pictures were rendering.');
          target ??= owner.createOffscreenTarget(width);
          return renderPicture(owner, { state, texture, seconds }, { width, height }, { target });
        }),
      close: () =>
        this.enqueue(() => {
          target?.destroy();
          target = null;
          return Promise.resolve();
        }),
    };
  }

  /** Everything about the ray through drawing-buffer pixel (x, y); rejects for a point off the picture. */
  inspect(x: number, y: number): Promise<RayInspection> {
    const { width, height } = this.canvas;
    return this.enqueue(async () => {
      // Loaded on first use: the first frame does not wait for the inspector's code.
      const { inspectPixel, pixelProblem } = await import('./ray-inspection');
      const problem = pixelProblem(x, y, width, height);
      if (problem) throw new RangeError(problem);
      const gpu = this.ready();
      const texture = this.shown.texture ?? gpu.fallback;
      return inspectPixel(gpu, this.state, this.clock.seconds(), [width, height], texture, [x, y]);
    });
  }

  /** Runs `task` on the GPU scene in turn with the frames (after any device rebuild). */
  withGpu<T>(
    task: (gpu: GpuSession, state: SceneState, seconds: number, canvas: HTMLCanvasElement) => Promise<T>,
  ): Promise<T> {
    return this.enqueue(() => task(this.ready(), this.state, this.clock.seconds(), this.canvas));
  }

  private ready(): GpuSession {
    if (!this.gpu) throw new Error('The GPU is not ready.');
    return this.gpu;
  }

  /** GPU tasks run in turn, after any device rebuild. */
  private enqueue<T>(task: () => Promise<T>): Promise<T> {
    return this.loop.enqueue(async () => {
      await this.recovery.pending;
      return task();
    });
  }

  /** Makes `next` the state: tells the listeners, prepares what it needs, then draws. */
  private async commit(next: SceneState): Promise<void> {
    const previous = this.state;
    if (next.animate) this.clock.start();
    this.state = next;
    this.announce(next);
    const waits: Promise<unknown>[] = [];
    if (this.gpu) {
      if (variantKey(shaderVariant(next)) !== variantKey(shaderVariant(previous))) {
        waits.push(this.gpu.renderer.preparePipeline(shaderVariant(next)));
      }
      if (next.pattern !== previous.pattern) waits.push(this.showPattern(next.pattern));
      else if (next.filter !== previous.filter && this.shown.texture)
        this.gpu.renderer.prepareTexture(this.shown.texture, next.filter);
      if (next.size?.width !== previous.size?.width || next.size?.height !== previous.size?.height) {
        this.sizer?.apply(next.size);
      }
    }
    await Promise.all(waits);
    this.prepareCanvasTargets();
    this.requestRender();
    if (variantKey(shaderVariant(next)) !== variantKey(shaderVariant(previous))) this.prepareLoopPipelines();
  }

  /** Values the app cannot use are replaced by what it had, with a warning. */
  private validate(state: SceneState, base: SceneState): SceneState {
    const usable = usableState(state, base, {
      hasPattern: (name) => this.patterns.has(name),
      maxCanvasSide: this.maxCanvasSide(),
    });
    for (const warning of usable.warnings) this.warn(warning);
    return usable.state;
  }

  private warn(warning: ParamWarning): void {
    console.warn(warning.message);
    this.events.emit({ kind: 'warning', warning });
  }

  /** The contract's 4096, or the device's texture limit where that is lower. */
  private maxCanvasSide(): number {
    return Math.min(MAX_CANVAS_SIZE, this.maxImageSize);
  }

  private announce(state: SceneState): void {
    this.events.emit({ kind: 'state', state });
  }

  private foldPose(state: SceneState): SceneState {
    return foldPose(state, this.clock.seconds());
  }

  private aspect(): number {
    return this.canvas.width / Math.max(1, this.canvas.height);
  }

  private async showPattern(name: string): Promise<void> {
    if (this.gpu) await this.shown.show(this.gpu, name, () => this.state.filter);
  }

  private requestRender(): void {
    if (this.gpu && this.shown.texture) this.loop.request();
  }

  /** The canvas's targets, made when its size or the view changes rather than in a frame. */
  private prepareCanvasTargets(): void {
    const variant = shaderVariant(this.state);
    this.gpu?.renderer.prepareTargets(this.canvas.width, this.canvas.height, {
      scaled: this.state.view === 'shaded',
      antialias: variant.aa,
    });
  }

  /**
   * One frame into the canvas. `asked`: through the API, always timed and at full quality, its
   * pipelines awaited; frames of the animation loop are timed only for the frame-time display.
   */
  private async render(options: { readPixels: boolean; asked: boolean; quality: LoopQuality }): Promise<RenderedFrame> {
    const gpu = this.ready();
    if (options.asked) await gpu.renderer.preparePipeline(shaderVariant(this.state));
    const texture = this.shown.texture;
    if (!texture) throw new Error('The renderer is not ready.');
    this.submittedFrames += 1;
    const scene = { state: this.state, seconds: this.clock.seconds(), canvas: this.canvas, texture };
    const { readPixels, quality } = options;
    return drawCanvasFrame(gpu, scene, { readPixels, quality, timed: options.asked || this.state.stats });
  }
}

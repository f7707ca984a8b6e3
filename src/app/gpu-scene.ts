// The app's GPU side: the session, the canvas size, the pattern on show, the render-on-demand
// loop and device-loss recovery, drawing the state its app holds. Every GPU task (a frame, a
// read-back, an off-screen picture, a ray inspection) runs in turn with the frames, after any
// device rebuild. It owns no state of the scene: it asks `source` for the state and the time.
// One canvas frame (canvas-frame.ts), off-screen pictures (offscreen-pictures.ts), the pattern on
// show (shown-pattern.ts) and the device-loss retries (device-recovery.ts) have files of their own.

import type { Pixels } from '../gpu/canvas-readback';
import { GpuSession, type OffscreenTarget } from '../gpu/gpu-session';
import { framePlan, resolveEye } from '../scene/frame-values';
import { shaderVariant, variantKey, withoutAntialiasing } from '../scene/shader-variant';
import { BUILT_IN_PATTERNS, MAX_CANVAS_SIZE, foldPose, type SceneState } from '../scene/state';
import type { EventHub } from './app-events';
import { drawCanvasFrame, type RenderedFrame, type SurfaceReuse } from './canvas-frame';
import { CanvasSizer } from './canvas-sizer';
import { BuildAhead } from './build-ahead';
import { DeviceRecovery } from './device-recovery';
import { FrameLoop } from './frame-loop';
import { checkPictureSize, renderPicture, type ImageSeries } from './offscreen-pictures';
import type { Pattern, PatternLibrary } from './pattern-library';
import { FULL_QUALITY, QualityController, type LoopQuality } from './quality-controller';
import type { RayInspection } from '../features/inspector/index';
import { loadInspector } from './feature-registry';
import { ShownPattern } from './shown-pattern';
import { stretchPixels } from './stretched-pixels';

/** A frame of the animation loop as shown, and the state (its pose folded in) it was drawn for. */
export interface LoopFrame {
  readonly pixels: Pixels;
  readonly state: SceneState;
}

/** What the scene draws: the app's state and animated time at this moment. */
export interface SceneSource {
  state(): SceneState;
  seconds(): number;
}

/** The size of the picture a variant is first drawn at when built ahead: small, with an edge and the hole. */
const WARM_SIZE = { width: 128, height: 96 } as const;

/** The smallest share per side of the still buffer that a moving picture is presented at. */
const MIN_PRESENTATION = 0.5;

export class GpuScene {
  private gpu: GpuSession | null = null;
  private sizer: CanvasSizer | null = null;
  private submittedFrames = 0;
  private lastLoopQuality: LoopQuality = FULL_QUALITY;
  /** Armed by loopFrame(): takes a copy of the next loop frame. */
  private loopCopy: ((frame: LoopFrame) => void) | null = null;
  /** The presented buffer's share of the still one's width in the last frame (1: full size). */
  private presented = 1;
  /** The geometry (FramePlan.geometry) a reshade of the last moving frame would have had. */
  private lastGeometry: string | null = null;
  /** The geometry of the last frame drawn to hold its distances, until a reshade used them (no second try). */
  private holdGeometry: string | null = null;
  private readonly quality = new QualityController(window.devicePixelRatio || 1);
  private readonly loop = new FrameLoop(
    {
      // A frame whose pipeline is still being built is skipped; follow() asks again once it is ready.
      canDraw: () =>
        this.gpu !== null && this.shown.texture !== null && this.gpu.renderer.isReady(shaderVariant(this.state)),
      animating: () => this.state.animate && this.gpu !== null,
      // Debug views are always drawn at full quality.
      reducible: () => this.state.view === 'shaded',
      drawLoopFrame: async (quality, moving) => {
        const copy = this.loopCopy;
        this.loopCopy = null;
        // The state this frame is drawn for, read before it starts; only a copy needs it.
        const drawn = copy ? foldPose(this.state, this.source.seconds()) : null;
        const frame = await this.render({ readPixels: copy !== null, asked: false, quality, moving });
        const { width, height } = this.drawingSize;
        if (copy && drawn && frame.pixels) copy({ pixels: stretchPixels(frame.pixels, width, height), state: drawn });
        const scale = frame.quality.scale * this.presented;
        this.lastLoopQuality = { ...frame.quality, scale };
        const { milliseconds, gpu } = frame;
        this.events.emit({ kind: 'frame', milliseconds, gpu, scale });
        return frame.reused ? 'reused' : frame.full && this.presented === 1 ? 'full' : 'reduced';
      },
    },
    this.quality,
  );
  private readonly recovery = new DeviceRecovery(
    () => this.restore(),
    (message) => this.events.emit({ kind: 'fatal', message }),
  );
  private readonly shown: ShownPattern;
  private ahead: BuildAhead | null = null;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly source: SceneSource,
    private readonly patterns: PatternLibrary,
    private readonly events: EventHub,
  ) {
    this.shown = new ShownPattern(patterns, (message) =>
      this.events.emit({ kind: 'notice', message, about: 'pattern' }),
    );
  }

  private get state(): SceneState {
    return this.source.state();
  }

  /** Acquires the GPU and builds every resource for the state of now. */
  async open(): Promise<void> {
    this.gpu = await this.createSession();
  }

  /** Sizes the canvas and shows the pattern: what the first frame waits for. */
  async prepareFirstFrame(): Promise<void> {
    const sized = new Promise<void>((resolve) => {
      this.sizer = new CanvasSizer(this.canvas, this.maxCanvasSide, () => {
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
  }

  /** After the first frame: while animating, the loop draws on and its moving frames' pipelines are built. */
  startLoop(): void {
    this.quality.useRatio(this.ladderRatio());
    this.prepareCanvasTargets();
    if (!this.state.animate) return;
    this.requestRender();
    this.prepareLoopPipelines();
  }

  /** Prepares what the state `next` needs that `previous` did not, then draws it. */
  async follow(previous: SceneState, next: SceneState): Promise<void> {
    const variantChanged = variantKey(shaderVariant(next)) !== variantKey(shaderVariant(previous));
    const waits: Promise<unknown>[] = [];
    if (this.gpu) {
      if (variantChanged) waits.push(this.gpu.renderer.preparePipeline(shaderVariant(next)));
      if (next.pattern !== previous.pattern) waits.push(this.showPattern(next.pattern));
      else if (next.filter !== previous.filter && this.shown.texture)
        this.gpu.renderer.prepareTexture(this.shown.texture, next.filter);
      if (next.size?.width !== previous.size?.width || next.size?.height !== previous.size?.height) {
        this.sizer?.apply(next.size);
        this.quality.useRatio(this.ladderRatio());
      }
    }
    await Promise.all(waits);
    this.prepareCanvasTargets();
    this.requestRender();
    // The moving frames' pipelines are built now only while animating; for a still picture,
    // building ahead builds them after (with ahead=0, a still picture's moving frames are full).
    const resumed = next.animate && !previous.animate;
    if ((variantChanged || resumed) && next.animate) this.prepareLoopPipelines();
  }

  /** Decodes a user's image into a pattern of the library (after any device rebuild). */
  async addImage(image: Blob, fileName: string): Promise<Pattern> {
    await this.recovery.pending;
    return (await this.patterns.addImage(this.ready().uploader, image, fileName)).pattern;
  }

  /** Test hook: loses the GPU device as a reset would; resolves once the scene has recovered. */
  async simulateDeviceLoss(): Promise<void> {
    await this.ready().loseForTest();
    await this.recovery.pending;
  }

  /** The quality the animation loop drew its last frame at. */
  get loopQuality(): LoopQuality {
    return this.lastLoopQuality;
  }

  /**
   * Arms a copy of the next frame the animation loop shows and resolves with it: at the drawing
   * buffer's size (stretched as shown where it was traced smaller), and the state it was drawn for.
   */
  loopFrame(): Promise<LoopFrame> {
    return new Promise((resolve) => {
      const earlier = this.loopCopy;
      this.loopCopy = (frame) => {
        earlier?.(frame);
        resolve(frame);
      };
    });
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

  /** The contract's 4096, or the device's texture limit where that is lower. */
  get maxCanvasSide(): number {
    return Math.min(MAX_CANVAS_SIZE, this.maxImageSize);
  }

  /** The drawing buffer of a still picture; a moving one may be presented smaller. */
  get drawingSize(): { readonly width: number; readonly height: number } {
    return this.sizer?.stillSize ?? { width: this.canvas.width, height: this.canvas.height };
  }

  /** Width over height of the still picture's drawing buffer. */
  get aspect(): number {
    const { width, height } = this.drawingSize;
    return width / Math.max(1, height);
  }

  /** Draws one frame now; resolves with its GPU milliseconds (wall time without timestamps). */
  frame(): Promise<number> {
    return this.enqueue(
      async () =>
        (await this.render({ readPixels: false, asked: true, quality: FULL_QUALITY, moving: false })).milliseconds,
    );
  }

  /** Draws one frame and reads the canvas texture back. */
  pixels(): Promise<Pixels> {
    return this.enqueue(async () => {
      const { pixels } = await this.render({ readPixels: true, asked: true, quality: FULL_QUALITY, moving: false });
      if (!pixels) throw new Error('no pixels were read');
      return pixels;
    });
  }

  /** This moment's picture at width×height (camera as on screen), rendered off screen. */
  renderImage(width: number, height: number, onProgress: (fraction: number) => void): Promise<Pixels> {
    return this.enqueue(async () => {
      const gpu = this.ready();
      const scene = { state: this.asOnScreen(), texture: this.texture(gpu), seconds: this.source.seconds() };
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
    const state = this.asOnScreen();
    const texture = this.texture(owner);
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
    const { width, height } = this.drawingSize;
    return this.enqueue(async () => {
      // Loaded on first use: the first frame does not wait for the inspector's code.
      const { inspectPixel, pixelProblem } = await loadInspector();
      const problem = pixelProblem(x, y, width, height);
      if (problem) throw new RangeError(problem);
      const gpu = this.ready();
      return inspectPixel(gpu, this.state, this.source.seconds(), [width, height], this.texture(gpu), [x, y]);
    });
  }

  /**
   * Runs `task` on the GPU session in turn with the frames (after any device rebuild); the canvas
   * gets its still buffer back first unless `onCanvas` is false (a task that draws nothing there).
   */
  withGpu<T>(
    task: (gpu: GpuSession, state: SceneState, seconds: number, canvas: HTMLCanvasElement) => Promise<T>,
    { onCanvas = true }: { onCanvas?: boolean } = {},
  ): Promise<T> {
    return this.enqueue(() => {
      if (onCanvas) this.sizer?.present(1);
      return task(this.ready(), this.state, this.source.seconds(), this.canvas);
    });
  }

  private createSession(): Promise<GpuSession> {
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
    const gpu = await this.createSession();
    await gpu.renderer.preparePipeline(shaderVariant(this.state));
    this.gpu = gpu;
    await this.showPattern(this.state.pattern);
    this.prepareCanvasTargets();
    this.events.emit({ kind: 'notice', message: 'The GPU was reset; the picture has been restored.' });
    this.ahead?.forget();
    this.requestRender();
    if (this.state.animate) this.prepareLoopPipelines();
  }

  private ready(): GpuSession {
    if (!this.gpu) throw new Error('The GPU is not ready.');
    return this.gpu;
  }

  /** GPU tasks run in turn, after any device rebuild. */
  private enqueue<T>(task: () => Promise<T>): Promise<T> {
    this.ahead?.touch();
    return this.loop.enqueue(async () => {
      await this.recovery.pending;
      return task();
    });
  }

  /** The state with the camera as on screen made explicit, for a picture of its own size. */
  private asOnScreen(): SceneState {
    const state = this.state;
    return { ...state, eye: resolveEye(state, this.aspect), size: null };
  }

  /** The pattern on show, or the placeholder while there is none. */
  private texture(gpu: GpuSession): GPUTexture {
    return this.shown.texture ?? gpu.fallback;
  }

  private async showPattern(name: string): Promise<void> {
    if (this.gpu) await this.shown.show(this.gpu, name, () => this.state.filter);
  }

  private requestRender(): void {
    this.ahead?.touch();
    if (this.gpu && this.shown.texture) this.loop.request();
  }

  /** From now on, builds in idle time what one change of a control would need (build-ahead.ts). */
  startBuildingAhead(): void {
    this.ahead ??= new BuildAhead({
      state: () => this.state,
      quiet: () => this.idle && !this.state.animate && this.gpu !== null,
      prepareLoop: () => this.loopPipelines(),
      warm: (state) => this.warm(state),
      loadPatterns: () => this.loadPatterns(),
    });
    this.ahead.touch();
  }

  /** Whether building ahead has something left to build for the state on show. */
  get buildingAhead(): boolean {
    return this.ahead?.pending ?? false;
  }

  /** Builds `state`'s pipelines and draws it once, small and off screen, in turn with the frames. */
  private warm(state: SceneState): Promise<void> {
    return this.loop.enqueue(async () => {
      const gpu = this.gpu;
      const texture = this.shown.texture;
      if (!gpu || !texture || this.recovery.pending) return;
      gpu.renderer.prepareTexture(texture, state.filter);
      const scene = { state: { ...state, size: null }, texture, seconds: this.source.seconds() };
      await renderPicture(gpu, scene, WARM_SIZE);
    });
  }

  /** Loads the built-in patterns and binds each with the filter in use, so that choosing one waits for neither. */
  private async loadPatterns(): Promise<void> {
    for (const name of BUILT_IN_PATTERNS) {
      const gpu = this.gpu;
      if (!gpu) return;
      const { texture } = await this.patterns.texture(gpu.uploader, name);
      gpu.renderer.prepareTexture(texture, this.state.filter);
    }
  }

  /** What the loop draws while the picture moves, built off the first frame's path. */
  private prepareLoopPipelines(): void {
    void this.loopPipelines().catch(() => undefined);
  }

  private async loopPipelines(): Promise<void> {
    const renderer = this.gpu?.renderer;
    const reduced = withoutAntialiasing(shaderVariant(this.state));
    await Promise.all([
      renderer?.preparePipeline(reduced),
      this.state.view === 'shaded' ? renderer?.prepareReshade(reduced) : undefined,
    ]);
  }

  /**
   * Above one device pixel per CSS pixel, a moving picture is presented at CSS resolution, or half
   * the buffer's per side where that is more (no pass over a full high-DPR buffer keeps up on a CPU
   * adapter, and a third per side blurs too much); the still picture keeps the full buffer.
   */
  private movingPresentation(): number {
    const dpr = window.devicePixelRatio || 1;
    return dpr > 1 && !this.state.size ? Math.max(1 / dpr, MIN_PRESENTATION) : 1;
  }

  /** The quality ladder is that of the buffer presented: its device pixels per CSS pixel. */
  private ladderRatio(): number {
    return (window.devicePixelRatio || 1) * this.movingPresentation();
  }

  /**
   * The share per side of the still buffer that a moving frame at `quality` is presented at: below
   * full scale a canvas that fills its box is traced into a smaller buffer, which the compositor
   * stretches (no upscale pass, and the presentation costs its pixels only); a fixed size is
   * traced into a scaled target and stretched over its buffer instead.
   */
  private presentationAt(quality: LoopQuality): number {
    return this.movingPresentation() * this.scaleByBuffer(quality);
  }

  /** What of `quality`'s scale a moving frame takes by presenting a smaller buffer (none for a fixed size). */
  private scaleByBuffer(quality: LoopQuality): number {
    return this.state.size ? 1 : quality.scale;
  }

  /**
   * The canvas's targets, made when its size or the view changes rather than in a frame: the still
   * buffer's, and those of each smaller buffer a moving picture is presented at, or a fixed size's
   * scaled target.
   */
  private prepareCanvasTargets(): void {
    const renderer = this.gpu?.renderer;
    const sizer = this.sizer;
    if (!renderer) return;
    const variant = shaderVariant(this.state);
    const shaded = this.state.view === 'shaded';
    const { width, height } = this.drawingSize;
    if (shaded && sizer) {
      for (const quality of this.quality.levels) {
        const size = sizer.presentedSize(this.presentationAt(quality));
        if (size.width !== width || size.height !== height)
          renderer.prepareTargets(size.width, size.height, { scaled: false, antialias: false });
      }
    }
    // Last, so that the still buffer's targets are the latest kept.
    renderer.prepareTargets(width, height, { scaled: shaded && this.state.size !== null, antialias: variant.aa });
  }

  /**
   * One frame into the canvas. `asked`: through the API, always timed and at full quality, its
   * pipelines awaited; frames of the animation loop are timed only for the frame-time display.
   */
  private async render(options: {
    readPixels: boolean;
    asked: boolean;
    quality: LoopQuality;
    moving: boolean;
  }): Promise<RenderedFrame> {
    const gpu = this.ready();
    if (options.asked) await gpu.renderer.preparePipeline(shaderVariant(this.state));
    const texture = this.shown.texture;
    if (!texture) throw new Error('The renderer is not ready.');
    this.submittedFrames += 1;
    const moving = !options.asked && options.moving;
    const reuse = moving ? this.surfaceReuse() : null;
    // What presenting smaller takes of the quality's scale is not traced smaller again.
    const byBuffer = moving && !reuse ? this.scaleByBuffer(options.quality) : 1;
    this.sizer?.present(reuse ? this.movingPresentation() : moving ? this.presentationAt(options.quality) : 1);
    this.presented = this.canvas.width / Math.max(1, this.drawingSize.width);
    const scene = {
      state: this.shownAt(this.canvas.width),
      seconds: this.source.seconds(),
      canvas: this.canvas,
      texture,
    };
    const quality = { ...options.quality, scale: options.quality.scale / byBuffer };
    const { readPixels } = options;
    const timed = options.asked || this.state.stats;
    return drawCanvasFrame(gpu, scene, { readPixels, quality, reuse, timed });
  }

  /** The state drawn into a buffer `width` wide: a smaller buffer keeps the still picture's camera (its fitted eye is the full buffer's). */
  private shownAt(width: number): SceneState {
    return width < this.drawingSize.width ? { ...this.state, eye: resolveEye(this.state, this.aspect) } : this.state;
  }

  /**
   * How a moving frame reuses the surface's place on screen (see drawCanvasFrame), whatever the
   * loop's quality: reshaded where the distances of its geometry are held at the size a moving
   * frame is presented at full scale; held by a full-quality frame where the torus turns and its
   * surface has stood still since the last frame (a drag has ended), so that the turn does not
   * stay at the quality the drag needed.
   */
  private surfaceReuse(): SurfaceReuse {
    const renderer = this.gpu?.renderer;
    const sizer = this.sizer;
    if (!renderer || !sizer || this.state.view !== 'shaded') return null;
    const { width, height } = sizer.presentedSize(this.movingPresentation());
    const variant = shaderVariant(this.state);
    const reduced = withoutAntialiasing(variant);
    const still = { ...framePlan(this.shownAt(width), this.source.seconds(), width, height), variant: reduced };
    const settled = still.geometry === this.lastGeometry;
    this.lastGeometry = still.geometry;
    if (renderer.canReshade(still, width, height)) {
      this.holdGeometry = null;
      return { kind: 'reshade', plan: still };
    }
    // Only an anti-aliased frame holds its distances.
    const holds = variant.aa && renderer.isReady(variant) && renderer.isReshadeReady(reduced);
    if (!settled || !this.state.animate || !holds || still.geometry === this.holdGeometry) return null;
    this.holdGeometry = still.geometry;
    return { kind: 'hold' };
  }
}

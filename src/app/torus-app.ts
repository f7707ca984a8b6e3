// The running app: owns the scene state and the animation clock, and implements what
// window.torusApp and the controls offer. Knows nothing of the DOM controls; they talk to it
// through `set`, the camera and image methods, and hear of it through `on` (app-events.ts). What
// the state needs on the GPU, and every GPU task in turn with the frames, is gpu-scene.ts's.

import type { Vec3 } from '../math/vec3';
import { resolveEye } from '../scene/frame-values';
import { applyParams, type ParamInput, type ParamWarning } from '../scene/params';
import { DEFAULT_STATE, foldPose, type SceneState } from '../scene/state';
import { AnimationClock } from './animation-clock';
import { EventHub, type AppEventKind, type AppEventOf, type AppEvents, type Unsubscribe } from './app-events';
import { GpuScene, type LoopFrame } from './gpu-scene';
import { PatternLibrary } from './pattern-library';
import { usableState } from './usable-state';

/** The speeds of the animated pose. */
function speedsChanged(a: SceneState, b: SceneState): boolean {
  return a.spinSpeed !== b.spinSpeed || a.tiltSpeed !== b.tiltSpeed || a.lightSpeed !== b.lightSpeed;
}

export class TorusApp implements AppEvents {
  private readonly clock = new AnimationClock();
  private readonly events = new EventHub();
  readonly patterns = new PatternLibrary();
  /** What the state needs on the GPU: frames, read-backs, off-screen pictures, inspections. */
  readonly scene: GpuScene;

  constructor(
    canvas: HTMLCanvasElement,
    private state: SceneState,
  ) {
    const source = { state: () => this.state, seconds: () => this.clock.seconds() };
    this.scene = new GpuScene(canvas, source, this.patterns, this.events);
  }

  on<K extends AppEventKind>(kind: K, listener: (event: AppEventOf<K>) => void): Unsubscribe {
    return this.events.on(kind, listener);
  }

  /** Acquires the GPU, builds every resource and draws the first frame. */
  async start(): Promise<void> {
    // The pattern's file downloads while the GPU starts.
    this.patterns.prefetch(this.state.pattern);
    await this.scene.open();
    performance.mark('torus:gpu-session');
    const asked = this.state;
    this.state = this.validate(asked, asked);
    // The listeners (the menus) saw the asked-for state; tell them what replaced it.
    if (this.state !== asked) this.announce(this.state);
    await this.scene.prepareFirstFrame();
    if (this.state.animate) this.clock.start();
    // The session was made with this state's pipelines; frame() waits for any the sizing changed.
    await this.scene.frame();
    performance.mark('torus:first-frame');
    this.scene.startLoop();
  }

  getState(): SceneState {
    return this.state;
  }

  /** A copy of the next frame the animation loop shows, and its state with the camera as shown. */
  async loopFrame(): Promise<LoopFrame> {
    const frame = await this.scene.loopFrame();
    return { ...frame, state: { ...frame.state, eye: resolveEye(frame.state, this.scene.aspect) } };
  }

  /** The camera position in use: the state's, or the fitted view for this canvas. */
  currentEye(): Vec3 {
    return resolveEye(this.state, this.scene.aspect);
  }

  /**
   * This moment's picture as a state that stands still: the pose of this moment folded in. A fitted
   * camera stays fitted (a link refits it on another screen) unless `explicitEye` fixes it as shown.
   */
  stillState(options: { explicitEye?: boolean } = {}): SceneState {
    const folded = this.foldPose(this.state);
    return options.explicitEye ? { ...folded, eye: resolveEye(folded, this.scene.aspect) } : folded;
  }

  /** Applies URL-style parameters as if the user had changed them; resolves once in effect. */
  async set(params: ParamInput): Promise<void> {
    const entries = Object.entries(params ?? {});
    const previous = this.state;
    let result = applyParams(previous, entries);
    if (this.clock.running && (!result.state.animate || speedsChanged(previous, result.state))) {
      // Pausing, or a new speed, keeps the pose of this moment: fold it in, then apply the
      // parameters on top (the clock restarts from it), so that nothing jumps.
      const seconds = this.clock.seconds();
      result = applyParams(foldPose(previous, seconds), entries);
      this.clock.fold(seconds);
    }
    for (const warning of result.warnings) this.warn(warning);
    await this.commit(this.validate(result.state, previous));
  }

  /** The animated time now, in seconds (the scrubber's). */
  animatedTime(): number {
    return this.clock.time();
  }

  /** The animated time at which the state's tilt, spin and light hold (its pose at time 0 is earlier). */
  poseTime(): number {
    return this.clock.poseTime;
  }

  /** Moves the animation to `seconds` of animated time; a playing animation goes on from there. */
  setAnimatedTime(seconds: number): Promise<void> {
    const next = foldPose(this.state, seconds - this.clock.poseTime);
    this.clock.restartAt(seconds);
    return this.commit(next);
  }

  /** Back to the default camera: the fitted view from the default direction (`keepFov`: at this field of view). */
  resetView(options: { keepFov?: boolean } = {}): Promise<void> {
    const fov = options.keepFov ? this.state.fov : DEFAULT_STATE.fov;
    return this.commit({ ...this.state, eye: DEFAULT_STATE.eye, target: DEFAULT_STATE.target, fov });
  }

  /**
   * Decodes a user's image; if it can be used it joins the patterns and is shown. Rejects with a
   * readable message (and the current texture stays) when it cannot be used at all.
   */
  async addImage(image: Blob, fileName: string): Promise<string> {
    const pattern = await this.scene.addImage(image, fileName);
    // The menu lists the new pattern before the state moves to it.
    this.announce(this.state);
    await this.set({ pattern: pattern.name });
    return pattern.name;
  }

  /** Makes `next` the state: tells the listeners, prepares what it needs, then draws. */
  private async commit(next: SceneState): Promise<void> {
    const previous = this.state;
    if (next.animate) this.clock.start();
    this.state = next;
    this.announce(next);
    await this.scene.follow(previous, next);
  }

  /** Values the app cannot use are replaced by what it had, with a warning. */
  private validate(state: SceneState, base: SceneState): SceneState {
    const usable = usableState(state, base, {
      hasPattern: (name) => this.patterns.has(name),
      maxCanvasSide: this.scene.maxCanvasSide,
    });
    for (const warning of usable.warnings) this.warn(warning);
    return usable.state;
  }

  private warn(warning: ParamWarning): void {
    console.warn(warning.message);
    this.events.emit({ kind: 'warning', warning });
  }

  private announce(state: SceneState): void {
    this.events.emit({ kind: 'state', state });
  }

  private foldPose(state: SceneState): SceneState {
    return foldPose(state, this.clock.seconds());
  }
}

// Moves the camera for the pointer and keyboard controls: orbit, zoom within the zoom limits, and
// pan, each sent to the app at once (the frame loop decides when to draw). With glide on, a drag
// that ends while moving keeps turning and slows to a stop, at most MAX_GLIDE_DEGREES further
// however fast the flick; under prefers-reduced-motion, and at any new input, it stops at once.

import type { Vec3 } from '../math/vec3';
import { orbitEye, panView, unitsPerPixel } from '../scene/orbit';
import type { SceneState } from '../scene/state';
import { zoomEye, zoomLimits } from '../scene/zoom-limits';

export interface CameraApp {
  getState(): SceneState;
  currentEye(): Vec3;
  set(params: Record<string, string>): Promise<void>;
  resetView(): Promise<void>;
}

/** Glide speed halves in about this long (an exponential decay, e^(-t/τ)). */
const GLIDE_TAU_MS = 280;
/** Below this speed (degrees per millisecond) a glide stops, and a release starts none. */
const GLIDE_MIN_SPEED = 0.004;
/**
 * The farthest a glide carries the camera on from a release. A glide at speed v covers v·τ in
 * all, so the speed is capped at this over τ: a quick 240 px flick (96° of drag) carries 45°, not
 * the 180° it would at its own speed.
 */
export const MAX_GLIDE_DEGREES = 45;
/** Only the motion of the last moments before a release counts for its speed. */
const VELOCITY_WINDOW_MS = 80;

export class CameraMover {
  /** Glide after a drag; the user's choice, overridden by prefers-reduced-motion. */
  glide = false;
  /** Orbit moves of the last moments, for the speed at a release. */
  private recent: { at: number; azimuth: number; elevation: number }[] = [];
  private gliding: number | null = null;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly app: CameraApp,
    private readonly report: (error: unknown) => void,
    private readonly reducedMotion: () => boolean = () =>
      window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false,
  ) {}

  /** Turns the eye about the target by degrees of azimuth and elevation. */
  orbit(azimuth: number, elevation: number, now = performance.now()): void {
    const { target } = this.app.getState();
    this.send({ eye: orbitEye(this.app.currentEye(), target, azimuth, elevation), target });
    this.recent.push({ at: now, azimuth, elevation });
    this.recent = this.recent.filter((move) => move.at >= now - VELOCITY_WINDOW_MS);
  }

  /** Scales the eye's distance from the target by `factor`, within the zoom limits. */
  zoom(factor: number): void {
    const state = this.app.getState();
    const limits = zoomLimits(state.majorRadius, state.minorRadius, state.fov, this.aspect());
    const eye = zoomEye(this.app.currentEye(), state.target, factor, limits, state.majorRadius);
    this.send({ eye, target: state.target });
  }

  /** Slides the view so that what was under the pointer follows it by (dx, dy) CSS pixels. */
  pan(dx: number, dy: number): void {
    const state = this.app.getState();
    const view = { eye: this.app.currentEye(), target: state.target };
    const scale = unitsPerPixel(view, state.fov, this.canvas.clientHeight);
    this.send(panView(view, -dx * scale, dy * scale, state.majorRadius + state.minorRadius));
  }

  /** Input began: any glide stops where it is. */
  grab(): void {
    if (this.gliding !== null) cancelAnimationFrame(this.gliding);
    this.gliding = null;
    this.recent = [];
  }

  /** A drag ended: glide on from its speed, if glide is on and motion is welcome. */
  release(now = performance.now()): void {
    const moves = this.recent.filter((move) => move.at >= now - VELOCITY_WINDOW_MS);
    this.recent = [];
    const first = moves[0];
    if (!this.glide || this.reducedMotion() || !first) return;
    // Degrees per millisecond over the moves of the window (at least one frame's worth of time).
    const span = Math.max(16, now - first.at);
    let speed: [number, number] = [
      moves.reduce((sum, move) => sum + move.azimuth, 0) / span,
      moves.reduce((sum, move) => sum + move.elevation, 0) / span,
    ];
    const magnitude = Math.hypot(...speed);
    if (magnitude < GLIDE_MIN_SPEED) return;
    const fastest = MAX_GLIDE_DEGREES / GLIDE_TAU_MS;
    if (magnitude > fastest) speed = [(speed[0] * fastest) / magnitude, (speed[1] * fastest) / magnitude];
    let last = now;
    const step = (time: number) => {
      const dt = Math.max(0, time - last);
      last = time;
      const decay = Math.exp(-dt / GLIDE_TAU_MS);
      speed = [speed[0] * decay, speed[1] * decay];
      if (this.reducedMotion() || Math.hypot(...speed) < GLIDE_MIN_SPEED) {
        this.gliding = null;
        return;
      }
      const { target } = this.app.getState();
      this.send({ eye: orbitEye(this.app.currentEye(), target, speed[0] * dt, speed[1] * dt), target });
      this.gliding = requestAnimationFrame(step);
    };
    this.gliding = requestAnimationFrame(step);
  }

  get isGliding(): boolean {
    return this.gliding !== null;
  }

  private aspect(): number {
    return this.canvas.width / Math.max(1, this.canvas.height);
  }

  private send(view: { eye: Vec3; target: Vec3 }): void {
    this.app.set({ eye: view.eye.join(','), target: view.target.join(',') }).catch(this.report);
  }
}

/** The panel's glide switch: sets the mover's choice, and says when reduced motion overrides it. */
export function bindGlideSwitch(input: HTMLInputElement, note: HTMLElement, mover: CameraMover): void {
  const still = window.matchMedia?.('(prefers-reduced-motion: reduce)');
  const reflect = () => {
    mover.glide = input.checked;
    note.hidden = !still?.matches;
  };
  input.addEventListener('change', reflect);
  still?.addEventListener('change', reflect);
  reflect();
}

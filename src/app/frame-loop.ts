// When loop frames are drawn, and at what quality: on demand (a state change asks for one),
// continuously while animating, never otherwise (an idle app submits no GPU work), with at most
// one frame in flight so that input never waits behind a queue of frames. While the picture
// moves (the animation, or changes streaming in from a drag or a slider) frames take the quality
// controller's level; the moment motion stops a full-quality frame replaces the last reduced one.
// Frames asked for through the API run separately, one at a time in order with every GPU task.

import { FULL_QUALITY, type LoopQuality, type QualityController } from './quality-controller';

/**
 * What a loop frame drew: the full-quality picture, a reduced one at `quality`, or one that reused
 * an earlier frame's work (whose cost says nothing about what `quality` costs).
 */
export type LoopFrameKind = 'full' | 'reduced' | 'reused';

export interface FrameSource {
  /** There is something to draw (a device, a texture, a ready pipeline). */
  canDraw(): boolean;
  /** Keep drawing on the next animation frame too. */
  animating(): boolean;
  /** Whether this picture may be drawn below full quality while it moves (the shaded view). */
  reducible(): boolean;
  /**
   * Draws one loop frame at `quality` (`moving`: the picture is in motion, so the frame may reuse
   * an earlier one's work); resolves with what it drew.
   */
  drawLoopFrame(quality: LoopQuality, moving: boolean): Promise<LoopFrameKind>;
}

/** A change this soon after the last change's frame ended is part of a stream (a drag, a slider). */
const STREAM_MS = 120;
/** After the last change of a stream, wait this long before the full-quality frame. */
const SETTLE_MS = 150;

export class FrameLoop {
  private scheduled = false;
  private inFlight = false;
  private changed = false;
  private changedAt = Number.NEGATIVE_INFINITY;
  private lastChangeFrameEnd = Number.NEGATIVE_INFINITY;
  private lastStart = Number.NEGATIVE_INFINITY;
  private lastMoving = false;
  private lastReused = false;
  private reducedOnScreen = false;
  private serial: Promise<unknown> = Promise.resolve();
  private queued = 0;

  constructor(
    private readonly source: FrameSource,
    private readonly quality: QualityController,
    private readonly now: () => number = () => performance.now(),
    private readonly nextFrame: (callback: () => void) => void = (callback) => void requestAnimationFrame(callback),
  ) {}

  /** Something changed: draw it on the next animation frame. */
  request(): void {
    this.changed = true;
    this.changedAt = this.now();
    this.schedule();
  }

  /** Whether a loop frame is scheduled or drawing (tests wait for the loop to go idle). */
  get busy(): boolean {
    return this.scheduled || this.inFlight;
  }

  /** No loop frame scheduled or drawing, and no task queued or running. */
  get idle(): boolean {
    return !this.busy && this.queued === 0;
  }

  /** Runs `task` after every task queued before it, whether those succeeded or not. */
  enqueue<T>(task: () => Promise<T>): Promise<T> {
    this.queued += 1;
    const run = this.serial.then(task, task);
    this.serial = run.catch(() => undefined).finally(() => (this.queued -= 1));
    return run;
  }

  private schedule(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    this.nextFrame(() => this.tick());
  }

  private tick(): void {
    this.scheduled = false;
    const now = this.now();
    const animating = this.source.animating();
    if (this.inFlight || !this.source.canDraw()) {
      // One frame in flight; or a pipeline still being built, whose readiness asks again. The loop
      // never rests on a reduced picture: it waits on until it can draw the full one.
      if (this.reducedOnScreen || (this.inFlight && (animating || this.changed))) this.schedule();
      return;
    }
    const streaming = this.changed && now - this.lastChangeFrameEnd < STREAM_MS;
    const settling = !animating && !this.changed && this.reducedOnScreen;
    if (settling && now - this.changedAt < SETTLE_MS) {
      this.schedule();
      return;
    }
    if (!animating && !this.changed && !settling) return;
    const moving = (animating || streaming) && this.source.reducible();
    // The controller learns what its levels cost, so a frame that reused work is not counted.
    if (moving && this.lastMoving && !this.lastReused) this.quality.record(now - this.lastStart);
    const quality = moving ? this.quality.current : FULL_QUALITY;
    const fromChange = this.changed;
    this.changed = false;
    this.inFlight = true;
    this.lastStart = now;
    this.lastMoving = moving;
    this.source
      .drawLoopFrame(quality, moving)
      .then(
        (kind) => {
          this.reducedOnScreen = kind !== 'full';
          this.lastReused = kind === 'reused';
        },
        (error: unknown) => console.error(error),
      )
      .finally(() => {
        this.inFlight = false;
        if (fromChange) this.lastChangeFrameEnd = this.now();
        if (this.source.animating() || this.changed || this.reducedOnScreen) this.schedule();
      });
  }
}

// When frames are drawn: on demand (a state change asks for one), continuously while animating,
// never otherwise (an idle app submits no GPU work); and frames asked for through the API, run
// one at a time in order with every other GPU task.

export interface FrameSource {
  /** There is something to draw (a device, a texture, a ready pipeline). */
  canDraw(): boolean;
  /** Keep drawing on the next animation frame too. */
  animating(): boolean;
  /** Draws one frame of the animation loop. */
  drawLoopFrame(): Promise<void>;
}

export class FrameLoop {
  private scheduled = false;
  private serial: Promise<unknown> = Promise.resolve();

  constructor(private readonly source: FrameSource) {}

  /** Draws on the next animation frame (once, however often asked before it). */
  request(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame(() => {
      this.scheduled = false;
      if (this.source.canDraw()) this.source.drawLoopFrame().catch((error: unknown) => console.error(error));
      if (this.source.animating()) this.request();
    });
  }

  /** Runs `task` after every task queued before it, whether those succeeded or not. */
  enqueue<T>(task: () => Promise<T>): Promise<T> {
    const run = this.serial.then(task, task);
    this.serial = run.catch(() => undefined);
    return run;
  }
}

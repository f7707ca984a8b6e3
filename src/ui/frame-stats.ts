// The frame-time display: GPU milliseconds per frame (from timestamp queries, or wall time where
// the adapter has none) and frames per second, refreshed a few times a second, beside the canvas.

const REFRESH_MS = 250;
/** No frame for this long: the app is idle (render on demand) rather than slow. */
const IDLE_MS = 1000;

export class FrameStats {
  private frames: number[] = [];
  private lastMs: number | null = null;
  private timing: 'GPU' | 'frame' = 'GPU';
  private shownAt = 0;
  private idleTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly output: HTMLElement) {}

  show(visible: boolean): void {
    this.output.hidden = !visible;
  }

  /** One frame drawn at `now` (performance.now()), taking `milliseconds` (GPU time if `gpu`). */
  record(milliseconds: number, gpu: boolean, now = performance.now()): void {
    this.lastMs = milliseconds;
    this.timing = gpu ? 'GPU' : 'frame';
    this.frames.push(now);
    while (this.frames.length > 0 && (this.frames[0] ?? 0) < now - 1000) this.frames.shift();
    if (now - this.shownAt >= REFRESH_MS) this.render(now);
    if (this.idleTimer) clearTimeout(this.idleTimer);
    this.idleTimer = setTimeout(() => this.render(performance.now()), IDLE_MS);
  }

  private render(now: number): void {
    this.shownAt = now;
    if (this.lastMs === null) return;
    const recent = this.frames.filter((t) => t >= now - 1000).length;
    const rate = now - (this.frames[this.frames.length - 1] ?? 0) >= IDLE_MS ? 'idle' : `${recent} fps`;
    this.output.textContent = `${this.timing} ${this.lastMs.toFixed(1)} ms · ${rate}`;
  }
}

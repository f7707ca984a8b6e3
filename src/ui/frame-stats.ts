// The frame-time display: from the frames the animation loop drew in the last second, the mean
// interval between them and its inverse, the rate (one clock, performance.now(), for both), and
// beside them the mean GPU time of a frame (from timestamp queries; where there are none, the wall
// time from submit to done, marked "(wall)"), then the readings others add (the render scale).

import type { Readings, Readout } from './readout';

const REFRESH_MS = 250;
/** No frame for this long: the app is idle (render on demand) rather than slow. */
export const IDLE_MS = 1000;
const WINDOW_MS = 1000;

interface FrameRecord {
  readonly at: number;
  readonly milliseconds: number;
  /** The milliseconds are GPU time (else wall time from submit to done). */
  readonly gpu: boolean;
}

const mean = (list: readonly FrameRecord[]) => list.reduce((sum, f) => sum + f.milliseconds, 0) / list.length;

/** GPU time of the frames: timestamp queries where the window has any, else wall time, said so. */
function gpuReading(frames: readonly FrameRecord[]): string {
  const timed = frames.filter((f) => f.gpu);
  if (timed.length > 0) return `${mean(timed).toFixed(1)} ms`;
  return frames.length > 0 ? `${mean(frames).toFixed(1)} ms (wall)` : '–';
}

/** The readings of `frames` (oldest first) at `now`, all from the same window. */
export function frameReadings(frames: readonly FrameRecord[], now: number): Readings {
  const recent = frames.filter((f) => f.at >= now - WINDOW_MS);
  const last = frames[frames.length - 1];
  const gpu = gpuReading(recent.length > 0 ? recent : last ? [last] : []);
  if (!last || now - last.at >= IDLE_MS) return { frame: '–', rate: last ? 'idle' : '–', GPU: gpu };
  const first = recent[0];
  if (!first || recent.length < 2) return { frame: '–', rate: '–', GPU: gpu };
  const interval = (last.at - first.at) / (recent.length - 1);
  return { frame: `${interval.toFixed(1)} ms`, rate: `${(1000 / interval).toFixed(1)} fps`, GPU: gpu };
}

export class FrameStats {
  private frames: FrameRecord[] = [];
  private shownAt = Number.NEGATIVE_INFINITY;
  private idleTimer: ReturnType<typeof setTimeout> | null = null;
  /** Readings other parts of the app add (a render scale); shown after the frame times. */
  private extra: Readings = {};

  constructor(private readonly readout: Readout) {}

  show(visible: boolean): void {
    this.readout.hidden = !visible;
  }

  /** Adds or updates readings of its own beside the frame times, shown at the next refresh. */
  note(readings: Readings): void {
    this.extra = { ...this.extra, ...readings };
  }

  /** One frame finished at `now` (performance.now()), its GPU work taking `milliseconds`. */
  record(milliseconds: number, gpu: boolean, now = performance.now()): void {
    this.frames.push({ at: now, milliseconds, gpu });
    while ((this.frames[0]?.at ?? now) < now - WINDOW_MS && this.frames.length > 1) this.frames.shift();
    if (now - this.shownAt >= REFRESH_MS) this.render(now);
    if (this.idleTimer) clearTimeout(this.idleTimer);
    this.idleTimer = setTimeout(() => this.render(performance.now()), IDLE_MS);
  }

  private render(now: number): void {
    this.shownAt = now;
    if (this.frames.length === 0) return;
    this.readout.show({ ...frameReadings(this.frames, now), ...this.extra });
  }
}

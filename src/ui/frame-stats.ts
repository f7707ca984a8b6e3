// The frame-time display: from the frames the animation loop drew in the last second, the mean
// interval between them and its inverse, the rate (one clock, performance.now(), for both), and
// the mean GPU time of those same frames (from timestamp queries; on a device without them, the
// wall time from submit to done, marked "(wall)"), marked "behind" when it exceeds the interval;
// then the readings others add (the render scale). Without a moving picture it says "paused",
// "starting" (playing, before its second frame) or "idle" beside the last frame's GPU time, never
// nothing. The page's legend explains each word.

import type { Readings, Readout } from './readout';

const REFRESH_MS = 250;
/** No frame for this long: the app is idle (render on demand) rather than slow. */
export const IDLE_MS = 1000;
const WINDOW_MS = 1000;

export interface FrameRecord {
  readonly at: number;
  readonly milliseconds: number;
  /** The milliseconds are GPU time (else wall time from submit to done). */
  readonly gpu: boolean;
}

/** What the readout shows: a word when nothing moves ("paused", "idle"), and the figures. */
export interface FrameReadings {
  readonly word: string | null;
  readonly readings: Readings;
}

const mean = (list: readonly FrameRecord[]) => list.reduce((sum, f) => sum + f.milliseconds, 0) / list.length;

/**
 * GPU time of `frames`: their timestamp queries, or their wall time where the device has never
 * given any (`timed`), so that "(wall)" does not come and go with a frame whose query was busy.
 */
function gpuTime(frames: readonly FrameRecord[], timed: boolean): { text: string; ms: number } | null {
  const used = timed ? frames.filter((f) => f.gpu) : frames;
  if (used.length === 0) return null;
  const ms = mean(used);
  return { text: `${ms.toFixed(1)} ms${timed ? '' : ' (wall)'}`, ms };
}

/**
 * The readings of `frames` (oldest first) at `now`. The interval is the mean gap between the
 * frames of the last second; the GPU time is of the frames that end those gaps, so both describe
 * the same frames. `playing` says whether the animation is on (for the word when nothing moves).
 */
export function frameReadings(
  frames: readonly FrameRecord[],
  now: number,
  playing: boolean,
  timed = frames.some((f) => f.gpu),
): FrameReadings {
  const recent = frames.filter((f) => f.at >= now - WINDOW_MS);
  const last = frames[frames.length - 1];
  const first = recent[0];
  if (!last || !first || now - last.at >= IDLE_MS || recent.length < 2) {
    const still = gpuTime(last ? [last] : [], timed);
    const word = !playing ? 'paused' : !last || now - last.at < IDLE_MS ? 'starting' : 'idle';
    return { word, readings: still ? { GPU: still.text } : {} };
  }
  const interval = (last.at - first.at) / (recent.length - 1);
  const gpu = gpuTime(recent.slice(1), timed);
  const gpuText = gpu === null ? '–' : gpu.ms > interval ? `${gpu.text}, behind` : gpu.text;
  return {
    word: null,
    readings: { frame: `${interval.toFixed(1)} ms`, rate: `${(1000 / interval).toFixed(1)} fps`, GPU: gpuText },
  };
}

export class FrameStats {
  private frames: FrameRecord[] = [];
  private timed = false;
  private playing = false;
  private shownAt = Number.NEGATIVE_INFINITY;
  private idleTimer: ReturnType<typeof setTimeout> | null = null;
  /** Readings other parts of the app add (a render scale); shown after the frame times. */
  private extra: Readings = {};

  constructor(private readonly readout: Readout) {}

  /** Shows or hides the readout, and says whether the animation is on. */
  show(visible: boolean, playing: boolean): void {
    this.readout.hidden = !visible;
    if (playing !== this.playing || this.shownAt === Number.NEGATIVE_INFINITY) {
      this.playing = playing;
      this.render(performance.now());
    }
  }

  /** Adds or updates readings of its own beside the frame times, shown at the next refresh. */
  note(readings: Readings): void {
    this.extra = { ...this.extra, ...readings };
  }

  /** One frame finished at `now` (performance.now()), its GPU work taking `milliseconds`. */
  record(milliseconds: number, gpu: boolean, now = performance.now()): void {
    this.frames.push({ at: now, milliseconds, gpu });
    this.timed ||= gpu;
    while ((this.frames[0]?.at ?? now) < now - WINDOW_MS && this.frames.length > 1) this.frames.shift();
    if (now - this.shownAt >= REFRESH_MS) this.render(now);
    if (this.idleTimer) clearTimeout(this.idleTimer);
    this.idleTimer = setTimeout(() => this.render(performance.now()), IDLE_MS);
  }

  private render(now: number): void {
    this.shownAt = now;
    const { word, readings } = frameReadings(this.frames, now, this.playing, this.timed);
    this.readout.show({ ...readings, ...(this.frames.length > 0 ? this.extra : {}) }, word);
  }
}

// Animated time: the clock counts seconds since the animation (re)started, 0 while it is held
// still. Pausing or a new speed folds the pose into the state (see TorusApp) and the clock
// restarts from 0, so `seconds()` is always the time since the state's pose; `time()` adds the
// animated time folded in so far, the time the scrubber shows and sets.

export class AnimationClock {
  private startedAt: number | null = null;
  private folded = 0;

  constructor(private readonly now: () => number = () => performance.now()) {}

  get running(): boolean {
    return this.startedAt !== null;
  }

  start(): void {
    this.startedAt ??= this.now();
  }

  stop(): void {
    this.startedAt = null;
  }

  /** Seconds since the state's pose: what the frames animate by. */
  seconds(): number {
    return this.startedAt === null ? 0 : (this.now() - this.startedAt) / 1000;
  }

  /** The animated time at which the state's pose holds. */
  get poseTime(): number {
    return this.folded;
  }

  /** The animated time now: the pose's time plus the seconds since it. */
  time(): number {
    return this.folded + this.seconds();
  }

  /** The pose `seconds` after the state's (this moment's) was folded into the state: stop, counting them in the time. */
  fold(seconds = this.seconds()): void {
    this.folded += seconds;
    this.stop();
  }

  /** The state's pose now holds at animated time `seconds`; a running clock counts on from it. */
  restartAt(seconds: number): void {
    this.folded = seconds;
    if (this.running) this.startedAt = this.now();
  }
}

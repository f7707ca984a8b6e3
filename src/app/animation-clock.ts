// Animated time: seconds since the animation (re)started, and 0 while it is held still. Pausing
// folds the pose into the state (see TorusApp), so time can always restart from 0.

export class AnimationClock {
  private startedAt: number | null = null;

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

  seconds(): number {
    return this.startedAt === null ? 0 : (this.now() - this.startedAt) / 1000;
  }
}

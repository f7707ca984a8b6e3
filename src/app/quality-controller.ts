// Frame-time controller of the animation loop: while the picture moves, it picks each frame's
// quality from a ladder (full; anti-aliasing deferred; then render scales down to half the CSS
// resolution) so that frames keep within the frame budget, and climbs back when there is
// headroom. Hysteresis keeps the picture from pumping: it steps down only after frames over
// budget in a row, up only after a run of frames well under what the next level would cost.
// Down, it skips as many rungs as the overrun asks for (each rung costs about 0.7 of the one
// above), so that a slow adapter reaches its level in a few frames, not one rung per two frames.

/** What a loop frame is drawn at. */
export interface LoopQuality {
  /** Per-axis render scale of the drawing buffer (1: full resolution). */
  readonly scale: number;
  readonly antialias: boolean;
}

export const FULL_QUALITY: LoopQuality = { scale: 1, antialias: true };

/** 30 frames per second. */
export const FRAME_BUDGET_MS = 1000 / 30;
/** What a rung costs beside the one above: deferring anti-aliasing, or 0.7 of the pixels. */
const RUNG_COST = 0.7;
/** Each rung of scale traces RUNG_COST of the pixels of the one above. */
const SCALE_STEP = Math.sqrt(RUNG_COST);
/** Frames over budget in a row before stepping down, and under the next rung's cost before stepping up. */
const FRAMES_TO_LOWER = 2;
const FRAMES_TO_RAISE = 12;
/** Stepping up multiplies a frame's cost by about 1/0.7; only climb when that leaves a margin. */
const RAISE_BELOW = RUNG_COST * 0.85;

/** The ladder from full quality down to half the CSS resolution per axis at `devicePixelRatio`. */
export function qualityLadder(devicePixelRatio: number): LoopQuality[] {
  const floor = Math.min(1, 0.5 / Math.max(1, devicePixelRatio));
  const ladder: LoopQuality[] = [FULL_QUALITY, { scale: 1, antialias: false }];
  for (let scale = SCALE_STEP; scale > floor * 1.001; scale *= SCALE_STEP) ladder.push({ scale, antialias: false });
  if (floor < 1) ladder.push({ scale: floor, antialias: false });
  return ladder;
}

export class QualityController {
  private ladder: LoopQuality[];
  private ratio: number;
  private level = 0;
  private over = 0;
  /** The shortest interval of the current run of frames over budget. */
  private overBy = Number.POSITIVE_INFINITY;
  private under = 0;

  constructor(
    devicePixelRatio: number,
    private readonly budgetMs = FRAME_BUDGET_MS,
  ) {
    this.ratio = devicePixelRatio;
    this.ladder = qualityLadder(devicePixelRatio);
  }

  /** The ladder for a drawing buffer of `devicePixelRatio` device pixels per CSS pixel; a new one starts at the top. */
  useRatio(devicePixelRatio: number): void {
    if (devicePixelRatio === this.ratio) return;
    this.ratio = devicePixelRatio;
    this.ladder = qualityLadder(devicePixelRatio);
    this.level = 0;
    this.over = 0;
    this.under = 0;
    this.overBy = Number.POSITIVE_INFINITY;
  }

  /** The quality of the next frame while the picture moves. */
  get current(): LoopQuality {
    return this.ladder[this.level] ?? FULL_QUALITY;
  }

  /** Every level of the ladder, full quality first. */
  get levels(): readonly LoopQuality[] {
    return this.ladder;
  }

  /** The lowest quality the ladder goes to. */
  get lowest(): LoopQuality {
    return this.ladder[this.ladder.length - 1] ?? FULL_QUALITY;
  }

  /** A moving frame took `intervalMs` from the start of the one before (what the viewer sees). */
  record(intervalMs: number): void {
    if (intervalMs > this.budgetMs) {
      this.under = 0;
      this.over += 1;
      this.overBy = Math.min(this.overBy, intervalMs);
      if (this.over >= FRAMES_TO_LOWER && this.level < this.ladder.length - 1) {
        const rungs = Math.floor(Math.log(this.overBy / this.budgetMs) / -Math.log(RUNG_COST));
        this.level = Math.min(this.ladder.length - 1, this.level + Math.max(1, rungs));
        this.over = 0;
        this.overBy = Number.POSITIVE_INFINITY;
      }
      return;
    }
    this.over = 0;
    this.overBy = Number.POSITIVE_INFINITY;
    if (intervalMs < this.budgetMs * RAISE_BELOW) {
      this.under += 1;
      if (this.under >= FRAMES_TO_RAISE && this.level > 0) {
        this.level -= 1;
        this.under = 0;
      }
    } else {
      this.under = 0;
    }
  }
}

// Building ahead in idle time: once the picture has been still and nothing has been asked of the
// GPU for a moment, the pipelines of the shown state's moving frames are built, the built-in
// patterns loaded, then the variants one control's change away (scene/neighbour-states.ts) built
// and drawn once, small and off screen, one at a time. The draw is part of it: a software
// rasteriser generates a pipeline's pixel routines at its first draw, not when it is built. Any
// activity pauses it; nothing is built while the picture moves, so the loop never shares the
// machine with it.

import { neighbourStates } from '../scene/neighbour-states';
import { shaderVariant, variantKey } from '../scene/shader-variant';
import type { SceneState } from '../scene/state';

export interface BuildAheadHost {
  /** The state on show. */
  state(): SceneState;
  /** True while the picture is still and no frame or GPU task is waiting or running. */
  quiet(): boolean;
  /** Builds what the animation loop draws of the state on show while it moves. */
  prepareLoop(): Promise<void>;
  /** Builds what `state` needs and draws it once off screen. */
  warm(state: SceneState): Promise<void>;
  /** Loads the built-in patterns not loaded yet. */
  loadPatterns(): Promise<void>;
}

/** How long the app must have been quiet before building ahead starts or goes on. */
export const QUIET_MS = 400;

export class BuildAhead {
  private timer: ReturnType<typeof setTimeout> | undefined;
  private running = false;
  private readonly warmed = new Set<string>();
  /** The variant whose moving frames' pipelines were built. */
  private loopBuiltFor: string | null = null;
  private patternsLoaded = false;

  constructor(private readonly host: BuildAheadHost) {}

  /** Something was asked of the GPU: building ahead waits for another quiet moment. */
  touch(): void {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.step(), QUIET_MS);
  }

  /** The device was rebuilt: what was built on the old one is gone. */
  forget(): void {
    this.warmed.clear();
    this.loopBuiltFor = null;
    this.patternsLoaded = false;
    this.touch();
  }

  /** Whether anything is left to build for the state on show, or is being built (tests, benchmarks). */
  get pending(): boolean {
    return this.running || this.loopBuiltFor !== this.shownKey() || this.next() !== undefined || !this.patternsLoaded;
  }

  private shownKey(): string {
    return variantKey(shaderVariant(this.host.state()));
  }

  private next(): SceneState | undefined {
    return neighbourStates(this.host.state()).find((state) => !this.warmed.has(variantKey(shaderVariant(state))));
  }

  private async step(): Promise<void> {
    this.timer = undefined;
    if (this.running) return;
    if (!this.host.quiet()) {
      this.touch();
      return;
    }
    const shown = this.shownKey();
    const next = this.next();
    if (this.loopBuiltFor === shown && !next && this.patternsLoaded) return;
    this.running = true;
    try {
      if (this.loopBuiltFor !== shown) {
        this.loopBuiltFor = shown;
        await this.host.prepareLoop();
      } else if (!this.patternsLoaded) {
        this.patternsLoaded = true;
        await this.host.loadPatterns();
      } else if (next) {
        this.warmed.add(variantKey(shaderVariant(next)));
        await this.host.warm(next);
      }
    } catch {
      // What failed is built again when a state needs it, and reported then.
    } finally {
      this.running = false;
    }
    if (this.timer === undefined) this.timer = setTimeout(() => void this.step(), 0);
  }
}

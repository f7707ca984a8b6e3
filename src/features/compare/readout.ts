// The live count under the Compare switch: how many pixels the two solvers draw differently, and
// why, counted over the whole picture (disagreement-pass.ts) each time the still picture changes:
// a state change counts at once, the animation loop's frames at most once a second, and only when
// the surface moved (a torus spun about its own axis stands still). aria-busy is true while the
// shown count is not yet the current picture's; data-disagree and data-pixels hold the figures.

import type { AppEvents } from '../../app/app-events';
import type { GpuSession } from '../../gpu/gpu-session';
import { length } from '../../math/vec3';
import { framePlan, frameValues } from '../../scene/frame-values';
import { shaderVariant } from '../../scene/shader-variant';
import { foldPose, type SceneState } from '../../scene/state';
import { countWords, reasonWords, type CompareScene } from './compare-words';
import { disagreementPassOf, type DisagreementCount } from './disagreement-pass';

export interface CountedApp extends AppEvents {
  getState(): SceneState;
  /** The state with this moment's pose folded in (TorusApp.stillState). */
  stillState(): SceneState;
  readonly scene: {
    withGpu<T>(
      task: (gpu: GpuSession, state: SceneState, seconds: number, canvas: HTMLCanvasElement) => Promise<T>,
    ): Promise<T>;
  };
}

/** While animating, the least time between two counts. */
const ANIMATED_INTERVAL_MS = 1000;

/** What the count depends on: the surface on screen, not the split, the solver or the look. */
function countKey(state: SceneState, seconds: number, canvas: HTMLCanvasElement): string {
  const plain = { ...state, compare: false, solver: 'robust', split: 0.5 } as const;
  return framePlan(plain, seconds, canvas.width, canvas.height).geometry;
}

export class CompareReadout {
  readonly element = document.createElement('div');
  private readonly count = document.createElement('p');
  private readonly reason = document.createElement('p');
  private shownKey: string | null = null;
  private running = false;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private lastStart = -Infinity;

  constructor(
    private readonly app: CountedApp,
    private readonly canvas: HTMLCanvasElement,
    private readonly report: (error: unknown) => void,
  ) {
    this.element.className = 'compare-readout';
    this.element.id = 'compare-readout';
    this.element.setAttribute('role', 'status');
    this.count.className = 'compare-count';
    this.reason.className = 'compare-reason';
    this.count.textContent = 'Counting the pixels where the solvers disagree…';
    this.element.append(this.count, this.reason);
    app.on('state', ({ state }) => this.follow(state, false));
    app.on('frame', () => this.follow(app.getState(), true));
    this.follow(app.getState(), false);
  }

  /** Counts again when compare mode shows a picture the count is not of. */
  private follow(state: SceneState, animated: boolean): void {
    this.element.hidden = !state.compare;
    if (!state.compare || this.running || this.timer !== null) return;
    if (countKey(this.app.stillState(), 0, this.canvas) === this.shownKey) {
      this.element.setAttribute('aria-busy', 'false');
      return;
    }
    this.element.setAttribute('aria-busy', 'true');
    const wait = animated ? this.lastStart + ANIMATED_INTERVAL_MS - performance.now() : 0;
    if (wait <= 0) return void this.run();
    this.timer = setTimeout(() => {
      this.timer = null;
      void this.run();
    }, wait);
  }

  private async run(): Promise<void> {
    if (this.running) return;
    this.running = true;
    this.lastStart = performance.now();
    try {
      const [key, count, values] = await this.app.scene.withGpu(async (gpu, state, seconds, canvas) => {
        const still = foldPose(state, seconds);
        const frame = frameValues(still, 0, canvas.width, canvas.height);
        const found = await (await disagreementPassOf(gpu.device)).count(frame, shaderVariant(still));
        return [countKey(still, 0, canvas), found, frame] as const;
      });
      this.show(count, { distance: length(values.eyeInObject), ratio: values.minorRadius });
      this.shownKey = key;
    } catch (error) {
      // Not tried again for this picture: a failing count would otherwise repeat at once.
      this.shownKey = countKey(this.app.stillState(), 0, this.canvas);
      this.report(error);
    } finally {
      this.running = false;
    }
    // The picture may have moved on while counting.
    const state = this.app.getState();
    this.follow(state, state.animate);
  }

  private show(count: DisagreementCount, scene: CompareScene): void {
    this.count.textContent = countWords(count);
    this.reason.textContent = reasonWords(count, scene);
    this.element.dataset.disagree = String(count.disagree);
    this.element.dataset.pixels = String(count.pixels);
  }
}

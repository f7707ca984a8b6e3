// Inspect mode as the page holds it before its code is loaded: the Inspect button, I and a link's
// `inspect=` load the inspector feature on first use (src/app/feature-registry.ts) and forward to
// it; until then the mode is off, so taps and the crosshair keys have nothing to do.

import type { InspectMode } from '../features/inspector/index';
import type { Fraction } from '../scene/page-params';
import type { InspectKeys } from './key-map';

export class LazyInspectMode implements InspectKeys {
  private mode: InspectMode | null = null;
  private loading: Promise<InspectMode> | null = null;
  private readonly listeners: (() => void)[] = [];

  constructor(
    private readonly make: () => Promise<InspectMode>,
    button: HTMLButtonElement,
    report: (error: unknown) => void,
  ) {
    button.addEventListener('click', () => void this.toggle().catch(report));
  }

  get active(): boolean {
    return this.mode?.active ?? false;
  }

  /** The inspected point while one is shown (for links). */
  get fraction(): Fraction | null {
    return this.mode?.fraction ?? null;
  }

  /** Told whenever the mode or its point changes. */
  subscribe(listener: () => void): void {
    this.listeners.push(listener);
    this.mode?.subscribe(listener);
  }

  async toggle(): Promise<void> {
    return (await this.load()).toggle();
  }

  /** Turns the mode on, at `point` if given. */
  async enter(point: Fraction | null = null): Promise<void> {
    return (await this.load()).enter(point);
  }

  async leave(): Promise<void> {
    return this.mode?.leave();
  }

  tapAt(x: number, y: number): void {
    this.mode?.tapAt(x, y);
  }

  moveCrosshair(dx: number, dy: number, far: boolean): void {
    this.mode?.moveCrosshair(dx, dy, far);
  }

  inspectCrosshair(): void {
    this.mode?.inspectCrosshair();
  }

  private load(): Promise<InspectMode> {
    if (!this.loading) {
      const loading = this.make().then((mode) => {
        for (const listener of this.listeners) mode.subscribe(listener);
        this.mode = mode;
        return mode;
      });
      // A failed load (the network) is tried again on the next use.
      loading.catch(() => {
        if (this.loading === loading) this.loading = null;
      });
      this.loading = loading;
    }
    return this.loading;
  }
}

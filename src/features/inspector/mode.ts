// Inspect mode: the toolbar's Inspect button (aria-pressed) or I turns it on (the page's
// LazyInspectMode loads this feature on that first use and forwards to it); the inspector's
// section of the panel opens with it and the animation pauses (it resumes on leaving if it was
// playing; Play meanwhile leaves the mode). A tap on the picture, or Enter on the keyboard
// crosshair, inspects that pixel; the point is kept as a fraction of the canvas, marked by a DOM
// overlay (never drawn into the canvas), and inspected again whenever the state or the canvas size
// changes. Escape, the button or I leave the mode.

import type { AppEvents } from '../../app/app-events';
import type { RayInspection } from './inspection';
import type { SceneState } from '../../scene/state';
import { fractionOf, pixelAt, type Fraction } from '../../scene/page-params';
import type { InspectorPanel } from './panel';

export interface InspectedApp extends AppEvents {
  getState(): SceneState;
  set(params: Record<string, string>): Promise<void>;
  readonly scene: {
    inspect(x: number, y: number): Promise<RayInspection>;
    /** The still picture's drawing buffer (a moving one may be presented smaller). */
    readonly drawingSize: { readonly width: number; readonly height: number };
  };
}

export interface InspectModeElements {
  readonly button: HTMLButtonElement;
  readonly canvas: HTMLCanvasElement;
  /** The section the panel renders into. */
  readonly section: HTMLElement;
  readonly marker: HTMLElement;
  readonly crosshair: HTMLElement;
  /** Opens or folds the settings panel the section sits in. */
  readonly showPanel: (open: boolean) => void;
  readonly settingsPanel: HTMLElement;
}

/** CSS pixels an arrow moves the crosshair, and Shift + an arrow (at least one drawing pixel). */
const CROSSHAIR_STEP = 2;
const CROSSHAIR_FAR_STEP = 20;

export class InspectMode {
  private on = false;
  private point: Fraction | null = null;
  /** The keyboard crosshair, as a fraction too, so that a resize of the canvas keeps its place. */
  private crosshairPoint: Fraction | null = null;
  private resumeOnLeave = false;
  private foldOnLeave = false;
  private latest = 0;
  private queued = false;
  private readonly listeners = new Set<() => void>();

  constructor(
    private readonly app: InspectedApp,
    private readonly elements: InspectModeElements,
    private readonly panel: InspectorPanel,
    private readonly report: (error: unknown) => void,
  ) {
    const { canvas } = elements;
    app.on('state', ({ state }) => {
      if (!this.on) return;
      // Play while inspecting: the inspector describes a still picture, so it steps aside.
      if (state.animate) return void this.leave(false);
      this.refresh();
    });
    new ResizeObserver(() => {
      this.place();
      if (this.on) this.refresh();
    }).observe(canvas);
    canvas.addEventListener('focus', () => this.place());
    canvas.addEventListener('blur', () => this.place());
  }

  get active(): boolean {
    return this.on;
  }

  /** The inspected point while one is shown (for links). */
  get fraction(): Fraction | null {
    return this.on ? this.point : null;
  }

  /** Told whenever the mode or its point changes. */
  subscribe(listener: () => void): void {
    this.listeners.add(listener);
  }

  toggle(): Promise<void> {
    return this.on ? this.leave() : this.enter();
  }

  /** Turns the mode on (pausing the animation, opening the panel), at `point` if given. */
  async enter(point: Fraction | null = null): Promise<void> {
    if (!this.on) {
      const { animate } = this.app.getState();
      this.resumeOnLeave = animate;
      this.foldOnLeave = this.elements.settingsPanel.hidden;
      this.elements.showPanel(true);
      this.elements.section.hidden = false;
      this.elements.button.setAttribute('aria-pressed', 'true');
      this.panel.prompt();
      if (animate) await this.app.set({ animate: '0' });
      this.on = true;
      // The section opens at the top of the panel: in view at once, beside or under the picture.
      this.elements.settingsPanel.scrollTo(0, 0);
    }
    if (point) this.pick(point);
    else this.changed();
  }

  /** Turns the mode off: the panel section closes, the animation resumes if it was playing. */
  async leave(resume = true): Promise<void> {
    if (!this.on) return;
    this.on = false;
    this.point = null;
    this.crosshairPoint = null;
    this.latest += 1;
    // Focus inside the closing section (its Close button) goes back to the button that opened it.
    if (this.elements.section.contains(document.activeElement)) this.elements.button.focus();
    this.elements.section.hidden = true;
    this.elements.section.removeAttribute('aria-busy');
    this.elements.button.setAttribute('aria-pressed', 'false');
    this.panel.clearNotice();
    if (this.foldOnLeave) this.elements.showPanel(false);
    this.changed();
    if (resume && this.resumeOnLeave && !this.app.getState().animate) await this.app.set({ animate: '1' });
  }

  /** A tap at client coordinates (x, y). */
  tapAt(x: number, y: number): void {
    const box = this.elements.canvas.getBoundingClientRect();
    if (box.width === 0 || box.height === 0) return;
    const { width, height } = this.app.scene.drawingSize;
    const pixel = pixelAt([(x - box.left) / box.width, (y - box.top) / box.height], width, height);
    this.crosshairPoint = fractionOf(pixel, width, height);
    this.pick(this.crosshairPoint);
  }

  /** Moves the keyboard crosshair by (dx, dy) steps, within the canvas. */
  moveCrosshair(dx: number, dy: number, far: boolean): void {
    const { width, height } = this.app.scene.drawingSize;
    const perCss = width / Math.max(1, this.elements.canvas.clientWidth);
    const step = Math.max(1, Math.round((far ? CROSSHAIR_FAR_STEP : CROSSHAIR_STEP) * perCss));
    const [x, y] = this.crosshair();
    const clamp = (v: number, size: number) => Math.min(size - 1, Math.max(0, v));
    const moved: [number, number] = [clamp(x + dx * step, width), clamp(y + dy * step, height)];
    this.crosshairPoint = fractionOf(moved, width, height);
    this.place();
  }

  inspectCrosshair(): void {
    const { width, height } = this.app.scene.drawingSize;
    this.pick(fractionOf(this.crosshair(), width, height));
  }

  /** The crosshair's pixel: where it was moved, else the inspected point, else the centre. */
  private crosshair(): [number, number] {
    const { width, height } = this.app.scene.drawingSize;
    return pixelAt(this.crosshairPoint ?? this.point ?? [0.5, 0.5], width, height);
  }

  private pick(point: Fraction): void {
    this.point = point;
    this.changed();
    this.refresh();
  }

  private changed(): void {
    this.elements.canvas.classList.toggle('inspecting', this.on);
    this.place();
    for (const listener of this.listeners) listener();
  }

  /** Inspects the point again at the next frame (one inspection for a burst of changes). */
  private refresh(): void {
    if (!this.point || this.queued) return;
    this.queued = true;
    this.elements.section.setAttribute('aria-busy', 'true');
    requestAnimationFrame(() => {
      this.queued = false;
      void this.inspectPoint();
    });
  }

  private async inspectPoint(): Promise<void> {
    const point = this.point;
    if (!this.on || !point) return;
    const request = ++this.latest;
    const { width, height } = this.app.scene.drawingSize;
    const [x, y] = pixelAt(point, width, height);
    try {
      const inspection = await this.app.scene.inspect(x, y);
      if (request !== this.latest || !this.on) return;
      this.panel.render(inspection, [width, height], this.app.getState().minorRadius);
      this.elements.section.setAttribute('aria-busy', 'false');
    } catch (error) {
      if (request === this.latest) this.elements.section.setAttribute('aria-busy', 'false');
      this.report(error);
    }
  }

  /** Puts the marker on the inspected point and the crosshair on its pixel (CSS pixels). */
  private place(): void {
    const { canvas, marker, crosshair } = this.elements;
    const at = (element: HTMLElement, fraction: Fraction | null) => {
      element.hidden = fraction === null;
      if (!fraction) return;
      element.style.left = `${canvas.offsetLeft + fraction[0] * canvas.clientWidth}px`;
      element.style.top = `${canvas.offsetTop + fraction[1] * canvas.clientHeight}px`;
    };
    at(marker, this.on ? this.point : null);
    const keyboard = this.on && document.activeElement === canvas;
    at(crosshair, keyboard ? (this.crosshairPoint ?? this.point ?? [0.5, 0.5]) : null);
  }
}

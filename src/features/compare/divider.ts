// The split picture's divider: a DOM line over the canvas at `split · width` and a handle that
// drags it (mouse, pen or touch, through pointer events) or moves it with the keyboard (a focusable
// role=slider: arrows by 1 %, Shift or Page keys by 10 %, Home and End). Never drawn into the
// canvas's pixels. With a fixed drawing buffer (`size`) nothing may cover the canvas: the line
// hides and the handle sits in the band below the canvas, pointing up at the split.

import type { SceneState } from '../../scene/state';

export interface DividerApp {
  getState(): SceneState;
  set(params: Record<string, string>): Promise<void>;
}

/** Keyboard steps, as fractions of the width. */
const STEP = 0.01;
const FAR_STEP = 0.1;

/** The split as a URL carries it: four decimals, a tenth of a pixel on a 1000-pixel canvas. */
export const roundSplit = (split: number): number => Math.round(Math.min(1, Math.max(0, split)) * 1e4) / 1e4;

/** Where a key moves the split from `split`; null for a key the divider does not take. */
export function keyedSplit(key: string, shift: boolean, split: number): number | null {
  const step = shift ? FAR_STEP : STEP;
  switch (key) {
    case 'ArrowLeft':
    case 'ArrowDown':
      return roundSplit(split - step);
    case 'ArrowRight':
    case 'ArrowUp':
      return roundSplit(split + step);
    case 'PageDown':
      return roundSplit(split - FAR_STEP);
    case 'PageUp':
      return roundSplit(split + FAR_STEP);
    case 'Home':
      return 0;
    case 'End':
      return 1;
    default:
      return null;
  }
}

/** The slider's words: where the divider stands and which solver is on which side. */
export const splitWords = (split: number): string =>
  `${(split * 100).toFixed(1)} % of the width: classic solver to the left, robust to the right`;

export class Divider {
  readonly line = document.createElement('div');
  readonly handle = document.createElement('div');
  private dragging: number | null = null;

  constructor(
    private readonly app: DividerApp,
    private readonly canvas: HTMLCanvasElement,
    viewport: HTMLElement,
    private readonly report: (error: unknown) => void,
  ) {
    this.line.className = 'compare-line';
    this.line.setAttribute('aria-hidden', 'true');
    const handle = this.handle;
    handle.className = 'compare-handle';
    handle.tabIndex = 0;
    handle.setAttribute('role', 'slider');
    handle.setAttribute('aria-label', 'Divider between the classic and the robust solver');
    handle.setAttribute('aria-orientation', 'horizontal');
    handle.setAttribute('aria-valuemin', '0');
    handle.setAttribute('aria-valuemax', '100');
    viewport.append(this.line, handle);
    handle.addEventListener('pointerdown', (event) => this.grab(event));
    handle.addEventListener('pointermove', (event) => this.drag(event));
    const release = (event: PointerEvent) => {
      if (event.pointerId === this.dragging) this.dragging = null;
    };
    handle.addEventListener('pointerup', release);
    handle.addEventListener('pointercancel', release);
    handle.addEventListener('keydown', (event) => {
      const next = keyedSplit(event.key, event.shiftKey, this.app.getState().split);
      if (next === null) return;
      event.preventDefault();
      event.stopPropagation();
      this.moveTo(next);
    });
    new ResizeObserver(() => this.place(this.app.getState())).observe(canvas);
  }

  /** Shows the divider where `state` puts it, or hides it without compare mode. */
  place(state: SceneState): void {
    const on = state.compare;
    const fixed = state.size !== null;
    this.line.hidden = !on || fixed;
    this.handle.hidden = !on;
    if (!on) return;
    const { canvas } = this;
    const x = canvas.offsetLeft + state.split * canvas.clientWidth;
    this.line.style.left = `${x}px`;
    this.line.style.top = `${canvas.offsetTop}px`;
    this.line.style.height = `${canvas.clientHeight}px`;
    this.handle.style.left = `${x}px`;
    this.handle.classList.toggle('below', fixed);
    // Over the picture's middle, or (a fixed canvas) just below its bottom edge: offsetTop is
    // rounded, so a gap of 2 px keeps it off a canvas placed at a fraction of a pixel.
    this.handle.style.top = fixed
      ? `${canvas.offsetTop + canvas.clientHeight + 2}px`
      : `${canvas.offsetTop + canvas.clientHeight / 2}px`;
    this.handle.setAttribute('aria-valuenow', (state.split * 100).toFixed(1));
    this.handle.setAttribute('aria-valuetext', splitWords(state.split));
  }

  private grab(event: PointerEvent): void {
    if (event.button !== 0) return;
    event.preventDefault();
    this.dragging = event.pointerId;
    this.handle.setPointerCapture(event.pointerId);
    this.handle.focus({ preventScroll: true });
  }

  private drag(event: PointerEvent): void {
    if (event.pointerId !== this.dragging) return;
    const box = this.canvas.getBoundingClientRect();
    if (box.width <= 0) return;
    this.moveTo(roundSplit((event.clientX - box.left) / box.width));
  }

  private moveTo(split: number): void {
    if (split === this.app.getState().split) return;
    this.app.set({ split: String(split) }).catch(this.report);
  }
}

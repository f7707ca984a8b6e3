// Drawing-buffer size of the canvas: exactly `size=WxH` when given (CSS size W/dpr × H/dpr),
// otherwise the canvas's box in device pixels, followed through a ResizeObserver and capped so
// that very large or high-DPR screens stay real-time. That is the still picture's size; while the
// picture moves the loop may present a smaller buffer (`present`), which the compositor stretches
// over the same box. A fixed size is never presented smaller.

import type { CanvasSize } from '../scene/state';

/** Pixel budget of a filled canvas: about 2560×1440. */
export const MAX_FILL_PIXELS = 2560 * 1440;

/** Scales `size` down uniformly to fit the budget and the per-side limit. */
export function capSize(size: CanvasSize, maxSide: number, maxPixels = MAX_FILL_PIXELS): CanvasSize {
  const byPixels = Math.sqrt(maxPixels / (size.width * size.height));
  const bySide = maxSide / Math.max(size.width, size.height);
  const factor = Math.min(1, byPixels, bySide);
  return {
    width: Math.max(1, Math.floor(size.width * factor)),
    height: Math.max(1, Math.floor(size.height * factor)),
  };
}

export class CanvasSizer {
  private observer: ResizeObserver | null = null;
  private still: CanvasSize | null = null;
  private fixed = false;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly maxSide: number,
    private readonly onResize: () => void,
  ) {}

  /** Fixes the drawing buffer to `size`, or (null) fills the canvas's area. */
  apply(size: CanvasSize | null): void {
    this.observer?.disconnect();
    this.observer = null;
    this.fixed = size !== null;
    if (size) {
      const dpr = window.devicePixelRatio || 1;
      this.canvas.classList.add('fixed-size');
      this.canvas.style.width = `${size.width / dpr}px`;
      this.canvas.style.height = `${size.height / dpr}px`;
      this.resize(size);
      return;
    }
    this.canvas.classList.remove('fixed-size');
    this.canvas.style.width = '';
    this.canvas.style.height = '';
    this.observer = new ResizeObserver((entries) => {
      const entry = entries[entries.length - 1];
      if (entry) this.resize(capSize(devicePixels(entry), this.maxSide));
    });
    try {
      this.observer.observe(this.canvas, { box: 'device-pixel-content-box' });
    } catch {
      this.observer.observe(this.canvas);
    }
  }

  /** The drawing buffer of a still picture (the canvas's, before the first sizing). */
  get stillSize(): CanvasSize {
    return this.still ?? { width: this.canvas.width, height: this.canvas.height };
  }

  /** The buffer presented at `scale` of the still size per axis (1: the still size; a fixed size stays). */
  presentedSize(scale: number): CanvasSize {
    const { width, height } = this.stillSize;
    const factor = this.fixed ? 1 : Math.min(1, scale);
    return { width: Math.max(1, Math.round(width * factor)), height: Math.max(1, Math.round(height * factor)) };
  }

  /** Presents the buffer at `scale` of the still size per axis (see presentedSize). */
  present(scale: number): void {
    const presented = this.presentedSize(scale);
    if (this.canvas.width === presented.width && this.canvas.height === presented.height) return;
    this.canvas.width = presented.width;
    this.canvas.height = presented.height;
  }

  private resize(size: CanvasSize): void {
    this.still = size;
    if (this.canvas.width === size.width && this.canvas.height === size.height) return;
    this.canvas.width = size.width;
    this.canvas.height = size.height;
    this.onResize();
  }
}

/**
 * The canvas box in device pixels: devicePixelContentBoxSize where it agrees with the CSS box
 * times devicePixelRatio (it is exact for fractional ratios), else the CSS box times the ratio
 * (emulated ratios, as in headless tests, leave devicePixelContentBoxSize at CSS pixels).
 */
function devicePixels(entry: ResizeObserverEntry): CanvasSize {
  const dpr = window.devicePixelRatio || 1;
  const css = { width: entry.contentRect.width * dpr, height: entry.contentRect.height * dpr };
  const box = entry.devicePixelContentBoxSize?.[0];
  const agrees = box && Math.abs(box.inlineSize - css.width) <= 1 && Math.abs(box.blockSize - css.height) <= 1;
  if (box && agrees) return { width: Math.max(1, box.inlineSize), height: Math.max(1, box.blockSize) };
  return { width: Math.max(1, Math.round(css.width)), height: Math.max(1, Math.round(css.height)) };
}

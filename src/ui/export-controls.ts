// Save the picture as PNG: at the canvas size or a larger one, rendered off screen by the app
// (within the device's limits), with a progress bar when it takes more than a moment.

import type { Pixels } from '../gpu/canvas-readback';
import { fillOptions } from './select-options';

export interface ExportApp {
  readonly maxImageSize: number;
  renderImage(width: number, height: number, onProgress: (fraction: number) => void): Promise<Pixels>;
}

export interface ExportElements {
  readonly size: HTMLSelectElement;
  readonly save: HTMLButtonElement;
  readonly progress: HTMLProgressElement;
  readonly status: HTMLElement;
}

const SIZES: readonly [string, number, number][] = [
  ['1920 × 1080', 1920, 1080],
  ['2560 × 1440', 2560, 1440],
  ['3840 × 2160', 3840, 2160],
  ['7680 × 4320', 7680, 4320],
];
/** Show progress only for exports slower than this. */
const PROGRESS_AFTER_MS = 300;

/** PNG bytes of RGBA pixels, through an offscreen 2D canvas. */
export async function encodePng(pixels: Pixels): Promise<Blob> {
  const canvas = new OffscreenCanvas(pixels.width, pixels.height);
  const context = canvas.getContext('2d');
  if (!context) throw new Error('No 2D canvas to encode the PNG.');
  context.putImageData(new ImageData(new Uint8ClampedArray(pixels.data), pixels.width, pixels.height), 0, 0);
  return canvas.convertToBlob({ type: 'image/png' });
}

export function fillExportSizes(select: HTMLSelectElement, maxSize: number): void {
  const fitting = SIZES.filter(([, w, h]) => Math.max(w, h) <= maxSize).map(([label, w, h]) => ({
    value: `${w}x${h}`,
    label,
  }));
  fillOptions(select, [{ value: 'canvas', label: 'Canvas size' }, ...fitting]);
}

export function bindExport(
  canvas: HTMLCanvasElement,
  elements: ExportElements,
  app: ExportApp,
  report: (error: unknown) => void,
): void {
  const { size, save, progress, status } = elements;
  const saveNow = async (): Promise<void> => {
    const [width, height] = size.value === 'canvas' ? [canvas.width, canvas.height] : size.value.split('x').map(Number);
    if (!width || !height) return;
    save.disabled = true;
    const started = performance.now();
    const shown = setTimeout(() => {
      progress.hidden = false;
      status.textContent = `Rendering ${width} × ${height}…`;
    }, PROGRESS_AFTER_MS);
    try {
      const pixels = await app.renderImage(width, height, (fraction) => {
        progress.value = fraction;
        if (!progress.hidden) status.textContent = `Rendering ${width} × ${height}… ${Math.round(fraction * 100)} %`;
      });
      const link = document.createElement('a');
      link.href = URL.createObjectURL(await encodePng(pixels));
      link.download = `torus-${width}x${height}.png`;
      link.click();
      setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
      status.textContent = `Saved ${link.download} (${((performance.now() - started) / 1000).toFixed(1)} s).`;
    } catch (error) {
      status.textContent = '';
      report(error);
    } finally {
      clearTimeout(shown);
      progress.hidden = true;
      save.disabled = false;
    }
  };
  save.addEventListener('click', () => void saveNow());
}

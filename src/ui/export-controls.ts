// Save the picture as PNG: at the canvas size or a larger one, rendered off screen by the app
// (within the device's limits), with a progress bar in a slot kept for it beside the button (so
// nothing moves when it shows) and the news in the notice area.

import type { Pixels } from '../gpu/canvas-readback';
import type { Notices } from './notices';
import { fillOptions } from './select-options';

export interface ExportApp {
  readonly maxImageSize: number;
  /** The still picture's drawing buffer (a moving one may be presented smaller). */
  readonly drawingSize: { readonly width: number; readonly height: number };
  renderImage(width: number, height: number, onProgress: (fraction: number) => void): Promise<Pixels>;
}

export interface ExportElements {
  readonly size: HTMLSelectElement;
  readonly save: HTMLButtonElement;
  readonly progress: HTMLProgressElement;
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

/** The sizes this device can render; the choice stays where it still can be made. */
export function fillExportSizes(select: HTMLSelectElement, maxSize: number): void {
  const chosen = select.value;
  const fitting = SIZES.filter(([, w, h]) => Math.max(w, h) <= maxSize).map(([label, w, h]) => ({
    value: `${w}x${h}`,
    label,
  }));
  fillOptions(select, [{ value: 'canvas', label: 'Canvas size' }, ...fitting]);
  if (fitting.some(({ value }) => value === chosen)) select.value = chosen;
}

export function bindExport(elements: ExportElements, app: ExportApp, notices: Notices): void {
  const { size, save, progress } = elements;
  const saveNow = async (): Promise<void> => {
    const [width, height] =
      size.value === 'canvas' ? [app.drawingSize.width, app.drawingSize.height] : size.value.split('x').map(Number);
    if (!width || !height) return;
    save.disabled = true;
    const started = performance.now();
    const rendering = `Rendering ${width} × ${height}…`;
    let notice: ReturnType<Notices['show']> | null = null;
    const shown = setTimeout(() => {
      progress.hidden = false;
      notice = notices.show(rendering, { key: 'export', kind: 'progress' });
    }, PROGRESS_AFTER_MS);
    try {
      const pixels = await app.renderImage(width, height, (fraction) => {
        progress.value = fraction;
        notice?.update(`${rendering} ${Math.round(fraction * 100)} %`);
      });
      const link = document.createElement('a');
      link.href = URL.createObjectURL(await encodePng(pixels));
      link.download = `torus-${width}x${height}.png`;
      link.click();
      setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
      const seconds = ((performance.now() - started) / 1000).toFixed(1);
      notices.show(`Saved ${link.download} (${seconds} s).`, { key: 'export', kind: 'news' });
    } catch (error) {
      const why = error instanceof Error ? error.message : String(error);
      notices.show(`The picture could not be saved: ${why}`, { key: 'export' });
    } finally {
      clearTimeout(shown);
      progress.hidden = true;
      save.disabled = false;
    }
  };
  save.addEventListener('click', () => void saveNow());
}

// The texture of the pattern on show, loaded through the pattern library. A pattern that cannot be
// loaded shows the session's placeholder, and an image scaled down to fit the device is said so:
// both are notices about `pattern`, and the app keeps running. Of loads that overlap, only the one
// asked for last is shown.

import type { GpuSession } from '../gpu/gpu-session';
import type { Filter } from '../scene/state';
import type { PatternLibrary } from './pattern-library';

export class ShownPattern {
  /** The texture on show: null before the first load and after a device loss. */
  texture: GPUTexture | null = null;
  private request = 0;

  constructor(
    private readonly patterns: PatternLibrary,
    private readonly notify: (message: string) => void,
  ) {}

  /** Loads pattern `name` (or the placeholder) and shows it with the filter in use once it is ready. */
  async show(gpu: GpuSession, name: string, filter: () => Filter): Promise<void> {
    const request = ++this.request;
    let texture = gpu.fallback;
    try {
      const image = await this.patterns.texture(gpu.uploader, name);
      if (image.downscaledFrom) {
        const { width, height } = image.downscaledFrom;
        this.notify(
          `The image was ${width}×${height}, larger than this GPU allows (${gpu.maxTextureSize}); it was scaled down to fit.`,
        );
      }
      texture = image.texture;
    } catch (error) {
      this.notify(`The ${name} pattern could not be loaded (${(error as Error).message}); showing a placeholder.`);
    }
    if (request !== this.request) return;
    gpu.renderer.prepareTexture(texture, filter());
    this.texture = texture;
  }
}

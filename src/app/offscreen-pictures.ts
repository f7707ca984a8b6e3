// Pictures rendered off screen at a size of their own (exports, the frames of a video): a state at
// an animated time, band by band into a target, read back whole. The camera is the one on screen,
// made explicit, and the canvas size plays no part.

import type { Pixels } from '../gpu/canvas-readback';
import type { GpuSession, OffscreenTarget } from '../gpu/gpu-session';
import { framePlan } from '../scene/frame-values';
import { shaderVariant } from '../scene/shader-variant';
import type { SceneState } from '../scene/state';

/** Pictures of one moment's settings at chosen animated times (the frames of a video). */
export interface ImageSeries {
  /** The picture at animated time `seconds`. */
  renderAt(seconds: number): Promise<Pixels>;
  /** Frees the series' GPU target once the pictures before it are done. */
  close(): Promise<void>;
}

/** Throws unless width×height is a picture this GPU renders: whole sides of 1 to `limit` pixels. */
export function checkPictureSize(width: number, height: number, limit: number): void {
  if (![width, height].every((side) => Number.isInteger(side) && side >= 1 && side <= limit)) {
    throw new RangeError(`${width} × ${height} is outside what this GPU renders: 1 to ${limit} pixels a side.`);
  }
}

/** `state` at animated time `seconds` as a width×height picture, in `target` if one is kept. */
export async function renderPicture(
  gpu: GpuSession,
  scene: { readonly state: SceneState; readonly texture: GPUTexture; readonly seconds: number },
  size: { readonly width: number; readonly height: number },
  options: { onProgress?: (fraction: number) => void; target?: OffscreenTarget } = {},
): Promise<Pixels> {
  const { state, texture, seconds } = scene;
  const { width, height } = size;
  await gpu.renderer.preparePipeline(shaderVariant(state));
  const plan = framePlan(state, seconds, width, height);
  return gpu.renderOffscreen(
    width,
    height,
    (encoder, output, area) => gpu.renderer.encode(encoder, output, plan, texture, { area }),
    options.onProgress ?? (() => undefined),
    options.target,
  );
}

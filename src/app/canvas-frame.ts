// One frame of the scene into the canvas. A moving loop frame whose surface stands where the last
// anti-aliased frame found it (a torus spun about its own axis, the camera still) is reshaded on
// that frame's distances at full size; another traces a scaled picture and defers anti-aliasing
// where its quality says so, if those pipelines are ready (else it is drawn at full quality). The
// result says whether the picture is the full-quality one.

import type { FrameResult, GpuSession } from '../gpu/gpu-session';
import { framePlan, type FramePlan } from '../scene/frame-values';
import { shaderVariant, variantKey, withoutAntialiasing } from '../scene/shader-variant';
import type { SceneState } from '../scene/state';
import { FULL_QUALITY, type LoopQuality } from './quality-controller';

/** What a reshaded frame is drawn at: every pixel, one ray each. */
const RESHADED: LoopQuality = { scale: 1, antialias: false };

export interface RenderedFrame extends FrameResult {
  readonly quality: LoopQuality;
  /** The picture is the full-quality one (what frame() and a fresh load draw). */
  readonly full: boolean;
  /** It was shaded on an earlier frame's distances (its cost says nothing of `quality`'s). */
  readonly reused: boolean;
}

/** What one canvas frame shows: the state at animated time `seconds`, with `texture`. */
export interface CanvasScene {
  readonly state: SceneState;
  readonly seconds: number;
  readonly canvas: HTMLCanvasElement;
  readonly texture: GPUTexture;
}

/** Draws `scene` into the canvas at `quality`; `timed` asks for its GPU time, `readPixels` for its picture. */
export async function drawCanvasFrame(
  gpu: GpuSession,
  scene: CanvasScene,
  options: { readPixels: boolean; timed: boolean; quality: LoopQuality; moving: boolean },
): Promise<RenderedFrame> {
  const { state, canvas, texture } = scene;
  const full = shaderVariant(state);
  const reduced = withoutAntialiasing(full);
  if (options.moving) {
    const still: FramePlan = { ...framePlan(state, scene.seconds, canvas.width, canvas.height), variant: reduced };
    if (gpu.renderer.canReshade(still, canvas.width, canvas.height)) {
      const frame = await gpu.submit(
        (encoder, output, timestamps) => gpu.renderer.encodeReshade(encoder, output, still, texture, timestamps),
        { readPixels: options.readPixels, timed: options.timed },
      );
      return { ...frame, quality: RESHADED, full: false, reused: true };
    }
  }
  const quality = options.quality.antialias || gpu.renderer.isReady(reduced) ? options.quality : FULL_QUALITY;
  const plan = framePlan(state, scene.seconds, canvas.width, canvas.height, quality.scale);
  const drawn: FramePlan = quality.antialias ? plan : { ...plan, variant: reduced };
  const frame = await gpu.submit(
    (encoder, output, timestamps) => gpu.renderer.encode(encoder, output, drawn, texture, { timestamps }),
    { readPixels: options.readPixels, timed: options.timed },
  );
  const isFull = quality.scale >= 1 && variantKey(drawn.variant) === variantKey(full);
  return { ...frame, quality, full: isFull, reused: false };
}

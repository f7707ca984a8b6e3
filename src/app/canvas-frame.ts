// One frame of the scene into the canvas. A moving loop frame whose surface stands where the last
// anti-aliased frame of that size found it (a torus spun about its own axis, the camera still) is
// reshaded on that frame's distances; where the surface has stopped moving but nothing holds its
// distances (a drag has just ended), one full-quality frame is drawn to hold them; another traces
// a scaled picture and defers anti-aliasing where its quality says so, if those pipelines are
// ready (else it is drawn at full quality). The result says whether the picture is the
// full-quality one.

import type { FrameResult, GpuSession } from '../gpu/gpu-session';
import { framePlan, type FramePlan } from '../scene/frame-values';
import { shaderVariant, variantKey, withoutAntialiasing } from '../scene/shader-variant';
import type { SceneState } from '../scene/state';
import { FULL_QUALITY, type LoopQuality } from './quality-controller';

/**
 * How a moving frame reuses the surface's place on screen: `reshade` `plan` (drawn at full scale)
 * on the distances held for its geometry, or `hold` them by drawing the frame at full quality (see
 * TorusRenderer.canReshade).
 */
export type SurfaceReuse = { readonly kind: 'reshade'; readonly plan: FramePlan } | { readonly kind: 'hold' } | null;

/** What a reshaded frame is drawn at: every pixel, one ray each. */
const RESHADED: LoopQuality = { scale: 1, antialias: false };

export interface RenderedFrame extends FrameResult {
  readonly quality: LoopQuality;
  /** The picture is the full-quality one (what frame() and a fresh load draw). */
  readonly full: boolean;
  /**
   * It was shaded on an earlier frame's distances, or drawn to hold them for the frames after it:
   * its cost says nothing of `quality`'s.
   */
  readonly reused: boolean;
}

/** What one canvas frame shows: the state at animated time `seconds`, with `texture`. */
export interface CanvasScene {
  readonly state: SceneState;
  readonly seconds: number;
  readonly canvas: HTMLCanvasElement;
  readonly texture: GPUTexture;
}

/**
 * Draws `scene` into the canvas at `quality`, or as `reuse` says; `timed` asks for its GPU time,
 * `readPixels` for its picture.
 */
export async function drawCanvasFrame(
  gpu: GpuSession,
  scene: CanvasScene,
  options: { readPixels: boolean; timed: boolean; quality: LoopQuality; reuse: SurfaceReuse },
): Promise<RenderedFrame> {
  const { state, canvas, texture } = scene;
  const full = shaderVariant(state);
  const reduced = withoutAntialiasing(full);
  const submitOptions = { readPixels: options.readPixels, timed: options.timed };
  if (options.reuse?.kind === 'reshade') {
    const { plan } = options.reuse;
    const frame = await gpu.submit(
      (encoder, output, timestamps) => gpu.renderer.encodeReshade(encoder, output, plan, texture, timestamps),
      submitOptions,
    );
    return { ...frame, quality: RESHADED, full: false, reused: true };
  }
  const quality =
    options.reuse?.kind === 'hold' || !(options.quality.antialias || gpu.renderer.isReady(reduced))
      ? FULL_QUALITY
      : options.quality;
  const plan = framePlan(state, scene.seconds, canvas.width, canvas.height, quality.scale);
  const drawn: FramePlan = quality.antialias ? plan : { ...plan, variant: reduced };
  const frame = await gpu.submit(
    (encoder, output, timestamps) => gpu.renderer.encode(encoder, output, drawn, texture, { timestamps }),
    submitOptions,
  );
  const isFull = quality.scale >= 1 && variantKey(drawn.variant) === variantKey(full);
  return { ...frame, quality, full: isFull, reused: options.reuse?.kind === 'hold' };
}

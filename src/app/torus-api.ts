// window.torusApp, the script API of the scene contract (docs/scene-contract.md), for tests,
// benchmarks and anyone driving the app from the console.

import type { Pixels } from '../gpu/canvas-readback';
import type { ShaderPart } from '../gpu/shader-source';
import type { SolverBenchResult } from '../gpu/solver-bench';
import { frameValues } from '../scene/frame-values';
import { formatState } from '../scene/params';
import { shaderVariant, type ShaderVariant } from '../scene/shader-variant';
import type { Solver } from '../scene/state';
import type { RayInspection } from './ray-inspection';
import type { TorusApp } from './torus-app';

export interface TorusAppApi {
  /** Resolves after the first frame's GPU work; rejects (and says so in the page) without WebGPU. */
  readonly ready: Promise<void>;
  set(params: Readonly<Record<string, unknown>>): Promise<void>;
  frame(): Promise<number>;
  pixels(): Promise<Pixels>;
  state(): Record<string, string>;
  /** Everything about the ray through drawing-buffer pixel (x, y): docs/scene-contract.md. */
  inspect(x: number, y: number): Promise<RayInspection>;
  readonly debug: {
    /** Frames submitted to the GPU since the page loaded. */
    frameCount(): number;
    /** No frame scheduled, no GPU task queued, no device rebuild: what tests wait for before idling. */
    idle(): boolean;
    /** The render scale and anti-aliasing the animation loop drew its last frame with. */
    loopQuality(): { scale: number; antialias: boolean };
    /**
     * Arms a copy of the next frame the animation loop shows and resolves with it: RGBA8 bytes at
     * the drawing buffer's size (stretched as shown where it was traced smaller), and the state,
     * pose included, it was drawn for (opened paused, it gives that pose's full-quality picture).
     */
    loopFrame(): Promise<Pixels & { state: Record<string, string> }>;
    /**
     * Draws the benchmark peer, a plain page's classic solve and Lambert light over the whole
     * canvas with the current camera; its GPU milliseconds.
     */
    peerFrame(): Promise<number>;
    /** Draws a pass that only clears the canvas (the floor of any frame); its GPU milliseconds. */
    trivialFrame(): Promise<number>;
    /**
     * Intersects every pixel ray of the current camera at width×height with one solver, alone;
     * with `results`, also each ray's world distance (-1 a miss) and whether the march decided it.
     */
    benchSolver(
      width: number,
      height: number,
      solver: Solver,
      options?: { results?: boolean },
    ): Promise<SolverBenchReport>;
    /** Loses the GPU device as a reset would; resolves once the app has recovered. */
    loseDevice(): Promise<void>;
    /** Compiles WGSL files as the app does; the errors with file and line. */
    shaderErrors(parts: readonly ShaderPart[]): Promise<readonly string[]>;
    /**
     * Builds the torus pipelines of each variant as a state needing it would, drawing nothing: a
     * shaded variant without anti-aliasing (what the loop draws while moving) its reshade one too.
     * Rejects with the first pipeline that does not build.
     */
    buildVariants(variants: readonly ShaderVariant[]): Promise<void>;
  };
}

export interface SolverBenchReport extends Omit<SolverBenchResult, 'results'> {
  /** Per ray: [distance, 1 if the march decided it else 0], flattened. */
  readonly results: number[] | null;
}

declare global {
  interface Window {
    torusApp: TorusAppApi;
  }
}

export function createTorusApi(app: TorusApp, ready: Promise<void>): TorusAppApi {
  const settled = ready.catch(() => undefined);
  return {
    ready,
    async set(params) {
      await settled;
      return app.set(params);
    },
    async frame() {
      await ready;
      return app.frame();
    },
    async pixels() {
      await ready;
      return app.pixels();
    },
    state: () => formatState(app.stillState({ explicitEye: true })),
    async inspect(x, y) {
      await ready;
      return app.inspect(x, y);
    },
    debug: {
      frameCount: () => app.frameCount,
      idle: () => app.idle,
      loopQuality: () => ({ ...app.loopQuality }),
      loopFrame: async () => {
        await ready;
        const { pixels, state } = await app.loopFrame();
        return { ...pixels, state: formatState(state) };
      },
      peerFrame: async () => {
        await ready;
        return app.withGpu((gpu, state, seconds, canvas) =>
          gpu.diagnostics.peerFrame(frameValues(state, seconds, canvas.width, canvas.height)),
        );
      },
      trivialFrame: async () => {
        await ready;
        return app.withGpu((gpu) => gpu.diagnostics.trivialFrame());
      },
      benchSolver: async (width, height, solver, options = {}) => {
        await ready;
        const result = await app.withGpu((gpu, state, seconds) =>
          gpu.diagnostics.benchSolver(
            frameValues(state, seconds, width, height),
            solver,
            shaderVariant(state),
            options.results ?? false,
          ),
        );
        return { ...result, results: result.results ? Array.from(result.results) : null };
      },
      loseDevice: async () => {
        await ready;
        return app.simulateDeviceLoss();
      },
      shaderErrors: async (parts) => {
        await ready;
        return app.withGpu((gpu) => gpu.diagnostics.shaderErrors(parts));
      },
      buildVariants: async (variants) => {
        await ready;
        return app.withGpu(async (gpu) => {
          for (const variant of variants) {
            await gpu.renderer.preparePipeline(variant);
            if (variant.view === 'shaded' && !variant.aa) await gpu.renderer.prepareReshade(variant);
          }
        });
      },
    },
  };
}

// window.torusApp, the script API of the scene contract (docs/scene-contract.md), for tests,
// benchmarks and anyone driving the app from the console.

import type { Pixels } from '../gpu/canvas-readback';
import type { ShaderPart } from '../gpu/shader-source';
import type { SolverBenchResult } from '../features/diagnostics/index';
import { loadDiagnostics } from './feature-registry';
import { frameValues } from '../scene/frame-values';
import { formatState } from '../scene/params';
import { shaderVariant, type ShaderVariant } from '../scene/shader-variant';
import type { Solver } from '../scene/state';
import type { RayInspection } from '../features/inspector/index';
import type { TorusApp } from './torus-app';

/**
 * Each member is the one of the same name on TorusApp, GpuScene or Diagnostics (`loseDevice` is
 * GpuScene's `simulateDeviceLoss`), described there; here only what this layer adds: waiting for
 * the first frame, and the state as URL text.
 */
export interface TorusAppApi {
  /** Resolves after the first frame's GPU work; rejects (and says so in the page) without WebGPU. */
  readonly ready: Promise<void>;
  set(params: Readonly<Record<string, unknown>>): Promise<void>;
  frame(): Promise<number>;
  pixels(): Promise<Pixels>;
  /** TorusApp.stillState with the camera as shown, as the URL's names and value strings. */
  state(): Record<string, string>;
  inspect(x: number, y: number): Promise<RayInspection>;
  readonly debug: {
    frameCount(): number;
    idle(): boolean;
    /** Whether building ahead (app/build-ahead.ts) has something left to build for the state on show. */
    buildingAhead(): boolean;
    loopQuality(): { scale: number; antialias: boolean };
    /** TorusApp.loopFrame, its state as URL text. */
    loopFrame(): Promise<Pixels & { state: Record<string, string> }>;
    peerFrame(): Promise<number>;
    trivialFrame(): Promise<number>;
    benchSolver(
      width: number,
      height: number,
      solver: Solver,
      options?: { results?: boolean },
    ): Promise<SolverBenchReport>;
    loseDevice(): Promise<void>;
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
  // The diagnostics' code, once the first frame is drawn.
  const diagnostics = () => ready.then(loadDiagnostics);
  return {
    ready,
    async set(params) {
      await settled;
      return app.set(params);
    },
    async frame() {
      await ready;
      return app.scene.frame();
    },
    async pixels() {
      await ready;
      return app.scene.pixels();
    },
    state: () => formatState(app.stillState({ explicitEye: true })),
    async inspect(x, y) {
      await ready;
      return app.scene.inspect(x, y);
    },
    debug: {
      frameCount: () => app.scene.frameCount,
      idle: () => app.scene.idle,
      buildingAhead: () => app.scene.buildingAhead,
      loopQuality: () => ({ ...app.scene.loopQuality }),
      loopFrame: async () => {
        await ready;
        const { pixels, state } = await app.loopFrame();
        return { ...pixels, state: formatState(state) };
      },
      peerFrame: async () => {
        const { diagnosticsOf } = await diagnostics();
        return app.scene.withGpu((gpu, state, seconds, canvas) =>
          diagnosticsOf(gpu).peerFrame(frameValues(state, seconds, canvas.width, canvas.height)),
        );
      },
      trivialFrame: async () => {
        const { diagnosticsOf } = await diagnostics();
        return app.scene.withGpu((gpu) => diagnosticsOf(gpu).trivialFrame());
      },
      benchSolver: async (width, height, solver, options = {}) => {
        const { diagnosticsOf } = await diagnostics();
        const result = await app.scene.withGpu((gpu, state, seconds) =>
          diagnosticsOf(gpu).benchSolver(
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
        return app.scene.simulateDeviceLoss();
      },
      shaderErrors: async (parts) => {
        const { diagnosticsOf } = await diagnostics();
        return app.scene.withGpu((gpu) => diagnosticsOf(gpu).shaderErrors(parts), { onCanvas: false });
      },
      buildVariants: async (variants) => {
        await ready;
        return app.scene.withGpu(
          async (gpu) => {
            for (const variant of variants) {
              await gpu.renderer.preparePipeline(variant);
              if (variant.view === 'shaded' && !variant.aa) await gpu.renderer.prepareReshade(variant);
            }
          },
          { onCanvas: false },
        );
      },
    },
  };
}

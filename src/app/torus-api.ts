// window.torusApp, the script API of the scene contract (../shared/scene-contract.md), for tests,
// benchmarks and anyone driving the app from the console.

import type { Pixels } from '../gpu/canvas-readback';
import type { ShaderPart } from '../gpu/shader-source';
import type { SolverBenchResult } from '../gpu/solver-bench';
import { frameValues } from '../scene/frame-values';
import { shaderVariant } from '../scene/shader-variant';
import type { Solver } from '../scene/state';
import type { TorusApp } from './torus-app';

export interface TorusAppApi {
  /** Resolves after the first frame's GPU work; rejects (and says so in the page) without WebGPU. */
  readonly ready: Promise<void>;
  set(params: Readonly<Record<string, unknown>>): Promise<void>;
  frame(): Promise<number>;
  pixels(): Promise<Pixels>;
  state(): Record<string, string>;
  readonly debug: {
    /** Frames submitted to the GPU since the page loaded. */
    frameCount(): number;
    /** Draws the benchmark floor, a constant-colour full-screen pass; its GPU milliseconds. */
    floorFrame(): Promise<number>;
    /** Intersects every pixel ray of the current camera at width×height with one solver, alone. */
    benchSolver(width: number, height: number, solver: Solver): Promise<SolverBenchResult>;
    /** Loses the GPU device as a reset would; resolves once the app has recovered. */
    loseDevice(): Promise<void>;
    /** Compiles WGSL files as the app does; the errors with file and line. */
    shaderErrors(parts: readonly ShaderPart[]): Promise<readonly string[]>;
  };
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
    state: () => app.describe(),
    debug: {
      frameCount: () => app.frameCount,
      floorFrame: async () => {
        await ready;
        return app.withGpu((gpu) => gpu.floorFrame());
      },
      benchSolver: async (width, height, solver) => {
        await ready;
        return app.withGpu((gpu, state, seconds) =>
          gpu.benchSolver(frameValues(state, seconds, width, height), solver, shaderVariant(state).factoredField),
        );
      },
      loseDevice: async () => {
        await ready;
        return app.simulateDeviceLoss();
      },
      shaderErrors: async (parts) => {
        await ready;
        return app.withGpu((gpu) => gpu.shaderErrors(parts));
      },
    },
  };
}

// Benchmark and diagnostic passes, never part of a frame, each made on first use: the trivial pass
// (clearing alone: the floor of any frame), the peer (the plain classic-solver page's one pass), the solver alone in compute passes, and a shader check
// that compiles WGSL as the app does. The peer's and the solver bench's code load on first use.

import type { FrameValues } from '../scene/frame-values';
import type { SolverField } from '../scene/shader-variant';
import type { Solver } from '../scene/state';
import { passTimestamps, type FrameTimestamps } from './frame-timer';
import type { GpuContext } from './gpu-context';
import type { PeerRenderer } from './peer-renderer';
import { ShaderCompileError, assembleShader, compileShader, type ShaderPart } from './shader-source';
import type { SolverBench, SolverBenchResult } from './solver-bench';
import type { PictureFormats } from './torus-pipelines';

type SubmitTimed = (
  encode: (encoder: GPUCommandEncoder, output: GPUTexture, timestamps: FrameTimestamps | undefined) => void,
) => Promise<{ milliseconds: number }>;

export class GpuDiagnostics {
  private peer: Promise<PeerRenderer> | null = null;
  private solverBench: Promise<SolverBench> | null = null;

  constructor(
    private readonly context: GpuContext,
    private readonly formats: PictureFormats,
    private readonly submitTimed: SubmitTimed,
  ) {}

  /** The benchmark peer into the canvas, with the camera and light of `values`; its milliseconds. */
  async peerFrame(values: FrameValues): Promise<number> {
    this.peer ??= import('./peer-renderer').then(({ PeerRenderer }) =>
      PeerRenderer.create(this.context.device, this.formats.plain),
    );
    const peer = await this.peer;
    const frame = await this.submitTimed((encoder, output, timestamps) =>
      peer.encode(encoder, output.createView(), values, timestamps),
    );
    return frame.milliseconds;
  }

  /** The floor of a frame: a pass that only clears the canvas; its milliseconds. */
  async trivialFrame(): Promise<number> {
    const frame = await this.submitTimed((encoder, output, timestamps) => {
      const view = output.createView();
      const pass = encoder.beginRenderPass({
        label: 'GpuDiagnostics.trivial',
        colorAttachments: [{ view, loadOp: 'clear', storeOp: 'store', clearValue: { r: 0, g: 0, b: 0, a: 1 } }],
        ...passTimestamps(timestamps),
      });
      pass.end();
    });
    return frame.milliseconds;
  }

  /** The solver alone for every pixel ray of `values`: its time and, if asked, each ray's result. */
  async benchSolver(
    values: FrameValues,
    solver: Solver,
    field: SolverField,
    readResults = false,
  ): Promise<SolverBenchResult> {
    this.solverBench ??= import('./solver-bench').then(({ SolverBench }) =>
      SolverBench.create(this.context.device, this.context.timestamps),
    );
    return (await this.solverBench).run(values, solver, field, readResults);
  }

  /** Compiles WGSL parts on this device; the errors as `file:line:column: ...`, none if it compiles. */
  async shaderErrors(parts: readonly ShaderPart[]): Promise<readonly string[]> {
    try {
      await compileShader(this.context.device, 'GpuDiagnostics.shaderCheck', assembleShader(parts));
      return [];
    } catch (error) {
      if (error instanceof ShaderCompileError) return error.messages;
      throw error;
    }
  }
}

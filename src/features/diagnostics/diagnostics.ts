// Benchmark and diagnostic passes of one GPU session, never part of a frame, each made on first
// use: the trivial pass (clearing alone: the floor of any frame), the peer (the plain
// classic-solver page's one pass), the solver alone in compute passes, and a shader check that
// compiles WGSL as the app does. One set per session: a rebuilt device gets its own.

import { passTimestamps } from '../../gpu/frame-timer';
import type { EncodeFrame, GpuSession } from '../../gpu/gpu-session';
import { ShaderCompileError, assembleShader, compileShader, type ShaderPart } from '../../gpu/shader-source';
import type { FrameValues } from '../../scene/frame-values';
import type { SolverField } from '../../scene/shader-variant';
import type { Solver } from '../../scene/state';
import { PeerRenderer } from './peer';
import { SolverBench, type SolverBenchResult } from './solver-bench';

export class Diagnostics {
  private peer: Promise<PeerRenderer> | null = null;
  private solverBench: Promise<SolverBench> | null = null;

  constructor(private readonly gpu: GpuSession) {}

  /** The benchmark peer (the classic solve and Lambert light) over the canvas with `values`; its milliseconds. */
  async peerFrame(values: FrameValues): Promise<number> {
    this.peer ??= PeerRenderer.create(this.gpu.device, this.gpu.formats.plain);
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
        label: 'Diagnostics.trivial',
        colorAttachments: [{ view, loadOp: 'clear', storeOp: 'store', clearValue: { r: 0, g: 0, b: 0, a: 1 } }],
        ...passTimestamps(timestamps),
      });
      pass.end();
    });
    return frame.milliseconds;
  }

  /**
   * The solver alone for every pixel ray of `values`: its time and, if asked, each ray's world
   * distance (-1 a miss) and whether the march decided it.
   */
  async benchSolver(
    values: FrameValues,
    solver: Solver,
    field: SolverField,
    readResults = false,
  ): Promise<SolverBenchResult> {
    this.solverBench ??= SolverBench.create(this.gpu.device, this.gpu.context.timestamps);
    return (await this.solverBench).run(values, solver, field, readResults);
  }

  /** Compiles WGSL parts on this device; the errors as `file:line:column: ...`, none if it compiles. */
  async shaderErrors(parts: readonly ShaderPart[]): Promise<readonly string[]> {
    try {
      await compileShader(this.gpu.device, 'Diagnostics.shaderCheck', assembleShader(parts));
      return [];
    } catch (error) {
      if (error instanceof ShaderCompileError) return error.messages;
      throw error;
    }
  }

  private submitTimed(encode: EncodeFrame): Promise<{ milliseconds: number }> {
    return this.gpu.submit(encode, { readPixels: false, timed: true });
  }
}

const sessions = new WeakMap<GpuSession, Diagnostics>();

/** The diagnostic passes of `gpu`, made on the first ask. */
export function diagnosticsOf(gpu: GpuSession): Diagnostics {
  let found = sessions.get(gpu);
  if (!found) {
    found = new Diagnostics(gpu);
    sessions.set(gpu, found);
  }
  return found;
}

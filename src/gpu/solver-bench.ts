// Solver-only benchmark: every pixel ray of a camera intersected in a compute pass, with the
// robust solver or the closed-form baseline, timed with GPU timestamps (wall time without them).
// Built on first use, for the benchmark script; never part of a frame.

import { FRAME_SIZE, writeFrameUniforms, type FrameValues } from '../scene/frame-uniforms';
import type { Solver } from '../scene/state';
import { FrameTimer } from './frame-timer';
import { SOLVER_BENCH_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

export interface SolverBenchResult {
  readonly rays: number;
  readonly milliseconds: number;
  readonly timing: 'gpu-timestamps' | 'wall';
}

const WORKGROUP = 128;

export class SolverBench {
  private readonly uniforms: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private distances: GPUBuffer | null = null;
  private readonly timer: FrameTimer | null;

  private readonly pipelines = new Map<string, Promise<GPUComputePipeline>>();

  private constructor(
    private readonly device: GPUDevice,
    private readonly module: GPUShaderModule,
    timestamps: boolean,
  ) {
    this.uniforms = device.createBuffer({
      label: 'SolverBench.uniforms',
      size: FRAME_SIZE,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    this.timer = timestamps ? new FrameTimer(device) : null;
  }

  static async create(device: GPUDevice, timestamps: boolean): Promise<SolverBench> {
    const module = await compileShader(device, 'SolverBench.shader', assembleShader(SOLVER_BENCH_SHADER_PARTS));
    return new SolverBench(device, module, timestamps);
  }

  private pipeline(solver: Solver, factoredField: boolean): Promise<GPUComputePipeline> {
    const key = `${solver}/${factoredField ? 'factored' : 'quartic'}`;
    let pending = this.pipelines.get(key);
    if (!pending) {
      pending = this.device.createComputePipelineAsync({
        label: `SolverBench.pipeline(${key})`,
        layout: 'auto',
        compute: {
          module: this.module,
          entryPoint: 'solverBenchMain',
          constants: { BENCH_CLASSIC: solver === 'classic' ? 1 : 0, FACTORED_FIELD: factoredField ? 1 : 0 },
        },
      });
      this.pipelines.set(key, pending);
    }
    return pending;
  }

  /** Intersects the rays of `values` (viewportSize gives their count) with `solver`. */
  async run(values: FrameValues, solver: Solver, factoredField: boolean): Promise<SolverBenchResult> {
    const rays = values.viewportSize[0] * values.viewportSize[1];
    if (!this.distances || this.distances.size < rays * 4) {
      this.distances?.destroy();
      this.distances = this.device.createBuffer({
        label: 'SolverBench.distances',
        size: rays * 4,
        usage: GPUBufferUsage.STORAGE,
      });
    }
    writeFrameUniforms(this.uniformData, values);
    this.device.queue.writeBuffer(this.uniforms, 0, this.uniformData);
    const pipeline = await this.pipeline(solver, factoredField);
    const groups = [
      this.device.createBindGroup({
        layout: pipeline.getBindGroupLayout(0),
        entries: [{ binding: 0, resource: { buffer: this.uniforms } }],
      }),
      this.device.createBindGroup({
        layout: pipeline.getBindGroupLayout(1),
        entries: [{ binding: 2, resource: { buffer: this.distances } }],
      }),
    ];
    const encoder = this.device.createCommandEncoder({ label: 'SolverBench.encoder' });
    const timestampWrites = this.timer?.passTimestamps();
    const pass = encoder.beginComputePass({
      label: 'SolverBench.pass',
      ...(timestampWrites ? { timestampWrites } : {}),
    });
    pass.setPipeline(pipeline);
    groups.forEach((group, index) => pass.setBindGroup(index, group));
    pass.dispatchWorkgroups(Math.ceil(rays / WORKGROUP));
    pass.end();
    const timed = this.timer?.resolve(encoder) ?? false;
    const started = performance.now();
    this.device.queue.submit([encoder.finish()]);
    await this.device.queue.onSubmittedWorkDone();
    const wall = performance.now() - started;
    const gpu = timed && this.timer ? await this.timer.read() : null;
    return { rays, milliseconds: gpu ?? wall, timing: gpu === null ? 'wall' : 'gpu-timestamps' };
  }
}

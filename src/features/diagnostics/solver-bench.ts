// The solver alone, for the benchmark and the GPU side of the twin check: every pixel ray of a
// camera intersected in compute passes with everything the solver needs (the march for every
// ray, then the full search, dispatched indirectly, for the rays it left undecided), or with the
// closed-form baseline in one pass. Timed from the start of the first pass to the end of the last
// with GPU timestamps (wall time without them). Built on first use; never part of a frame.

import { FRAME_SIZE, writeFrameUniforms } from '../../scene/frame-uniforms';
import type { FrameValues } from '../../scene/frame-values';
import type { SolverField } from '../../scene/shader-variant';
import { SOLVER_CONSTANTS } from '../../scene/solver-constants';
import type { Solver } from '../../scene/state';
import { FrameTimer } from '../../gpu/frame-timer';
import solverBench from './solver-bench.wgsl?raw';
import {
  BINDINGS_PART,
  SOLVER_PARTS,
  assembleShader,
  compileShader,
  featurePart,
  pipelineConstants,
  type AssembledShader,
  type ShaderPart,
} from '../../gpu/shader-source';

/** The solver alone in compute passes: the benchmark and the GPU side of the twin check. */
export const SOLVER_BENCH_SHADER_PARTS: readonly ShaderPart[] = [
  BINDINGS_PART,
  ...SOLVER_PARTS,
  featurePart('src/features/diagnostics/solver-bench.wgsl', solverBench),
];

export interface SolverBenchResult {
  readonly rays: number;
  readonly milliseconds: number;
  readonly timing: 'gpu-timestamps' | 'wall';
  /** Rays the march left undecided (traced again by the full search); 0 for the baseline. */
  readonly undecided: number;
  /** Per ray, when asked for: world distance of the hit (or -1), then 1 if the march decided it. */
  readonly results: Float32Array | null;
}

const WORKGROUP = 64;
/** The second pass's indirect dispatch (x, y, z), then the count of listed rays. */
const LIST_HEADER = new Uint32Array([0, 1, 1, 0]);

interface BenchPipelines {
  readonly march: GPUComputePipeline;
  readonly search: GPUComputePipeline;
}

export class SolverBench {
  private readonly uniforms: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private buffers: { rays: number; results: GPUBuffer; list: GPUBuffer; readback: GPUBuffer } | null = null;
  private readonly timer: FrameTimer | null;
  private readonly pipelines = new Map<string, Promise<BenchPipelines>>();

  private constructor(
    private readonly device: GPUDevice,
    private readonly module: GPUShaderModule,
    private readonly shader: AssembledShader,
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
    const shader = assembleShader(SOLVER_BENCH_SHADER_PARTS);
    const module = await compileShader(device, 'SolverBench.shader', shader);
    return new SolverBench(device, module, shader, timestamps);
  }

  private pipeline(solver: Solver, field: SolverField): Promise<BenchPipelines> {
    const key = `${solver}/${field.factoredField ? 'factored' : field.fatTube ? 'fat' : 'quartic'}${field.cut ? '+cut' : ''}`;
    let pending = this.pipelines.get(key);
    if (!pending) {
      const constants = pipelineConstants(this.shader, {
        ...SOLVER_CONSTANTS,
        BENCH_CLASSIC: solver === 'classic' ? 1 : 0,
        FACTORED_FIELD: field.factoredField ? 1 : 0,
        FAT_TUBE: field.fatTube ? 1 : 0,
        CUT: field.cut ? 1 : 0,
      });
      const make = (entryPoint: string) =>
        this.device.createComputePipelineAsync({
          label: `SolverBench.${entryPoint}(${key})`,
          layout: 'auto',
          compute: { module: this.module, entryPoint, constants },
        });
      pending = Promise.all([make('benchMarch'), make('benchSearch')]).then(([march, search]) => ({ march, search }));
      this.pipelines.set(key, pending);
    }
    return pending;
  }

  private buffersFor(rays: number): { results: GPUBuffer; list: GPUBuffer; readback: GPUBuffer } {
    if (!this.buffers || this.buffers.rays < rays) {
      this.buffers?.results.destroy();
      this.buffers?.list.destroy();
      this.buffers?.readback.destroy();
      const { STORAGE, COPY_SRC, COPY_DST, INDIRECT, MAP_READ } = GPUBufferUsage;
      this.buffers = {
        rays,
        results: this.device.createBuffer({ label: 'SolverBench.results', size: rays * 8, usage: STORAGE | COPY_SRC }),
        list: this.device.createBuffer({
          label: 'SolverBench.undecided',
          size: 16 + rays * 4,
          usage: STORAGE | INDIRECT | COPY_DST | COPY_SRC,
        }),
        readback: this.device.createBuffer({
          label: 'SolverBench.readback',
          size: 16 + rays * 8,
          usage: MAP_READ | COPY_DST,
        }),
      };
    }
    return this.buffers;
  }

  /** Intersects the rays of `values` (viewportSize gives their count) with `solver`. */
  async run(values: FrameValues, solver: Solver, field: SolverField, readResults: boolean): Promise<SolverBenchResult> {
    const rays = values.viewportSize[0] * values.viewportSize[1];
    const { results, list, readback } = this.buffersFor(rays);
    writeFrameUniforms(this.uniformData, values);
    this.device.queue.writeBuffer(this.uniforms, 0, this.uniformData);
    this.device.queue.writeBuffer(list, 0, LIST_HEADER);
    const pipelines = await this.pipeline(solver, field);
    const group = (pipeline: GPUComputePipeline, index: number, entries: GPUBindGroupEntry[]) =>
      this.device.createBindGroup({ layout: pipeline.getBindGroupLayout(index), entries });
    const frameEntry = [{ binding: 0, resource: { buffer: this.uniforms } }];
    const marchEntries = [
      { binding: 0, resource: { buffer: results } },
      { binding: 1, resource: { buffer: list } },
    ];
    const searchEntries = [
      { binding: 0, resource: { buffer: results } },
      { binding: 2, resource: { buffer: list } },
    ];
    const classic = solver === 'classic';
    const encoder = this.device.createCommandEncoder({ label: 'SolverBench.encoder' });
    const timestamps = this.timer?.frameTimestamps();
    const march = encoder.beginComputePass({
      label: 'SolverBench.march',
      ...(timestamps
        ? {
            timestampWrites: {
              querySet: timestamps.querySet,
              beginningOfPassWriteIndex: timestamps.beginIndex,
              ...(classic ? { endOfPassWriteIndex: timestamps.endIndex } : {}),
            },
          }
        : {}),
    });
    march.setPipeline(pipelines.march);
    march.setBindGroup(0, group(pipelines.march, 0, frameEntry));
    march.setBindGroup(1, group(pipelines.march, 1, marchEntries));
    // One row of workgroups per row of rays: a single row of 2048² rays would pass the 65 535 limit.
    march.dispatchWorkgroups(Math.ceil(values.viewportSize[0] / WORKGROUP), values.viewportSize[1]);
    march.end();
    if (!classic) {
      const search = encoder.beginComputePass({
        label: 'SolverBench.search',
        ...(timestamps
          ? { timestampWrites: { querySet: timestamps.querySet, endOfPassWriteIndex: timestamps.endIndex } }
          : {}),
      });
      search.setPipeline(pipelines.search);
      search.setBindGroup(0, group(pipelines.search, 0, frameEntry));
      search.setBindGroup(1, group(pipelines.search, 1, searchEntries));
      search.dispatchWorkgroupsIndirect(list, 0);
      search.end();
    }
    const timed = timestamps ? (this.timer?.resolve(encoder) ?? false) : false;
    encoder.copyBufferToBuffer(list, 0, readback, 0, 16);
    if (readResults) encoder.copyBufferToBuffer(results, 0, readback, 16, rays * 8);
    const started = performance.now();
    this.device.queue.submit([encoder.finish()]);
    await this.device.queue.onSubmittedWorkDone();
    const wall = performance.now() - started;
    const gpu = timed && this.timer ? await this.timer.read() : null;
    await readback.mapAsync(GPUMapMode.READ);
    const mapped = readback.getMappedRange();
    const undecided = new Uint32Array(mapped, 0, 4)[3] ?? 0;
    const read = readResults ? new Float32Array(mapped.slice(16, 16 + rays * 8)) : null;
    readback.unmap();
    return {
      rays,
      milliseconds: gpu ?? wall,
      timing: gpu === null ? 'wall' : 'gpu-timestamps',
      undecided,
      results: read,
    };
  }
}

// The count of the split picture's disagreeing pixels: one compute pass over every pixel centre of
// a picture (disagreement.wgsl), both solvers per pixel, two atomic counters read back. Its
// pipelines (one per solver field), buffers and bind group are made once per device; a count
// writes the uniforms, encodes one pass and maps the eight bytes back. Never part of a frame.

import torusSurface from '../../../shaders/torus-surface.wgsl?raw';
import { FRAME_SIZE, writeFrameUniforms } from '../../scene/frame-uniforms';
import type { FrameValues } from '../../scene/frame-values';
import type { SolverField } from '../../scene/shader-variant';
import { SOLVER_CONSTANTS } from '../../scene/solver-constants';
import {
  BINDINGS_PART,
  SOLVER_PARTS,
  assembleShader,
  compileShader,
  featurePart,
  part,
  pipelineConstants,
  type AssembledShader,
  type ShaderPart,
} from '../../gpu/shader-source';
import disagreement from './disagreement.wgsl?raw';

export const DISAGREEMENT_SHADER_PARTS: readonly ShaderPart[] = [
  BINDINGS_PART,
  ...SOLVER_PARTS,
  part('torus-surface.wgsl', torusSurface),
  featurePart('src/features/compare/disagreement.wgsl', disagreement),
];

/** What one count found over a picture. */
export interface DisagreementCount {
  readonly pixels: number;
  /** Pixels where one solver hits and the other misses, or their normals are more than 2° apart. */
  readonly disagree: number;
  /** Pixels that either solver hits. */
  readonly hitByEither: number;
}

const WORKGROUP = 8;
const COUNTS_SIZE = 8;

export class DisagreementPass {
  private readonly uniforms: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private readonly counts: GPUBuffer;
  private readonly readback: GPUBuffer;
  private readonly pipelines = new Map<string, Promise<GPUComputePipeline>>();

  private constructor(
    private readonly device: GPUDevice,
    private readonly module: GPUShaderModule,
    private readonly shader: AssembledShader,
  ) {
    const { UNIFORM, STORAGE, COPY_DST, COPY_SRC, MAP_READ } = GPUBufferUsage;
    this.uniforms = device.createBuffer({
      label: 'DisagreementPass.uniforms',
      size: FRAME_SIZE,
      usage: UNIFORM | COPY_DST,
    });
    this.counts = device.createBuffer({
      label: 'DisagreementPass.counts',
      size: COUNTS_SIZE,
      usage: STORAGE | COPY_DST | COPY_SRC,
    });
    this.readback = device.createBuffer({
      label: 'DisagreementPass.readback',
      size: COUNTS_SIZE,
      usage: MAP_READ | COPY_DST,
    });
  }

  static async create(device: GPUDevice): Promise<DisagreementPass> {
    const shader = assembleShader(DISAGREEMENT_SHADER_PARTS);
    const module = await compileShader(device, 'DisagreementPass.shader', shader);
    return new DisagreementPass(device, module, shader);
  }

  private pipeline(field: SolverField): Promise<GPUComputePipeline> {
    const key = `${field.factoredField ? 'factored' : field.fatTube ? 'fat' : 'quartic'}${field.cut ? '+cut' : ''}`;
    let pending = this.pipelines.get(key);
    if (!pending) {
      const constants = pipelineConstants(this.shader, {
        ...SOLVER_CONSTANTS,
        FACTORED_FIELD: field.factoredField ? 1 : 0,
        FAT_TUBE: field.fatTube ? 1 : 0,
        CUT: field.cut ? 1 : 0,
      });
      pending = this.device.createComputePipelineAsync({
        label: `DisagreementPass.pipeline(${key})`,
        layout: 'auto',
        compute: { module: this.module, entryPoint: 'countDisagreements', constants },
      });
      pending.catch(() => this.pipelines.delete(key));
      this.pipelines.set(key, pending);
    }
    return pending;
  }

  /** Counts over the picture `values` describes (viewportSize gives its pixels). */
  async count(values: FrameValues, field: SolverField): Promise<DisagreementCount> {
    const [width, height] = values.viewportSize;
    const pipeline = await this.pipeline(field);
    writeFrameUniforms(this.uniformData, values);
    this.device.queue.writeBuffer(this.uniforms, 0, this.uniformData);
    this.device.queue.writeBuffer(this.counts, 0, new Uint32Array(2));
    const group = (index: number, buffer: GPUBuffer) =>
      this.device.createBindGroup({
        layout: pipeline.getBindGroupLayout(index),
        entries: [{ binding: 0, resource: { buffer } }],
      });
    const encoder = this.device.createCommandEncoder({ label: 'DisagreementPass.encoder' });
    const pass = encoder.beginComputePass({ label: 'DisagreementPass.count' });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, group(0, this.uniforms));
    pass.setBindGroup(1, group(1, this.counts));
    pass.dispatchWorkgroups(Math.ceil(width / WORKGROUP), Math.ceil(height / WORKGROUP));
    pass.end();
    encoder.copyBufferToBuffer(this.counts, 0, this.readback, 0, COUNTS_SIZE);
    this.device.queue.submit([encoder.finish()]);
    await this.readback.mapAsync(GPUMapMode.READ);
    const [disagree = 0, hitByEither = 0] = new Uint32Array(this.readback.getMappedRange().slice(0));
    this.readback.unmap();
    return { pixels: width * height, disagree, hitByEither };
  }
}

const passes = new WeakMap<GPUDevice, Promise<DisagreementPass>>();

/** The device's pass, built on first use. */
export function disagreementPassOf(device: GPUDevice): Promise<DisagreementPass> {
  let made = passes.get(device);
  if (!made) {
    made = DisagreementPass.create(device);
    made.catch(() => passes.delete(device));
    passes.set(device, made);
  }
  return made;
}

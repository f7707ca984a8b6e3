// The ray inspector's GPU side: one compute invocation (ray-pass.wgsl) that solves the ray
// through one pixel centre with the picture's own code and reads everything back: the solve that
// drew the pixel, the full search's roots run to the end, the closed form's roots, the surface
// record and the light. Its pipelines (one per shader variant), buffers and bind groups are made
// once; never part of a frame.

import { FRAME_SIZE, writeFrameUniforms } from '../../scene/frame-uniforms';
import type { FrameValues } from '../../scene/frame-values';
import { overrideConstants, variantKey, type ShaderVariant } from '../../scene/shader-variant';
import type { Filter } from '../../scene/state';
import rayPass from './ray-pass.wgsl?raw';
import { keptObject } from '../../gpu/kept-objects';
import {
  BINDINGS_PART,
  PICTURE_PARTS,
  assembleShader,
  compileShader,
  featurePart,
  pipelineConstants,
  type AssembledShader,
  type ShaderPart,
} from '../../gpu/shader-source';

/** One ray's solve, roots, surface and light, in a compute pass (loaded with the inspector). */
export const INSPECT_SHADER_PARTS: readonly ShaderPart[] = [
  BINDINGS_PART,
  ...PICTURE_PARTS,
  featurePart('src/features/inspector/ray-pass.wgsl', rayPass),
];

/** The sixteen vec4 rows ray-pass.wgsl writes, in its order. */
export type InspectionRows = readonly (readonly [number, number, number, number])[];

const RESULT_BYTES = 16 * 16;

export class RayInspector {
  private readonly uniforms: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private readonly request: GPUBuffer;
  private readonly result: GPUBuffer;
  private readonly readback: GPUBuffer;
  private readonly pipelines = new Map<string, Promise<GPUComputePipeline>>();
  private readonly groups = new WeakMap<GPUTexture, Map<Filter, GPUBindGroup>>();
  private readonly sharedLayout: GPUBindGroupLayout;
  private readonly ownGroup: GPUBindGroup;
  private readonly layout: GPUPipelineLayout;

  private constructor(
    private readonly device: GPUDevice,
    private readonly module: GPUShaderModule,
    private readonly shader: AssembledShader,
  ) {
    const { UNIFORM, STORAGE, COPY_DST, COPY_SRC, MAP_READ } = GPUBufferUsage;
    const { COMPUTE } = GPUShaderStage;
    this.uniforms = device.createBuffer({
      label: 'RayInspector.uniforms',
      size: FRAME_SIZE,
      usage: UNIFORM | COPY_DST,
    });
    this.request = device.createBuffer({ label: 'RayInspector.pixel', size: 16, usage: UNIFORM | COPY_DST });
    this.result = device.createBuffer({ label: 'RayInspector.result', size: RESULT_BYTES, usage: STORAGE | COPY_SRC });
    this.readback = device.createBuffer({
      label: 'RayInspector.readback',
      size: RESULT_BYTES,
      usage: MAP_READ | COPY_DST,
    });
    // Explicit layouts, so that one bind group serves the pipelines of every variant.
    this.sharedLayout = device.createBindGroupLayout({
      label: 'RayInspector.sharedLayout',
      entries: [
        { binding: 0, visibility: COMPUTE, buffer: { type: 'uniform' } },
        { binding: 1, visibility: COMPUTE, texture: { sampleType: 'float' } },
        { binding: 2, visibility: COMPUTE, sampler: { type: 'filtering' } },
      ],
    });
    const ownLayout = device.createBindGroupLayout({
      label: 'RayInspector.ownLayout',
      entries: [
        { binding: 0, visibility: COMPUTE, buffer: { type: 'uniform' } },
        { binding: 1, visibility: COMPUTE, buffer: { type: 'storage' } },
      ],
    });
    this.ownGroup = device.createBindGroup({
      label: 'RayInspector.own',
      layout: ownLayout,
      entries: [
        { binding: 0, resource: { buffer: this.request } },
        { binding: 1, resource: { buffer: this.result } },
      ],
    });
    this.layout = device.createPipelineLayout({
      label: 'RayInspector.layout',
      bindGroupLayouts: [this.sharedLayout, ownLayout],
    });
  }

  static async create(device: GPUDevice): Promise<RayInspector> {
    const shader = assembleShader(INSPECT_SHADER_PARTS);
    return new RayInspector(device, await compileShader(device, 'RayInspector.shader', shader), shader);
  }

  /**
   * Inspects pixel (x, y) of the picture `values` describes, with the pipeline of `variant`, the
   * pattern `texture` and the sampler of its filter.
   */
  async inspect(
    values: FrameValues,
    variant: ShaderVariant,
    pixel: readonly [number, number],
    texture: GPUTexture,
    filter: Filter,
    sampler: GPUSampler,
  ): Promise<InspectionRows> {
    const pipeline = await this.pipeline(variant);
    writeFrameUniforms(this.uniformData, values);
    this.device.queue.writeBuffer(this.uniforms, 0, this.uniformData);
    this.device.queue.writeBuffer(this.request, 0, new Float32Array([pixel[0], pixel[1], 0, 0]));
    const encoder = this.device.createCommandEncoder({ label: 'RayInspector.encoder' });
    const pass = encoder.beginComputePass({ label: 'RayInspector.pass' });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, this.sharedGroup(texture, filter, sampler));
    pass.setBindGroup(1, this.ownGroup);
    pass.dispatchWorkgroups(1);
    pass.end();
    encoder.copyBufferToBuffer(this.result, 0, this.readback, 0, RESULT_BYTES);
    this.device.queue.submit([encoder.finish()]);
    await this.readback.mapAsync(GPUMapMode.READ);
    const floats = new Float32Array(this.readback.getMappedRange().slice(0));
    this.readback.unmap();
    return Array.from(
      { length: 16 },
      (_, k) => [floats[4 * k] ?? 0, floats[4 * k + 1] ?? 0, floats[4 * k + 2] ?? 0, floats[4 * k + 3] ?? 0] as const,
    );
  }

  private pipeline(variant: ShaderVariant): Promise<GPUComputePipeline> {
    const key = variantKey(variant);
    let pending = this.pipelines.get(key);
    if (!pending) {
      pending = this.device.createComputePipelineAsync({
        label: `RayInspector.pipeline(${key})`,
        layout: this.layout,
        compute: {
          module: this.module,
          entryPoint: 'inspectMain',
          constants: pipelineConstants(this.shader, overrideConstants(variant)),
        },
      });
      pending.catch(() => this.pipelines.delete(key));
      this.pipelines.set(key, pending);
    }
    return pending;
  }

  /** Group 0 for `texture` and `filter`, made once per pair. */
  private sharedGroup(texture: GPUTexture, filter: Filter, sampler: GPUSampler): GPUBindGroup {
    return keptObject(this.groups, texture, filter, () =>
      this.device.createBindGroup({
        label: `RayInspector.shared(${texture.label}, ${filter})`,
        layout: this.sharedLayout,
        entries: [
          { binding: 0, resource: { buffer: this.uniforms } },
          { binding: 1, resource: texture.createView() },
          { binding: 2, resource: sampler },
        ],
      }),
    );
  }
}

const devices = new WeakMap<GPUDevice, Promise<RayInspector>>();

/** The ray inspector of `device`, made on the first ask (a failed make is asked again next time). */
export function rayInspectorOf(device: GPUDevice): Promise<RayInspector> {
  let made = devices.get(device);
  if (!made) {
    made = RayInspector.create(device);
    made.catch(() => devices.delete(device));
    devices.set(device, made);
  }
  return made;
}

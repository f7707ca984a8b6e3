// The torus pass: one full-screen triangle whose fragment shader ray-traces the torus. Builds its
// pipelines, uniform buffer, sampler and bind-group layout once; a frame writes the uniforms and
// encodes one render pass.

import { FRAME_SIZE, writeFrameUniforms } from '../scene/frame-uniforms';
import type { FramePlan } from '../scene/frame-values';
import type { Filter } from '../scene/state';
import type { PixelRect } from '../scene/screen-bound';
import { overrideConstants, variantKey, type ShaderVariant } from '../scene/shader-variant';
import { RENDER_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

export class TorusRenderer {
  private readonly uniformBuffer: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private readonly samplers: Record<Filter, GPUSampler>;
  private readonly layout: GPUBindGroupLayout;
  private readonly pipelineLayout: GPUPipelineLayout;
  private readonly pipelines = new Map<string, Promise<GPURenderPipeline>>();
  private readonly ready = new Map<string, GPURenderPipeline>();
  private readonly bindGroups = new WeakMap<GPUTexture, Map<Filter, GPUBindGroup>>();

  private constructor(
    private readonly device: GPUDevice,
    private readonly format: GPUTextureFormat,
    private readonly module: GPUShaderModule,
  ) {
    this.uniformBuffer = device.createBuffer({
      label: 'TorusRenderer.uniforms',
      size: FRAME_SIZE,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    this.samplers = createSamplers(device);
    this.layout = device.createBindGroupLayout({
      label: 'TorusRenderer.bindGroupLayout',
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
        { binding: 2, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
      ],
    });
    this.pipelineLayout = device.createPipelineLayout({ label: 'TorusRenderer.pipelineLayout', bindGroupLayouts: [this.layout] });
  }

  /** Compiles the shader and the pipeline of `first`; throws ShaderCompileError with file and line. */
  static async create(device: GPUDevice, format: GPUTextureFormat, first: ShaderVariant): Promise<TorusRenderer> {
    const module = await compileShader(device, 'TorusRenderer.shader', assembleShader(RENDER_SHADER_PARTS));
    const renderer = new TorusRenderer(device, format, module);
    await renderer.preparePipeline(first);
    return renderer;
  }

  /** Builds the pipeline of `variant` once; frames can use it when this resolves. */
  preparePipeline(variant: ShaderVariant): Promise<GPURenderPipeline> {
    const key = variantKey(variant);
    let pending = this.pipelines.get(key);
    if (!pending) {
      pending = this.device
        .createRenderPipelineAsync({
          label: `TorusRenderer.pipeline(${key})`,
          layout: this.pipelineLayout,
          vertex: { module: this.module, entryPoint: 'fullscreenVertex' },
          fragment: {
            module: this.module,
            entryPoint: 'fragmentMain',
            targets: [{ format: this.format }],
            constants: overrideConstants(variant),
          },
          primitive: { topology: 'triangle-list' },
        })
        .then((pipeline) => {
          this.ready.set(key, pipeline);
          return pipeline;
        });
      pending.catch(() => this.pipelines.delete(key));
      this.pipelines.set(key, pending);
    }
    return pending;
  }

  isReady(variant: ShaderVariant): boolean {
    return this.ready.has(variantKey(variant));
  }

  /** Created when a texture is first shown with a filter, then reused. */
  private bindGroup(texture: GPUTexture, filter: Filter): GPUBindGroup {
    let groups = this.bindGroups.get(texture);
    if (!groups) {
      groups = new Map();
      this.bindGroups.set(texture, groups);
    }
    let group = groups.get(filter);
    if (!group) {
      group = this.device.createBindGroup({
        label: `TorusRenderer.bindGroup(${texture.label}, ${filter})`,
        layout: this.layout,
        entries: [
          { binding: 0, resource: { buffer: this.uniformBuffer } },
          { binding: 1, resource: texture.createView() },
          { binding: 2, resource: this.samplers[filter] },
        ],
      });
      groups.set(filter, group);
    }
    return group;
  }

  /** Makes the bind group for `texture` and `filter` ahead of the frames that show them. */
  prepareTexture(texture: GPUTexture, filter: Filter): void {
    this.bindGroup(texture, filter);
  }

  /**
   * The pass of `plan`: cleared to the miss colour (unless `keep`, which keeps what the target
   * holds, for tiled exports), rays traced only inside `plan.rect` ∩ `within`.
   */
  encode(
    encoder: GPUCommandEncoder,
    target: GPUTextureView,
    plan: FramePlan,
    texture: GPUTexture,
    options: { timestampWrites?: GPURenderPassTimestampWrites | undefined; keep?: boolean; within?: PixelRect } = {},
  ): void {
    const pipeline = this.ready.get(variantKey(plan.variant));
    if (!pipeline) throw new Error(`TorusRenderer: the pipeline ${variantKey(plan.variant)} is not ready`);
    writeFrameUniforms(this.uniformData, plan.values);
    this.device.queue.writeBuffer(this.uniformBuffer, 0, this.uniformData);
    const [r, g, b, a] = plan.clear;
    const pass = encoder.beginRenderPass({
      label: 'TorusRenderer.pass',
      colorAttachments: [{ view: target, loadOp: options.keep ? 'load' : 'clear', storeOp: 'store', clearValue: { r, g, b, a } }],
      ...(options.timestampWrites ? { timestampWrites: options.timestampWrites } : {}),
    });
    const { x, y, width, height } = options.within ? intersect(plan.rect, options.within) : plan.rect;
    if (width > 0 && height > 0) {
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, this.bindGroup(texture, plan.filter));
      pass.setScissorRect(x, y, width, height);
      pass.draw(3);
    }
    pass.end();
  }
}

/**
 * One sampler per filter mode, all with repeat addressing so the whole-number repeats tile:
 * `nearest` (the seed's) and `linear` read level 0 only; `trilinear` blends mip levels;
 * `anisotropic` adds up to 16 samples along the footprint's long axis.
 */
function createSamplers(device: GPUDevice): Record<Filter, GPUSampler> {
  const base: GPUSamplerDescriptor = { addressModeU: 'repeat', addressModeV: 'repeat' };
  return {
    nearest: device.createSampler({ ...base, label: 'TorusRenderer.sampler(nearest)', magFilter: 'nearest', minFilter: 'nearest', lodMaxClamp: 0 }),
    linear: device.createSampler({ ...base, label: 'TorusRenderer.sampler(linear)', magFilter: 'linear', minFilter: 'linear', lodMaxClamp: 0 }),
    trilinear: device.createSampler({ ...base, label: 'TorusRenderer.sampler(trilinear)', magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'linear' }),
    anisotropic: device.createSampler({
      ...base,
      label: 'TorusRenderer.sampler(anisotropic)',
      magFilter: 'linear',
      minFilter: 'linear',
      mipmapFilter: 'linear',
      maxAnisotropy: 16,
    }),
  };
}

function intersect(a: PixelRect, b: PixelRect): PixelRect {
  const x = Math.max(a.x, b.x);
  const y = Math.max(a.y, b.y);
  return { x, y, width: Math.max(0, Math.min(a.x + a.width, b.x + b.width) - x), height: Math.max(0, Math.min(a.y + a.height, b.y + b.height) - y) };
}

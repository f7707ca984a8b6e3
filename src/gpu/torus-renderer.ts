// The torus pass: a full-screen triangle whose fragment shader ray-traces the torus, scissored to
// the torus's screen bound; with anti-aliasing, an edge pass lists the edge pixels and a
// supersampling pass traces them again.
// Builds its uniform buffer, samplers and bind-group layout once; a frame writes the uniforms and
// encodes one to three passes.

import { FRAME_SIZE, writeFrameUniforms } from '../scene/frame-uniforms';
import type { FramePlan } from '../scene/frame-values';
import type { PixelRect } from '../scene/screen-bound';
import type { ShaderVariant } from '../scene/shader-variant';
import type { Filter } from '../scene/state';
import { AntialiasTargets, EdgePass } from './edge-pass';
import { RENDER_SHADER_PARTS, assembleShader, compileShader } from './shader-source';
import { TorusPipelines } from './torus-pipelines';

export interface EncodeOptions {
  readonly timestampWrites?: GPURenderPassTimestampWrites | undefined;
  /** Keep what the target holds outside the traced box (tiled exports) instead of clearing it. */
  readonly keep?: boolean;
  /** Trace only inside this box as well. */
  readonly within?: PixelRect;
  /** Distance target and edge list of the picture's size; needed when the plan anti-aliases. */
  readonly targets?: AntialiasTargets;
}

export class TorusRenderer {
  private readonly uniformBuffer: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private readonly samplers: Record<Filter, GPUSampler>;
  private readonly layout: GPUBindGroupLayout;
  private readonly bindGroups = new WeakMap<GPUTexture, Map<Filter, GPUBindGroup>>();

  private constructor(
    private readonly device: GPUDevice,
    private readonly pipelines: TorusPipelines,
    private readonly edges: EdgePass,
    layout: GPUBindGroupLayout,
  ) {
    this.layout = layout;
    this.uniformBuffer = device.createBuffer({
      label: 'TorusRenderer.uniforms',
      size: FRAME_SIZE,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    this.samplers = createSamplers(device);
  }

  /** Compiles the shaders and the pipelines of `first`; throws ShaderCompileError with file and line. */
  static async create(device: GPUDevice, format: GPUTextureFormat, first: ShaderVariant): Promise<TorusRenderer> {
    const module = await compileShader(device, 'TorusRenderer.shader', assembleShader(RENDER_SHADER_PARTS));
    const layout = device.createBindGroupLayout({
      label: 'TorusRenderer.bindGroupLayout',
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
        { binding: 2, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
      ],
    });
    const quadLayout = device.createBindGroupLayout({
      label: 'TorusRenderer.edgeListLayout',
      entries: [{ binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } }],
    });
    const pipelineLayout = device.createPipelineLayout({
      label: 'TorusRenderer.pipelineLayout',
      bindGroupLayouts: [layout],
    });
    const supersampledLayout = device.createPipelineLayout({
      label: 'TorusRenderer.supersampledLayout',
      bindGroupLayouts: [layout, quadLayout],
    });
    const pipelines = new TorusPipelines(device, format, module, pipelineLayout, supersampledLayout);
    const renderer = new TorusRenderer(device, pipelines, await EdgePass.create(device, quadLayout), layout);
    await renderer.preparePipeline(first);
    return renderer;
  }

  /** Builds the pipelines of `variant` once; frames can use them when this resolves. */
  async preparePipeline(variant: ShaderVariant): Promise<void> {
    await this.pipelines.prepare(variant);
  }

  isReady(variant: ShaderVariant): boolean {
    return this.pipelines.get(variant) !== undefined;
  }

  /** Distance target and edge list for anti-aliased pictures of this size. */
  createTargets(width: number, height: number): AntialiasTargets {
    return this.edges.createTargets(width, height);
  }

  /** Makes the bind group for `texture` and `filter` ahead of the frames that show them. */
  prepareTexture(texture: GPUTexture, filter: Filter): void {
    this.bindGroup(texture, filter);
  }

  /**
   * The passes of `plan`: the target cleared to the miss colour (unless `keep`), rays traced
   * inside `plan.rect` ∩ `within`; with anti-aliasing, edges marked and traced again.
   */
  encode(
    encoder: GPUCommandEncoder,
    target: GPUTextureView,
    plan: FramePlan,
    texture: GPUTexture,
    options: EncodeOptions = {},
  ): void {
    const pipelines = this.pipelines.get(plan.variant);
    if (!pipelines) throw new Error('TorusRenderer: the pipelines of this frame are not ready');
    const targets = plan.variant.aa ? options.targets : undefined;
    if (plan.variant.aa && !targets)
      throw new Error('TorusRenderer: anti-aliasing needs its distance target and edge list');
    writeFrameUniforms(this.uniformData, plan.values);
    this.device.queue.writeBuffer(this.uniformBuffer, 0, this.uniformData);
    const box = options.within ? intersect(plan.rect, options.within) : plan.rect;
    const traced = box.width > 0 && box.height > 0;
    const timestamps = options.timestampWrites;
    const [r, g, b, a] = plan.clear;
    const colour: GPURenderPassColorAttachment = {
      view: target,
      loadOp: options.keep ? 'load' : 'clear',
      storeOp: 'store',
      clearValue: { r, g, b, a },
    };
    const distance: GPURenderPassColorAttachment[] = targets
      ? [
          {
            view: targets.distanceView,
            loadOp: options.keep ? 'load' : 'clear',
            storeOp: 'store',
            clearValue: { r: -1, g: 0, b: 0, a: 0 },
          },
        ]
      : [];
    const group = this.bindGroup(texture, plan.filter);
    const supersampling =
      traced && targets && pipelines.supersampled ? { targets, pipeline: pipelines.supersampled } : null;
    const primary = encoder.beginRenderPass({
      label: 'TorusRenderer.primary',
      colorAttachments: [colour, ...distance],
      ...(timestamps
        ? {
            timestampWrites: {
              querySet: timestamps.querySet,
              beginningOfPassWriteIndex: timestamps.beginningOfPassWriteIndex,
              ...(supersampling ? {} : { endOfPassWriteIndex: timestamps.endOfPassWriteIndex }),
            },
          }
        : {}),
    });
    if (traced) {
      primary.setPipeline(pipelines.primary);
      primary.setBindGroup(0, group);
      primary.setScissorRect(box.x, box.y, box.width, box.height);
      primary.draw(3);
    }
    primary.end();
    if (!supersampling) return;
    const { targets: edgeTargets, pipeline } = supersampling;
    edgeTargets.prepare(box);
    this.edges.encode(encoder, edgeTargets, box);
    const supersampled = encoder.beginRenderPass({
      label: 'TorusRenderer.supersampled',
      colorAttachments: [{ view: target, loadOp: 'load', storeOp: 'store' }],
      ...(timestamps
        ? { timestampWrites: { querySet: timestamps.querySet, endOfPassWriteIndex: timestamps.endOfPassWriteIndex } }
        : {}),
    });
    supersampled.setPipeline(pipeline);
    supersampled.setBindGroup(0, group);
    supersampled.setBindGroup(1, edgeTargets.quadGroup);
    supersampled.drawIndirect(edgeTargets.list, 0);
    supersampled.end();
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
}

/**
 * One sampler per filter mode, all with repeat addressing so the whole-number repeats tile:
 * `nearest` (the seed's) and `linear` read level 0 only; `trilinear` blends mip levels;
 * `anisotropic` adds up to 16 samples along the footprint's long axis.
 */
function createSamplers(device: GPUDevice): Record<Filter, GPUSampler> {
  const base: GPUSamplerDescriptor = { addressModeU: 'repeat', addressModeV: 'repeat' };
  return {
    nearest: device.createSampler({
      ...base,
      label: 'TorusRenderer.sampler(nearest)',
      magFilter: 'nearest',
      minFilter: 'nearest',
      lodMaxClamp: 0,
    }),
    linear: device.createSampler({
      ...base,
      label: 'TorusRenderer.sampler(linear)',
      magFilter: 'linear',
      minFilter: 'linear',
      lodMaxClamp: 0,
    }),
    trilinear: device.createSampler({
      ...base,
      label: 'TorusRenderer.sampler(trilinear)',
      magFilter: 'linear',
      minFilter: 'linear',
      mipmapFilter: 'linear',
    }),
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
  return {
    x,
    y,
    width: Math.max(0, Math.min(a.x + a.width, b.x + b.width) - x),
    height: Math.max(0, Math.min(a.y + a.height, b.y + b.height) - y),
  };
}

// The torus pass: one full-screen triangle whose fragment shader ray-traces the torus. Builds its
// pipelines, uniform buffer, sampler and bind-group layout once; a frame writes the uniforms and
// encodes one render pass.

import { FRAME_SIZE, writeFrameUniforms, type FrameValues } from '../scene/frame-uniforms';
import type { Solver } from '../scene/state';
import { RENDER_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

export class TorusRenderer {
  private readonly uniformBuffer: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private readonly sampler: GPUSampler;
  private readonly layout: GPUBindGroupLayout;
  private readonly pipelines = new Map<Solver, Promise<GPURenderPipeline>>();
  private readonly ready = new Map<Solver, GPURenderPipeline>();
  private readonly bindGroups = new WeakMap<GPUTexture, GPUBindGroup>();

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
    // The seed's sampler: repeat addressing so the whole-number repeats tile, nearest filtering.
    this.sampler = device.createSampler({
      label: 'TorusRenderer.sampler',
      addressModeU: 'repeat',
      addressModeV: 'repeat',
      magFilter: 'nearest',
      minFilter: 'nearest',
    });
    this.layout = device.createBindGroupLayout({
      label: 'TorusRenderer.bindGroupLayout',
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
        { binding: 2, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
      ],
    });
  }

  /** Compiles the shader and the default pipeline; throws ShaderCompileError with file and line. */
  static async create(device: GPUDevice, format: GPUTextureFormat): Promise<TorusRenderer> {
    const module = await compileShader(device, 'TorusRenderer.shader', assembleShader(RENDER_SHADER_PARTS));
    const renderer = new TorusRenderer(device, format, module);
    await renderer.preparePipeline('robust');
    return renderer;
  }

  /** Builds the pipeline for `solver` once; frames can use it when this resolves. */
  preparePipeline(solver: Solver): Promise<GPURenderPipeline> {
    let pending = this.pipelines.get(solver);
    if (!pending) {
      pending = this.device
        .createRenderPipelineAsync({
          label: `TorusRenderer.pipeline(${solver})`,
          layout: this.device.createPipelineLayout({ label: 'TorusRenderer.pipelineLayout', bindGroupLayouts: [this.layout] }),
          vertex: { module: this.module, entryPoint: 'fullscreenVertex' },
          fragment: {
            module: this.module,
            entryPoint: 'fragmentMain',
            targets: [{ format: this.format }],
            constants: { CLASSIC_SOLVER: solver === 'classic' ? 1 : 0 },
          },
          primitive: { topology: 'triangle-list' },
        })
        .then((pipeline) => {
          this.ready.set(solver, pipeline);
          return pipeline;
        });
      this.pipelines.set(solver, pending);
    }
    return pending;
  }

  /** Created when a texture is first shown, then reused. */
  private bindGroup(texture: GPUTexture): GPUBindGroup {
    let group = this.bindGroups.get(texture);
    if (!group) {
      group = this.device.createBindGroup({
        label: `TorusRenderer.bindGroup(${texture.label})`,
        layout: this.layout,
        entries: [
          { binding: 0, resource: { buffer: this.uniformBuffer } },
          { binding: 1, resource: texture.createView() },
          { binding: 2, resource: this.sampler },
        ],
      });
      this.bindGroups.set(texture, group);
    }
    return group;
  }

  /** Makes the bind group for `texture` ahead of the frames that show it. */
  prepareTexture(texture: GPUTexture): void {
    this.bindGroup(texture);
  }

  encode(
    encoder: GPUCommandEncoder,
    target: GPUTextureView,
    values: FrameValues,
    texture: GPUTexture,
    solver: Solver,
    timestampWrites?: GPURenderPassTimestampWrites,
  ): void {
    const pipeline = this.ready.get(solver) ?? this.ready.get('robust');
    if (!pipeline) throw new Error('TorusRenderer: no pipeline is ready');
    writeFrameUniforms(this.uniformData, values);
    this.device.queue.writeBuffer(this.uniformBuffer, 0, this.uniformData);
    const pass = encoder.beginRenderPass({
      label: 'TorusRenderer.pass',
      colorAttachments: [{ view: target, loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      ...(timestampWrites ? { timestampWrites } : {}),
    });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, this.bindGroup(texture));
    pass.draw(3);
    pass.end();
  }
}

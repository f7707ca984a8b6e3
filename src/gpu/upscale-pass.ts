// The upscale pass of the adaptive render scale: stretches the part of the scaled target that a
// frame traced over the whole output, bilinearly in linear light (shaders/upscale.wgsl). Its
// pipeline and sampler are made once; the targets hold its bind groups.

import type { ScaledTarget } from './render-targets';
import { createFullscreenPipeline } from './fullscreen-pipeline';
import { UPSCALE_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

export class UpscalePass {
  private constructor(
    private readonly pipeline: GPURenderPipeline,
    readonly sampler: GPUSampler,
  ) {}

  /** `format` is the sRGB view format the output is written through. */
  static async create(device: GPUDevice, format: GPUTextureFormat): Promise<UpscalePass> {
    const module = await compileShader(device, 'UpscalePass.shader', assembleShader(UPSCALE_SHADER_PARTS));
    const pipeline = await createFullscreenPipeline(device, 'UpscalePass.pipeline', module, 'upscaleMain', format);
    const sampler = device.createSampler({ label: 'UpscalePass.sampler', magFilter: 'linear', minFilter: 'linear' });
    return new UpscalePass(pipeline, sampler);
  }

  get layout(): GPUBindGroupLayout {
    return this.pipeline.getBindGroupLayout(0);
  }

  encode(
    encoder: GPUCommandEncoder,
    scaled: ScaledTarget,
    output: GPUTextureView,
    timestampWrites: GPURenderPassTimestampWrites | undefined,
  ): void {
    const pass = encoder.beginRenderPass({
      label: 'UpscalePass.pass',
      colorAttachments: [{ view: output, loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      ...(timestampWrites ? { timestampWrites } : {}),
    });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, scaled.upscaleGroup);
    pass.draw(3);
    pass.end();
  }
}

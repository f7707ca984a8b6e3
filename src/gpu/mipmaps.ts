// Mip chains made on the GPU for every pattern texture, one render pass per level, each level a
// 2×2 box filter of the one above in linear light (the views are sRGB). The pipeline and sampler
// are built once; per-level views and bind groups exist only while a texture is being loaded.

import { createFullscreenPipeline } from './fullscreen-pipeline';
import { MIPMAP_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

/** Levels of a full chain down to 1×1. */
export function mipLevelCount(width: number, height: number): number {
  return Math.floor(Math.log2(Math.max(width, height))) + 1;
}

export class MipmapGenerator {
  private constructor(
    private readonly device: GPUDevice,
    private readonly pipeline: GPURenderPipeline,
    private readonly sampler: GPUSampler,
  ) {}

  static async create(device: GPUDevice, format: GPUTextureFormat): Promise<MipmapGenerator> {
    const module = await compileShader(device, 'MipmapGenerator.shader', assembleShader(MIPMAP_SHADER_PARTS));
    const pipeline = await createFullscreenPipeline(device, 'MipmapGenerator.pipeline', module, 'mipmapMain', format);
    const sampler = device.createSampler({
      label: 'MipmapGenerator.sampler',
      minFilter: 'linear',
      magFilter: 'linear',
    });
    return new MipmapGenerator(device, pipeline, sampler);
  }

  /** Fills levels 1… of `texture` from level 0 (a RENDER_ATTACHMENT texture with its chain). */
  generate(texture: GPUTexture): void {
    const encoder = this.device.createCommandEncoder({ label: 'MipmapGenerator.encoder' });
    for (let level = 1; level < texture.mipLevelCount; level++) {
      const source = texture.createView({ baseMipLevel: level - 1, mipLevelCount: 1 });
      const group = this.device.createBindGroup({
        label: `MipmapGenerator.bindGroup(${level})`,
        layout: this.pipeline.getBindGroupLayout(0),
        entries: [
          { binding: 1, resource: source },
          { binding: 2, resource: this.sampler },
        ],
      });
      const pass = encoder.beginRenderPass({
        label: `MipmapGenerator.level${level}`,
        colorAttachments: [
          { view: texture.createView({ baseMipLevel: level, mipLevelCount: 1 }), loadOp: 'clear', storeOp: 'store' },
        ],
      });
      pass.setPipeline(this.pipeline);
      pass.setBindGroup(0, group);
      pass.draw(3);
      pass.end();
    }
    this.device.queue.submit([encoder.finish()]);
  }
}

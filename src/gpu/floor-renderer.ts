// Benchmark floor: a constant-colour full-screen pass to the same target, built once. The ray
// tracer's frame time is reported as a multiple of this pass measured in the same browser.

import { createFullscreenPipeline } from './fullscreen-pipeline';
import { FLOOR_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

export class FloorRenderer {
  private constructor(private readonly pipeline: GPURenderPipeline) {}

  static async create(device: GPUDevice, format: GPUTextureFormat): Promise<FloorRenderer> {
    const module = await compileShader(device, 'FloorRenderer.shader', assembleShader(FLOOR_SHADER_PARTS));
    return new FloorRenderer(
      await createFullscreenPipeline(device, 'FloorRenderer.pipeline', module, 'constantColourMain', format),
    );
  }

  encode(encoder: GPUCommandEncoder, target: GPUTextureView, timestampWrites?: GPURenderPassTimestampWrites): void {
    const pass = encoder.beginRenderPass({
      label: 'FloorRenderer.pass',
      colorAttachments: [{ view: target, loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      ...(timestampWrites ? { timestampWrites } : {}),
    });
    pass.setPipeline(this.pipeline);
    pass.draw(3);
    pass.end();
  }
}

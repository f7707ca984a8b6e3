// The anti-aliasing edge pass: a compute pass over the traced box, one invocation per 2×2 block,
// listing the blocks that hold an edge pixel (shaders/aa-edges.wgsl) for the supersampling pass,
// which draws them indirectly, so that only edge pixels are traced again.

import type { PixelRect } from '../scene/screen-bound';
import type { AntialiasTargets } from './render-targets';
import { EDGE_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

const WORKGROUP = 8;

export class EdgePass {
  private constructor(private readonly pipeline: GPUComputePipeline) {}

  static async create(device: GPUDevice): Promise<EdgePass> {
    const module = await compileShader(device, 'EdgePass.shader', assembleShader(EDGE_SHADER_PARTS));
    const pipeline = await device.createComputePipelineAsync({
      label: 'EdgePass.pipeline',
      layout: 'auto',
      compute: { module, entryPoint: 'edgeMain' },
    });
    return new EdgePass(pipeline);
  }

  /** The layout of the pass's group, which the targets' bind groups are made with. */
  get layout(): GPUBindGroupLayout {
    return this.pipeline.getBindGroupLayout(0);
  }

  /** Lists the edge blocks of `box` in `targets.edgeList` (emptied by RenderTargets.prepare). */
  encode(encoder: GPUCommandEncoder, targets: AntialiasTargets, box: PixelRect): void {
    const pass = encoder.beginComputePass({ label: 'EdgePass.pass' });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, targets.edgeGroup);
    // One invocation per 2×2 block; blocks start on even pixels, so one more may be needed.
    pass.dispatchWorkgroups(
      Math.ceil((box.width + 2) / (2 * WORKGROUP)),
      Math.ceil((box.height + 2) / (2 * WORKGROUP)),
    );
    pass.end();
  }
}

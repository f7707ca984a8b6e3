// The benchmark peer: the plain classic-solver page's one full-screen pass (peer.wgsl),
// with its own uniforms, built once. The app's frames are reported as a ratio to it, measured in
// the same page and interleaved.

import { FRAME_SIZE, writeFrameUniforms } from '../../scene/frame-uniforms';
import type { FrameValues } from '../../scene/frame-values';
import { passTimestamps, type FrameTimestamps } from '../../gpu/frame-timer';
import { createFullscreenPipeline } from '../../gpu/fullscreen-pipeline';
import peer from './peer.wgsl?raw';
import {
  BINDINGS_PART,
  CLASSIC_PARTS,
  FULLSCREEN_PART,
  assembleShader,
  compileShader,
  featurePart,
  type ShaderPart,
} from '../../gpu/shader-source';

/** The plain classic-solver page's one pass. */
export const PEER_SHADER_PARTS: readonly ShaderPart[] = [
  BINDINGS_PART,
  FULLSCREEN_PART,
  ...CLASSIC_PARTS,
  featurePart('src/features/diagnostics/peer.wgsl', peer),
];

export class PeerRenderer {
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);

  private constructor(
    private readonly device: GPUDevice,
    private readonly pipeline: GPURenderPipeline,
    private readonly uniforms: GPUBuffer,
    private readonly group: GPUBindGroup,
  ) {}

  static async create(device: GPUDevice, format: GPUTextureFormat): Promise<PeerRenderer> {
    const module = await compileShader(device, 'PeerRenderer.shader', assembleShader(PEER_SHADER_PARTS));
    const pipeline = await createFullscreenPipeline(device, 'PeerRenderer.pipeline', module, 'peerMain', format);
    const uniforms = device.createBuffer({
      label: 'PeerRenderer.uniforms',
      size: FRAME_SIZE,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    const group = device.createBindGroup({
      label: 'PeerRenderer.bindGroup',
      layout: pipeline.getBindGroupLayout(0),
      entries: [{ binding: 0, resource: { buffer: uniforms } }],
    });
    return new PeerRenderer(device, pipeline, uniforms, group);
  }

  encode(encoder: GPUCommandEncoder, target: GPUTextureView, values: FrameValues, timestamps?: FrameTimestamps): void {
    writeFrameUniforms(this.uniformData, values);
    this.device.queue.writeBuffer(this.uniforms, 0, this.uniformData);
    const pass = encoder.beginRenderPass({
      label: 'PeerRenderer.pass',
      colorAttachments: [{ view: target, loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      ...passTimestamps(timestamps),
    });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, this.group);
    pass.draw(3);
    pass.end();
  }
}

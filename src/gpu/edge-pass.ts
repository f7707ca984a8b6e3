// The anti-aliasing edge pass and the targets it works with: each pixel's distance (written by
// the primary pass, -1 for a miss) and the list of edge pixels that a compute pass fills and the
// supersampling pass draws indirectly, so that only edge pixels are traced again (a software
// rasteriser would run a stencil-tested shader everywhere). Targets are sized to the picture and
// made only when that size changes.

import { EDGE_SHADER_PARTS, assembleShader, compileShader } from './shader-source';

export const DISTANCE_FORMAT: GPUTextureFormat = 'r32float';
/** Header of the edge list: the indirect draw's vertexCount, instanceCount, firstVertex, firstInstance. */
const LIST_HEADER_BYTES = 16;
const WORKGROUP = 8;

export interface PixelBox {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

export class AntialiasTargets {
  readonly distance: GPUTexture;
  readonly distanceView: GPUTextureView;
  readonly list: GPUBuffer;
  readonly box: GPUBuffer;
  readonly edgeGroup: GPUBindGroup;
  readonly quadGroup: GPUBindGroup;
  /** No vertices yet, one instance. */
  private readonly reset = new Uint32Array([0, 1, 0, 0]);
  private readonly boxData = new Uint32Array(4);

  constructor(
    private readonly device: GPUDevice,
    readonly width: number,
    readonly height: number,
    edgeLayout: GPUBindGroupLayout,
    quadLayout: GPUBindGroupLayout,
  ) {
    this.distance = device.createTexture({
      label: 'AntialiasTargets.distance',
      size: [width, height],
      format: DISTANCE_FORMAT,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING,
    });
    this.distanceView = this.distance.createView();
    // Room for every 2×2 block: a list that cannot overflow.
    const capacity = Math.ceil(width / 2 + 1) * Math.ceil(height / 2 + 1);
    this.list = device.createBuffer({
      label: 'AntialiasTargets.edgeList',
      size: LIST_HEADER_BYTES + 4 * capacity,
      usage: GPUBufferUsage.STORAGE | GPUBufferUsage.INDIRECT | GPUBufferUsage.COPY_DST,
    });
    this.box = device.createBuffer({
      label: 'AntialiasTargets.box',
      size: 16,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    this.edgeGroup = device.createBindGroup({
      label: 'AntialiasTargets.edgeGroup',
      layout: edgeLayout,
      entries: [
        { binding: 0, resource: this.distanceView },
        { binding: 1, resource: { buffer: this.list } },
        { binding: 2, resource: { buffer: this.box } },
      ],
    });
    this.quadGroup = device.createBindGroup({
      label: 'AntialiasTargets.quadGroup',
      layout: quadLayout,
      entries: [{ binding: 0, resource: { buffer: this.list } }],
    });
  }

  /** Empties the list and sets the box for the next edge pass (queued before the submit). */
  prepare(box: PixelBox): void {
    this.boxData.set([box.x, box.y, box.width, box.height]);
    this.device.queue.writeBuffer(this.list, 0, this.reset);
    this.device.queue.writeBuffer(this.box, 0, this.boxData);
  }

  destroy(): void {
    this.distance.destroy();
    this.list.destroy();
    this.box.destroy();
  }
}

export class EdgePass {
  private constructor(
    private readonly device: GPUDevice,
    private readonly pipeline: GPUComputePipeline,
    private readonly quadLayout: GPUBindGroupLayout,
  ) {}

  static async create(device: GPUDevice, quadLayout: GPUBindGroupLayout): Promise<EdgePass> {
    const module = await compileShader(device, 'EdgePass.shader', assembleShader(EDGE_SHADER_PARTS));
    const pipeline = await device.createComputePipelineAsync({
      label: 'EdgePass.pipeline',
      layout: 'auto',
      compute: { module, entryPoint: 'edgeMain' },
    });
    return new EdgePass(device, pipeline, quadLayout);
  }

  createTargets(width: number, height: number): AntialiasTargets {
    return new AntialiasTargets(this.device, width, height, this.pipeline.getBindGroupLayout(2), this.quadLayout);
  }

  /** Lists the edge pixels of `box` in `targets.list` (call targets.prepare(box) first). */
  encode(encoder: GPUCommandEncoder, targets: AntialiasTargets, box: PixelBox): void {
    const pass = encoder.beginComputePass({ label: 'EdgePass.pass' });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(2, targets.edgeGroup);
    // One invocation per 2×2 block; blocks start on even pixels, so one more may be needed.
    pass.dispatchWorkgroups(
      Math.ceil((box.width + 2) / (2 * WORKGROUP)),
      Math.ceil((box.height + 2) / (2 * WORKGROUP)),
    );
    pass.end();
  }
}

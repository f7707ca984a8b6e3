// The targets of one picture size, owned by the renderer and made on first use: the refine list
// (pixels the march left undecided; every frame), the anti-aliasing targets (each pixel's
// distance and the edge list; anti-aliased frames only, the distances kept for reshaded frames) and the scaled picture (frames of the
// animation loop drawn below full scale only). A scale changes the viewport, never the sizes.

import type { PixelRect } from '../scene/screen-bound';
import type { PictureLayouts } from './picture-layouts';

export const DISTANCE_FORMAT: GPUTextureFormat = 'r32float';
/** One texel per reshade tile (shaders/reshade.wgsl): whether the tile holds a hit. */
export const TILE_COVER_FORMAT: GPUTextureFormat = 'r8unorm';
/** The side of a reshade tile in pixels (RESHADE_TILE in shaders/reshade.wgsl; a unit test holds the two together). */
export const RESHADE_TILE = 32;
/** Head of a list: the indirect draw's vertexCount, instanceCount, firstVertex, firstInstance. */
const LIST_HEADER_BYTES = 16;
/** An empty list: no vertices, one instance. */
const EMPTY_LIST = new Uint32Array([0, 1, 0, 0]);

export interface TargetLayouts {
  readonly picture: PictureLayouts;
  /** The edge pass's own group (shaders/aa-edges.wgsl). */
  readonly edges: GPUBindGroupLayout;
  /** The upscale pass's own group (shaders/upscale.wgsl) and its sampler. */
  readonly upscale: GPUBindGroupLayout;
  readonly upscaleSampler: GPUSampler;
}

function listBuffer(device: GPUDevice, label: string, entries: number): GPUBuffer {
  return device.createBuffer({
    label,
    size: LIST_HEADER_BYTES + 4 * entries,
    usage: GPUBufferUsage.STORAGE | GPUBufferUsage.INDIRECT | GPUBufferUsage.COPY_DST,
  });
}

/** Each pixel's distance (-1 a miss) and the list of 2×2 blocks holding an edge pixel. */
export class AntialiasTargets {
  readonly distance: GPUTexture;
  readonly distanceView: GPUTextureView;
  readonly edgeList: GPUBuffer;
  readonly box: GPUBuffer;
  readonly edgeGroup: GPUBindGroup;
  readonly supersampleGroup: GPUBindGroup;
  readonly reshadeGroup: GPUBindGroup;
  /** Which reshade tiles hold a hit, and the tile pass's inputs. */
  readonly tileCover: GPUTexture;
  readonly tileCoverView: GPUTextureView;
  readonly tileCoverGroup: GPUBindGroup;
  /** The geometry (FramePlan.geometry) whose distances the tiles were marked from; null for none. */
  tilesFor: string | null = null;

  constructor(device: GPUDevice, width: number, height: number, layouts: TargetLayouts) {
    this.distance = device.createTexture({
      label: 'AntialiasTargets.distance',
      size: [width, height],
      format: DISTANCE_FORMAT,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING,
    });
    this.distanceView = this.distance.createView();
    // Room for every 2×2 block: a list that cannot overflow.
    this.edgeList = listBuffer(
      device,
      'AntialiasTargets.edgeList',
      Math.ceil(width / 2 + 1) * Math.ceil(height / 2 + 1),
    );
    this.box = device.createBuffer({
      label: 'AntialiasTargets.box',
      size: 16,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    this.edgeGroup = device.createBindGroup({
      label: 'AntialiasTargets.edgeGroup',
      layout: layouts.edges,
      entries: [
        { binding: 0, resource: this.distanceView },
        { binding: 1, resource: { buffer: this.edgeList } },
        { binding: 2, resource: { buffer: this.box } },
      ],
    });
    this.supersampleGroup = device.createBindGroup({
      label: 'AntialiasTargets.supersampleGroup',
      layout: layouts.picture.supersampleInputs,
      entries: [{ binding: 2, resource: { buffer: this.edgeList } }],
    });
    this.tileCover = device.createTexture({
      label: 'AntialiasTargets.tileCover',
      size: [Math.ceil(width / RESHADE_TILE), Math.ceil(height / RESHADE_TILE)],
      format: TILE_COVER_FORMAT,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING,
    });
    this.tileCoverView = this.tileCover.createView();
    this.reshadeGroup = device.createBindGroup({
      label: 'AntialiasTargets.reshadeGroup',
      layout: layouts.picture.reshadeInputs,
      entries: [
        { binding: 3, resource: this.distanceView },
        { binding: 5, resource: this.tileCoverView },
      ],
    });
    this.tileCoverGroup = device.createBindGroup({
      label: 'AntialiasTargets.tileCoverGroup',
      layout: layouts.picture.tileCoverInputs,
      entries: [{ binding: 3, resource: this.distanceView }],
    });
  }

  destroy(): void {
    this.distance.destroy();
    this.tileCover.destroy();
    this.edgeList.destroy();
    this.box.destroy();
  }
}

/** A picture-format target the loop traces into at a reduced scale, and its upscale inputs. */
export class ScaledTarget {
  readonly texture: GPUTexture;
  /** The sRGB view it is traced into and sampled through. */
  readonly view: GPUTextureView;
  readonly area: GPUBuffer;
  readonly upscaleGroup: GPUBindGroup;

  constructor(
    device: GPUDevice,
    width: number,
    height: number,
    format: GPUTextureFormat,
    viewFormat: GPUTextureFormat,
    layouts: TargetLayouts,
  ) {
    this.texture = device.createTexture({
      label: 'ScaledTarget.picture',
      size: [width, height],
      format,
      viewFormats: [viewFormat],
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING,
    });
    this.view = this.texture.createView({ format: viewFormat });
    this.area = device.createBuffer({
      label: 'ScaledTarget.area',
      size: 16,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    this.upscaleGroup = device.createBindGroup({
      label: 'ScaledTarget.upscaleGroup',
      layout: layouts.upscale,
      entries: [
        { binding: 0, resource: this.view },
        { binding: 1, resource: layouts.upscaleSampler },
        { binding: 2, resource: { buffer: this.area } },
      ],
    });
  }

  destroy(): void {
    this.texture.destroy();
    this.area.destroy();
  }
}

export class RenderTargets {
  readonly refineList: GPUBuffer;
  readonly primaryGroup: GPUBindGroup;
  readonly refineGroup: GPUBindGroup;
  /** The geometry (FramePlan.geometry) of the whole picture the distances hold; null for none. */
  heldDistances: string | null = null;
  private antialiasTargets: AntialiasTargets | null = null;
  private scaledTarget: ScaledTarget | null = null;
  private readonly boxData = new Uint32Array(4);
  private readonly areaData = new Float32Array(4);

  constructor(
    private readonly device: GPUDevice,
    readonly width: number,
    readonly height: number,
    private readonly layouts: TargetLayouts,
    /** The picture's storage format and its sRGB view format. */
    private readonly format: GPUTextureFormat,
    private readonly viewFormat: GPUTextureFormat,
  ) {
    // Room for every pixel: each is listed at most once a frame.
    this.refineList = listBuffer(device, 'RenderTargets.refineList', width * height);
    this.primaryGroup = device.createBindGroup({
      label: 'RenderTargets.primaryGroup',
      layout: layouts.picture.primaryList,
      entries: [{ binding: 0, resource: { buffer: this.refineList } }],
    });
    this.refineGroup = device.createBindGroup({
      label: 'RenderTargets.refineGroup',
      layout: layouts.picture.refineList,
      entries: [{ binding: 1, resource: { buffer: this.refineList } }],
    });
  }

  antialias(): AntialiasTargets {
    this.antialiasTargets ??= new AntialiasTargets(this.device, this.width, this.height, this.layouts);
    return this.antialiasTargets;
  }

  scaled(): ScaledTarget {
    this.scaledTarget ??= new ScaledTarget(
      this.device,
      this.width,
      this.height,
      this.format,
      this.viewFormat,
      this.layouts,
    );
    return this.scaledTarget;
  }

  /** Empties the lists and sets the traced box for the next frame (queued before its submit). */
  prepare(box: PixelRect, antialiased: boolean): void {
    this.device.queue.writeBuffer(this.refineList, 0, EMPTY_LIST);
    if (!antialiased) return;
    const targets = this.antialias();
    this.boxData.set([box.x, box.y, box.width, box.height]);
    this.device.queue.writeBuffer(targets.edgeList, 0, EMPTY_LIST);
    this.device.queue.writeBuffer(targets.box, 0, this.boxData);
  }

  /** Sets what the upscale pass stretches: `traced` pixels of the scaled target over `output`. */
  prepareUpscale(traced: { width: number; height: number }, output: { width: number; height: number }): ScaledTarget {
    const target = this.scaled();
    this.areaData.set([traced.width, traced.height, output.width, output.height]);
    this.device.queue.writeBuffer(target.area, 0, this.areaData);
    return target;
  }

  destroy(): void {
    this.refineList.destroy();
    this.antialiasTargets?.destroy();
    this.scaledTarget?.destroy();
  }
}

// The torus picture of one frame: the primary pass (every pixel of the torus's screen bound
// marched in straight-line code and shaded), the refine pass (the full search for the pixels the
// march left undecided), with anti-aliasing the edge and supersampling passes, and below full
// scale the upscale pass; for a moving frame whose surface has not moved, the reshade pass alone.
// Owns its uniforms, samplers, bind groups, pipelines and per-size targets, all made once; a frame
// writes the uniforms and encodes its passes, which share those targets, bind groups and timestamps.

import { FRAME_SIZE, writeFrameUniforms } from '../scene/frame-uniforms';
import type { FramePlan } from '../scene/frame-values';
import type { PixelRect } from '../scene/screen-bound';
import type { ShaderVariant } from '../scene/shader-variant';
import type { Filter } from '../scene/state';
import { EdgePass } from './edge-pass';
import { passTimestamps, type FrameTimestamps } from './frame-timer';
import { keptObject } from './kept-objects';
import { createPictureLayouts, type PictureLayouts } from './picture-layouts';
import { RenderTargets, type TargetLayouts } from './render-targets';
import { RENDER_SHADER_PARTS, assembleShader, compileShader } from './shader-source';
import { TorusPipelines, type PictureFormats } from './torus-pipelines';
import { UpscalePass } from './upscale-pass';

export interface EncodeOptions {
  readonly timestamps?: FrameTimestamps | undefined;
  /**
   * The part of the plan's picture the output holds, in its pixels (a band of a large export);
   * by default all of it.
   */
  readonly area?: PixelRect;
}

/**
 * Sizes whose targets are kept, so that switching between a few sizes reuses them: the still
 * canvas, each smaller buffer a moving picture is presented at, and an off-screen picture's.
 */
const KEPT_TARGET_SIZES = 8;

export class TorusRenderer {
  private readonly uniformBuffer: GPUBuffer;
  private readonly uniformData = new ArrayBuffer(FRAME_SIZE);
  private readonly samplers: Record<Filter, GPUSampler>;
  private readonly bindGroups = new WeakMap<GPUTexture, Map<Filter, GPUBindGroup>>();
  private readonly targets = new Map<string, RenderTargets>();
  /** Views of output textures by format: a kept output (an off-screen band) is viewed once. */
  private readonly views = new WeakMap<GPUTexture, Map<GPUTextureFormat, GPUTextureView>>();
  private readonly targetLayouts: TargetLayouts;

  private constructor(
    private readonly device: GPUDevice,
    private readonly formats: PictureFormats,
    private readonly layouts: PictureLayouts,
    private readonly pipelines: TorusPipelines,
    private readonly edges: EdgePass,
    private readonly upscale: UpscalePass,
  ) {
    this.uniformBuffer = device.createBuffer({
      label: 'TorusRenderer.uniforms',
      size: FRAME_SIZE,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    this.samplers = createSamplers(device);
    this.targetLayouts = {
      picture: layouts,
      edges: edges.layout,
      upscale: upscale.layout,
      upscaleSampler: upscale.sampler,
    };
  }

  /** Compiles the shaders and the pipelines of `first`; throws ShaderCompileError with file and line. */
  static async create(device: GPUDevice, formats: PictureFormats, first: ShaderVariant): Promise<TorusRenderer> {
    const shader = assembleShader(RENDER_SHADER_PARTS);
    const module = await compileShader(device, 'TorusRenderer.shader', shader);
    const layouts = createPictureLayouts(device);
    const pipelines = new TorusPipelines(device, formats, module, shader, layouts);
    const [edges, upscale] = await Promise.all([
      EdgePass.create(device),
      UpscalePass.create(device, formats.srgb),
      pipelines.prepare(first),
    ]);
    return new TorusRenderer(device, formats, layouts, pipelines, edges, upscale);
  }

  /** Builds the pipelines of `variant` once; frames can use them when this resolves. */
  async preparePipeline(variant: ShaderVariant): Promise<void> {
    await this.pipelines.prepare(variant);
  }

  isReady(variant: ShaderVariant): boolean {
    return this.pipelines.get(variant) !== undefined;
  }

  /** Builds the reshade pipeline of `variant` (the animation loop's, built off the first frame's path). */
  async prepareReshade(variant: ShaderVariant): Promise<void> {
    await this.pipelines.prepareReshade(variant);
  }

  /**
   * Whether `plan` can be drawn by the reshade pass alone into a `width`×`height` output: its
   * pipeline is built and the last anti-aliased frame of that size had the same geometry.
   */
  canReshade(plan: FramePlan, width: number, height: number): boolean {
    const held = this.targets.get(`${width}x${height}`)?.heldDistances;
    return plan.scale >= 1 && held === plan.geometry && this.isReshadeReady(plan.variant);
  }

  /** Whether the reshade pipeline of `variant` is built. */
  isReshadeReady(variant: ShaderVariant): boolean {
    return this.pipelines.reshade(variant) !== undefined;
  }

  /** `plan` shaded on the distances its geometry's last anti-aliased frame found (see canReshade). */
  encodeReshade(
    encoder: GPUCommandEncoder,
    output: GPUTexture,
    plan: FramePlan,
    pattern: GPUTexture,
    timestamps?: FrameTimestamps,
  ): void {
    const pipelines = this.pipelines.reshade(plan.variant);
    const targets = this.targetsFor(output.width, output.height);
    if (!pipelines || targets.heldDistances !== plan.geometry) throw new Error('TorusRenderer: nothing to reshade');
    const held = targets.antialias();
    writeFrameUniforms(this.uniformData, {
      ...plan.values,
      pixelOrigin: [0, 0],
      targetSize: [plan.size.width, plan.size.height],
    });
    this.device.queue.writeBuffer(this.uniformBuffer, 0, this.uniformData);
    const group = this.bindGroup(pattern, plan.filter);
    // The tiles are marked once per geometry the distances hold: its later frames find them kept.
    const marking = held.tilesFor !== plan.geometry;
    if (marking) {
      const tiles = encoder.beginRenderPass({
        label: 'TorusRenderer.tileCover',
        colorAttachments: [
          { view: held.tileCoverView, loadOp: 'clear', storeOp: 'store', clearValue: { r: 0, g: 0, b: 0, a: 0 } },
        ],
        ...passTimestamps(timestamps, { first: true, last: false }),
      });
      tiles.setPipeline(pipelines.tiles);
      tiles.setBindGroup(0, group);
      tiles.setBindGroup(1, held.tileCoverGroup);
      tiles.draw(3);
      tiles.end();
      held.tilesFor = plan.geometry;
    }
    const [r, g, b, a] = plan.clear;
    const pass = encoder.beginRenderPass({
      label: 'TorusRenderer.reshade',
      colorAttachments: [
        { view: this.view(output, this.formats.srgb), loadOp: 'clear', storeOp: 'store', clearValue: { r, g, b, a } },
      ],
      ...passTimestamps(timestamps, { first: !marking, last: true }),
    });
    const box = plan.rect;
    if (box.width > 0 && box.height > 0) {
      pass.setPipeline(pipelines.shade);
      pass.setBindGroup(0, group);
      pass.setBindGroup(1, held.reshadeGroup);
      pass.setScissorRect(box.x, box.y, box.width, box.height);
      const { width, height } = held.tileCover;
      pass.draw(6 * width * height);
    }
    pass.end();
  }

  /** The sampler of a filter mode (the ray inspector samples the pattern as the picture does). */
  sampler(filter: Filter): GPUSampler {
    return this.samplers[filter];
  }

  /** Makes the bind group for `texture` and `filter` ahead of the frames that show them. */
  prepareTexture(texture: GPUTexture, filter: Filter): void {
    this.bindGroup(texture, filter);
  }

  /**
   * Makes the targets of canvas-size frames ahead of them: with `scaled`, also the picture the
   * animation loop traces into below full scale, so that no frame makes one.
   */
  prepareTargets(width: number, height: number, options: { scaled: boolean; antialias: boolean }): void {
    const targets = this.targetsFor(width, height);
    if (options.scaled) targets.scaled();
    if (options.antialias) targets.antialias();
  }

  /** Frees the targets of every size (they are made again on the next frame). */
  releaseTargets(): void {
    for (const targets of this.targets.values()) targets.destroy();
    this.targets.clear();
  }

  /**
   * The passes of `plan` into `output` (a texture with the picture formats): cleared to the miss
   * colour, rays traced inside the plan's rectangle, undecided pixels refined, edges supersampled
   * with anti-aliasing, and a scaled plan stretched over the output.
   */
  encode(
    encoder: GPUCommandEncoder,
    output: GPUTexture,
    plan: FramePlan,
    pattern: GPUTexture,
    options: EncodeOptions = {},
  ): void {
    const pipelines = this.pipelines.get(plan.variant);
    if (!pipelines) throw new Error('TorusRenderer: the pipelines of this frame are not ready');
    const area = options.area ?? { x: 0, y: 0, width: plan.size.width, height: plan.size.height };
    const scaled = plan.scale < 1;
    const targets = this.targetsFor(output.width, output.height);
    writeFrameUniforms(this.uniformData, {
      ...plan.values,
      pixelOrigin: [area.x, area.y],
      targetSize: [area.width, area.height],
    });
    this.device.queue.writeBuffer(this.uniformBuffer, 0, this.uniformData);
    const box = shift(intersect(plan.rect, area), -area.x, -area.y);
    const antialiased = pipelines.supersample !== null;
    targets.prepare(box, antialiased);

    const picture = scaled ? targets.prepareUpscale(area, output).view : this.view(output, pipelines.format);
    const distance = antialiased ? targets.antialias().distanceView : null;
    const group = this.bindGroup(pattern, plan.filter);
    const timestamps = options.timestamps;
    /** The picture (and distance) attachments of a pass that clears them first or draws over them. */
    const attachments = (loadOp: GPULoadOp): GPURenderPassColorAttachment[] => {
      const [r, g, b, a] = plan.clear;
      const colour: GPURenderPassColorAttachment =
        loadOp === 'load'
          ? { view: picture, loadOp: 'load', storeOp: 'store' }
          : { view: picture, loadOp: 'clear', storeOp: 'store', clearValue: { r, g, b, a } };
      if (!distance) return [colour];
      return [
        colour,
        loadOp === 'load'
          ? { view: distance, loadOp: 'load', storeOp: 'store' }
          : { view: distance, loadOp: 'clear', storeOp: 'store', clearValue: { r: -1, g: 0, b: 0, a: 0 } },
      ];
    };
    const viewport = (pass: GPURenderPassEncoder) => pass.setViewport(0, 0, area.width, area.height, 0, 1);

    const primary = encoder.beginRenderPass({
      label: 'TorusRenderer.primary',
      colorAttachments: attachments('clear'),
      ...passTimestamps(timestamps, { first: true }),
    });
    if (box.width > 0 && box.height > 0) {
      viewport(primary);
      primary.setPipeline(pipelines.primary);
      primary.setBindGroup(0, group);
      primary.setBindGroup(1, targets.primaryGroup);
      primary.setScissorRect(box.x, box.y, box.width, box.height);
      primary.draw(3);
    }
    primary.end();

    const refine = encoder.beginRenderPass({
      label: 'TorusRenderer.refine',
      colorAttachments: attachments('load'),
      ...passTimestamps(timestamps, { last: !antialiased && !scaled }),
    });
    viewport(refine);
    refine.setPipeline(pipelines.refine);
    refine.setBindGroup(0, group);
    refine.setBindGroup(1, targets.refineGroup);
    refine.drawIndirect(targets.refineList, 0);
    refine.end();

    if (antialiased) {
      // The distances now hold this frame's geometry, unless it was only a band of the picture.
      const whole = area.width === plan.size.width && area.height === plan.size.height && !scaled;
      targets.heldDistances = whole ? plan.geometry : null;
    }

    if (pipelines.supersample) {
      const aa = targets.antialias();
      this.edges.encode(encoder, aa, box);
      const supersample = encoder.beginRenderPass({
        label: 'TorusRenderer.supersample',
        colorAttachments: [{ view: picture, loadOp: 'load', storeOp: 'store' }],
        ...passTimestamps(timestamps, { last: !scaled }),
      });
      viewport(supersample);
      supersample.setPipeline(pipelines.supersample);
      supersample.setBindGroup(0, group);
      supersample.setBindGroup(1, aa.supersampleGroup);
      supersample.drawIndirect(aa.edgeList, 0);
      supersample.end();
    }

    if (scaled) {
      const stampsLast = passTimestamps(timestamps, { last: true }).timestampWrites;
      this.upscale.encode(encoder, targets.scaled(), this.view(output, this.formats.srgb), stampsLast);
    }
  }

  private view(texture: GPUTexture, format: GPUTextureFormat): GPUTextureView {
    return keptObject(this.views, texture, format, () => texture.createView({ format }));
  }

  /** The targets of `width`×`height` pictures, made once and kept for the last few sizes. */
  private targetsFor(width: number, height: number): RenderTargets {
    const key = `${width}x${height}`;
    let targets = this.targets.get(key);
    if (targets) {
      this.targets.delete(key);
    } else {
      targets = new RenderTargets(
        this.device,
        width,
        height,
        this.targetLayouts,
        this.formats.plain,
        this.formats.srgb,
      );
      while (this.targets.size >= KEPT_TARGET_SIZES) {
        const [oldest, old] = this.targets.entries().next().value as [string, RenderTargets];
        old.destroy();
        this.targets.delete(oldest);
      }
    }
    this.targets.set(key, targets);
    return targets;
  }

  /** Created when a texture is first shown with a filter, then reused. */
  private bindGroup(texture: GPUTexture, filter: Filter): GPUBindGroup {
    return keptObject(this.bindGroups, texture, filter, () =>
      this.device.createBindGroup({
        label: `TorusRenderer.bindGroup(${texture.label}, ${filter})`,
        layout: this.layouts.shared,
        entries: [
          { binding: 0, resource: { buffer: this.uniformBuffer } },
          { binding: 1, resource: texture.createView() },
          { binding: 2, resource: this.samplers[filter] },
        ],
      }),
    );
  }
}

/**
 * One sampler per filter mode, all with repeat addressing so the whole-number repeats tile:
 * `nearest` (the default; the shader reads texels directly and the sampler goes unused) and
 * `linear` read level 0 only; `trilinear` blends mip levels; `anisotropic` adds up to 16 samples
 * along the footprint's long axis.
 */
function createSamplers(device: GPUDevice): Record<Filter, GPUSampler> {
  const base: GPUSamplerDescriptor = { addressModeU: 'repeat', addressModeV: 'repeat' };
  const sampler = (filter: Filter, descriptor: GPUSamplerDescriptor) =>
    device.createSampler({ ...base, ...descriptor, label: `TorusRenderer.sampler(${filter})` });
  return {
    nearest: sampler('nearest', { magFilter: 'nearest', minFilter: 'nearest', lodMaxClamp: 0 }),
    linear: sampler('linear', { magFilter: 'linear', minFilter: 'linear', lodMaxClamp: 0 }),
    trilinear: sampler('trilinear', { magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'linear' }),
    anisotropic: sampler('anisotropic', {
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

function shift(rect: PixelRect, dx: number, dy: number): PixelRect {
  return { ...rect, x: rect.x + dx, y: rect.y + dy };
}

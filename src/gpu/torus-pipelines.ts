// The torus picture's pipelines, one set per shader variant, built once when a state first needs
// them: primary (the march, one ray per pixel; with anti-aliasing it also writes each pixel's
// distance), refine (the full search for the pixels the march left undecided) and, with
// anti-aliasing, supersample (the listed edge blocks, 8 rays per pixel); apart, for the animation
// loop, reshade (a moving frame shaded on the last anti-aliased frame's distances, and the tile
// pass, shared by every variant, that marks which tiles of those distances hold a hit). The shaded
// view renders through the sRGB view of its target, the debug views through the plain one.

import { overrideConstants, variantKey, type ShaderVariant } from '../scene/shader-variant';
import type { PictureLayouts } from './picture-layouts';
import { DISTANCE_FORMAT, TILE_COVER_FORMAT } from './render-targets';
import { pipelineConstants, type AssembledShader } from './shader-source';

export interface VariantPipelines {
  readonly primary: GPURenderPipeline;
  readonly refine: GPURenderPipeline;
  readonly supersample: GPURenderPipeline | null;
  /** The format the picture is rendered through. */
  readonly format: GPUTextureFormat;
}

export interface ReshadePipelines {
  readonly shade: GPURenderPipeline;
  readonly tiles: GPURenderPipeline;
}

/** The picture formats: the canvas's storage format and its sRGB view. */
export interface PictureFormats {
  readonly plain: GPUTextureFormat;
  readonly srgb: GPUTextureFormat;
}

const TILE_PASS = 'tiles';

export class TorusPipelines {
  private readonly sets = new BuiltOnce<VariantPipelines>();
  private readonly reshades = new BuiltOnce<GPURenderPipeline>();
  private readonly tileCovers = new BuiltOnce<GPURenderPipeline>();

  constructor(
    private readonly device: GPUDevice,
    private readonly formats: PictureFormats,
    private readonly module: GPUShaderModule,
    private readonly shader: AssembledShader,
    private readonly layouts: PictureLayouts,
  ) {}

  get(variant: ShaderVariant): VariantPipelines | undefined {
    return this.sets.get(variantKey(variant));
  }

  prepare(variant: ShaderVariant): Promise<VariantPipelines> {
    const key = variantKey(variant);
    return this.sets.prepare(key, () => this.build(variant, key));
  }

  /** The reshade pipelines of `variant`, once built. */
  reshade(variant: ShaderVariant): ReshadePipelines | undefined {
    const shade = this.reshades.get(variantKey(variant));
    const tiles = this.tileCovers.get(TILE_PASS);
    return shade && tiles ? { shade, tiles } : undefined;
  }

  async prepareReshade(variant: ShaderVariant): Promise<void> {
    const key = variantKey(variant);
    const shade = this.reshades.prepare(key, () => {
      const format = this.format(variant);
      const constants = pipelineConstants(this.shader, overrideConstants(variant));
      return this.device.createRenderPipelineAsync({
        label: `TorusPipelines.reshade(${key})`,
        layout: this.layouts.reshade,
        vertex: { module: this.module, entryPoint: 'reshadeTileVertex', constants },
        fragment: { module: this.module, entryPoint: 'reshadeMain', targets: [{ format }], constants },
        primitive: { topology: 'triangle-list' },
      });
    });
    const tiles = this.tileCovers.prepare(TILE_PASS, () =>
      this.device.createRenderPipelineAsync({
        label: 'TorusPipelines.tileCover',
        layout: this.layouts.tileCover,
        vertex: { module: this.module, entryPoint: 'fullscreenVertex' },
        fragment: { module: this.module, entryPoint: 'coverTileMain', targets: [{ format: TILE_COVER_FORMAT }] },
        primitive: { topology: 'triangle-list' },
      }),
    );
    await Promise.all([shade, tiles]);
  }

  private format(variant: ShaderVariant): GPUTextureFormat {
    return variant.view === 'shaded' ? this.formats.srgb : this.formats.plain;
  }

  private async build(variant: ShaderVariant, key: string): Promise<VariantPipelines> {
    const constants = pipelineConstants(this.shader, overrideConstants(variant));
    const format = this.format(variant);
    const colour: GPUColorTargetState[] = variant.aa ? [{ format }, { format: DISTANCE_FORMAT }] : [{ format }];
    const pipeline = (
      name: string,
      layout: GPUPipelineLayout,
      vertexEntry: string,
      fragmentEntry: string,
      targets: GPUColorTargetState[],
    ) =>
      this.device.createRenderPipelineAsync({
        label: `TorusPipelines.${name}(${key})`,
        layout,
        vertex: { module: this.module, entryPoint: vertexEntry, constants },
        fragment: { module: this.module, entryPoint: fragmentEntry, targets, constants },
        primitive: { topology: 'triangle-list' },
      });
    const withDistance = variant.aa ? 'WithDistance' : '';
    const primary = pipeline('primary', this.layouts.primary, 'fullscreenVertex', `primaryMain${withDistance}`, colour);
    const refine = pipeline('refine', this.layouts.refine, 'refineVertex', `refineMain${withDistance}`, colour);
    const supersample = variant.aa
      ? pipeline('supersample', this.layouts.supersample, 'edgeBlockVertex', 'supersampleMain', [{ format }])
      : Promise.resolve(null);
    return { primary: await primary, refine: await refine, supersample: await supersample, format };
  }
}

/** Objects built once per key: the first ask starts the build, a failed one may be asked again. */
class BuiltOnce<T> {
  private readonly pending = new Map<string, Promise<T>>();
  private readonly built = new Map<string, T>();

  get(key: string): T | undefined {
    return this.built.get(key);
  }

  prepare(key: string, build: () => Promise<T>): Promise<T> {
    let pending = this.pending.get(key);
    if (!pending) {
      pending = build().then((value) => {
        this.built.set(key, value);
        return value;
      });
      pending.catch(() => this.pending.delete(key));
      this.pending.set(key, pending);
    }
    return pending;
  }
}

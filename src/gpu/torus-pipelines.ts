// The torus pass's pipelines, one set per shader variant, built once when a state first needs
// them: the primary pipeline (one ray per pixel; with anti-aliasing it also writes each pixel's
// distance) and, with anti-aliasing, the supersampled pipeline, drawn as one quad per listed
// edge pixel.

import { overrideConstants, variantKey, type ShaderVariant } from '../scene/shader-variant';
import { DISTANCE_FORMAT } from './edge-pass';

export interface VariantPipelines {
  readonly primary: GPURenderPipeline;
  readonly supersampled: GPURenderPipeline | null;
}

export class TorusPipelines {
  private readonly pending = new Map<string, Promise<VariantPipelines>>();
  private readonly built = new Map<string, VariantPipelines>();

  constructor(
    private readonly device: GPUDevice,
    private readonly format: GPUTextureFormat,
    private readonly module: GPUShaderModule,
    private readonly layout: GPUPipelineLayout,
    /** Adds the edge list (group 1) for the supersampled pipeline. */
    private readonly supersampledLayout: GPUPipelineLayout,
  ) {}

  get(variant: ShaderVariant): VariantPipelines | undefined {
    return this.built.get(variantKey(variant));
  }

  prepare(variant: ShaderVariant): Promise<VariantPipelines> {
    const key = variantKey(variant);
    let pending = this.pending.get(key);
    if (!pending) {
      pending = this.build(variant, key).then((pipelines) => {
        this.built.set(key, pipelines);
        return pipelines;
      });
      pending.catch(() => this.pending.delete(key));
      this.pending.set(key, pending);
    }
    return pending;
  }

  private async build(variant: ShaderVariant, key: string): Promise<VariantPipelines> {
    const constants = overrideConstants(variant);
    const stage = (entryPoint: string, targets: GPUColorTargetState[]): GPUFragmentState => ({
      module: this.module,
      entryPoint,
      targets,
      constants,
    });
    const base = {
      layout: this.layout,
      vertex: { module: this.module, entryPoint: 'fullscreenVertex' },
      primitive: { topology: 'triangle-list' as const },
    };
    const primary = this.device.createRenderPipelineAsync({
      ...base,
      label: `TorusPipelines.primary(${key})`,
      fragment: variant.aa
        ? stage('fragmentMainWithDistance', [{ format: this.format }, { format: DISTANCE_FORMAT }])
        : stage('fragmentMain', [{ format: this.format }]),
    });
    const supersampled = variant.aa
      ? this.device.createRenderPipelineAsync({
          ...base,
          label: `TorusPipelines.supersampled(${key})`,
          layout: this.supersampledLayout,
          vertex: { module: this.module, entryPoint: 'edgeQuadVertex' },
          fragment: stage('fragmentMainSupersampled', [{ format: this.format }]),
        })
      : Promise.resolve(null);
    return { primary: await primary, supersampled: await supersampled };
  }
}

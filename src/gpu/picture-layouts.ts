// The bind-group and pipeline layouts of the torus picture's passes, made once per device: group 0
// is shared (shaders/bindings.wgsl: frame uniforms, pattern texture, sampler); each render pass
// has its own group 1, declared beside its entry points (primary.wgsl, refine.wgsl,
// supersample.wgsl, reshade.wgsl), with its own binding numbers, so all live in one module.

export interface PictureLayouts {
  readonly shared: GPUBindGroupLayout;
  /** primary.wgsl: the refine list it appends to. */
  readonly primaryList: GPUBindGroupLayout;
  /** refine.wgsl: the refine list it draws. */
  readonly refineList: GPUBindGroupLayout;
  /** supersample.wgsl: the edge list it draws. */
  readonly supersampleInputs: GPUBindGroupLayout;
  /** reshade.wgsl: the distances of the last anti-aliased frame, and which tiles hold a hit. */
  readonly reshadeInputs: GPUBindGroupLayout;
  /** reshade.wgsl's tile pass: the distances it marks the tiles from. */
  readonly tileCoverInputs: GPUBindGroupLayout;
  readonly primary: GPUPipelineLayout;
  readonly refine: GPUPipelineLayout;
  readonly supersample: GPUPipelineLayout;
  readonly reshade: GPUPipelineLayout;
  readonly tileCover: GPUPipelineLayout;
}

export function createPictureLayouts(device: GPUDevice): PictureLayouts {
  const { VERTEX, FRAGMENT } = GPUShaderStage;
  const shared = device.createBindGroupLayout({
    label: 'PictureLayouts.shared',
    entries: [
      { binding: 0, visibility: VERTEX | FRAGMENT, buffer: { type: 'uniform' } },
      { binding: 1, visibility: FRAGMENT, texture: { sampleType: 'float' } },
      { binding: 2, visibility: FRAGMENT, sampler: { type: 'filtering' } },
    ],
  });
  const primaryList = device.createBindGroupLayout({
    label: 'PictureLayouts.primaryList',
    entries: [{ binding: 0, visibility: FRAGMENT, buffer: { type: 'storage' } }],
  });
  const refineList = device.createBindGroupLayout({
    label: 'PictureLayouts.refineList',
    entries: [{ binding: 1, visibility: VERTEX, buffer: { type: 'read-only-storage' } }],
  });
  const supersampleInputs = device.createBindGroupLayout({
    label: 'PictureLayouts.supersampleInputs',
    entries: [{ binding: 2, visibility: VERTEX, buffer: { type: 'read-only-storage' } }],
  });
  const heldDistance: GPUBindGroupLayoutEntry = {
    binding: 3,
    visibility: FRAGMENT,
    texture: { sampleType: 'unfilterable-float' },
  };
  const reshadeInputs = device.createBindGroupLayout({
    label: 'PictureLayouts.reshadeInputs',
    entries: [heldDistance, { binding: 5, visibility: VERTEX, texture: { sampleType: 'unfilterable-float' } }],
  });
  const tileCoverInputs = device.createBindGroupLayout({
    label: 'PictureLayouts.tileCoverInputs',
    entries: [heldDistance],
  });
  const layout = (label: string, group1: GPUBindGroupLayout) =>
    device.createPipelineLayout({ label: `PictureLayouts.${label}`, bindGroupLayouts: [shared, group1] });
  return {
    shared,
    primaryList,
    refineList,
    supersampleInputs,
    reshadeInputs,
    tileCoverInputs,
    primary: layout('primary', primaryList),
    refine: layout('refine', refineList),
    supersample: layout('supersample', supersampleInputs),
    reshade: layout('reshade', reshadeInputs),
    tileCover: layout('tileCover', tileCoverInputs),
  };
}

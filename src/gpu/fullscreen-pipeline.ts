// A pipeline that covers its whole target with the full-screen triangle of shaders/fullscreen.wgsl
// and one fragment entry point, its bind-group layout taken from the shader: the mip levels and
// the benchmark floor are drawn this way.

export function createFullscreenPipeline(
  device: GPUDevice,
  label: string,
  module: GPUShaderModule,
  fragmentEntryPoint: string,
  format: GPUTextureFormat,
): Promise<GPURenderPipeline> {
  return device.createRenderPipelineAsync({
    label,
    layout: 'auto',
    vertex: { module, entryPoint: 'fullscreenVertex' },
    fragment: { module, entryPoint: fragmentEntryPoint, targets: [{ format }] },
    primitive: { topology: 'triangle-list' },
  });
}

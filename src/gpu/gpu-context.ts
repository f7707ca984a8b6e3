// Acquires the WebGPU adapter and device, saying exactly what is missing when one cannot be had.

export class GpuUnavailableError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'GpuUnavailableError';
  }
}

export interface GpuContext {
  readonly adapter: GPUAdapter;
  readonly device: GPUDevice;
  /** The device can write GPU timestamps (`timestamp-query`). */
  readonly timestamps: boolean;
  readonly canvasFormat: GPUTextureFormat;
}

const BROWSERS = 'Try a current Chrome, Edge or Safari, or Firefox 141+ on Windows.';

export async function requestGpu(): Promise<GpuContext> {
  const gpu = typeof navigator === 'undefined' ? undefined : navigator.gpu;
  if (!gpu) {
    throw new GpuUnavailableError(`This browser does not offer WebGPU (navigator.gpu is missing). ${BROWSERS}`);
  }
  let adapter: GPUAdapter | null;
  try {
    adapter = await gpu.requestAdapter();
  } catch (error) {
    throw new GpuUnavailableError(`WebGPU could not look for a GPU adapter: ${String(error)}. ${BROWSERS}`);
  }
  if (!adapter) {
    throw new GpuUnavailableError(
      `WebGPU is present but found no GPU adapter (it may be disabled or the GPU blocklisted). ${BROWSERS}`,
    );
  }
  const timestamps = adapter.features.has('timestamp-query');
  let device: GPUDevice;
  try {
    device = await adapter.requestDevice({
      label: 'TorusTracer.device',
      requiredFeatures: timestamps ? ['timestamp-query'] : [],
      requiredLimits: { maxTextureDimension2D: adapter.limits.maxTextureDimension2D },
    });
  } catch (error) {
    throw new GpuUnavailableError(`The GPU adapter would not create a WebGPU device: ${String(error)}`);
  }
  return { adapter, device, timestamps, canvasFormat: gpu.getPreferredCanvasFormat() };
}

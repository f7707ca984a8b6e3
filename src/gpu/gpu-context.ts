// Acquires the WebGPU adapter and device, saying exactly what is missing when one cannot be had.
// A GPU process that is still starting (the first WebGPU page of a fresh browser) may answer with
// no adapter: the request is retried a few times, a couple of seconds in all, before giving up.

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

/** Pauses before the 2nd, 3rd, … request: 2.25 s in all before the no-adapter message. */
export const RETRY_DELAYS_MS: readonly number[] = [250, 500, 1500];

const BROWSERS = 'Try a current Chrome, Edge or Safari, or Firefox 141+ on Windows.';

const pause = (ms: number): Promise<void> => new Promise((resolve) => setTimeout(resolve, ms));

/** One try: an adapter and its device, or the reason there is none. */
async function tryOnce(gpu: GPU): Promise<GpuContext | GpuUnavailableError> {
  let adapter: GPUAdapter | null;
  try {
    adapter = await gpu.requestAdapter();
  } catch (error) {
    return new GpuUnavailableError(`WebGPU could not look for a GPU adapter: ${String(error)}. ${BROWSERS}`);
  }
  if (!adapter) {
    return new GpuUnavailableError(
      `WebGPU is present but found no GPU adapter (it may be disabled or the GPU blocklisted). ${BROWSERS}`,
    );
  }
  const timestamps = adapter.features.has('timestamp-query');
  try {
    const device = await adapter.requestDevice({
      label: 'TorusTracer.device',
      requiredFeatures: timestamps ? ['timestamp-query'] : [],
      requiredLimits: { maxTextureDimension2D: adapter.limits.maxTextureDimension2D },
    });
    return { adapter, device, timestamps, canvasFormat: gpu.getPreferredCanvasFormat() };
  } catch (error) {
    return new GpuUnavailableError(`The GPU adapter would not create a WebGPU device: ${String(error)}`);
  }
}

/**
 * The adapter and device, retried after each delay of `delays` (a fresh adapter each time, since a
 * failed one cannot be asked again); throws the last reason once every try has failed.
 */
export async function requestGpu(
  gpu: GPU | undefined = typeof navigator === 'undefined' ? undefined : navigator.gpu,
  delays: readonly number[] = RETRY_DELAYS_MS,
  wait: (ms: number) => Promise<void> = pause,
): Promise<GpuContext> {
  if (!gpu) {
    throw new GpuUnavailableError(`This browser does not offer WebGPU (navigator.gpu is missing). ${BROWSERS}`);
  }
  let outcome = await tryOnce(gpu);
  for (const delay of delays) {
    if (!(outcome instanceof GpuUnavailableError)) break;
    console.warn(`${outcome.message} Trying again in ${delay} ms.`);
    await wait(delay);
    outcome = await tryOnce(gpu);
  }
  if (outcome instanceof GpuUnavailableError) throw outcome;
  return outcome;
}

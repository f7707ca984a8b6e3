// Acquiring the GPU with a GPU process that answers late: requestGpu retries after each of its
// delays, with a fresh adapter each time, and gives up with the last reason only when every try
// has failed. A fake navigator.gpu stands in for the browser; the pauses are recorded, not slept.

import { describe, expect, it, vi } from 'vitest';
import { GpuUnavailableError, RETRY_DELAYS_MS, requestGpu } from '../../../src/gpu/gpu-context';

type Answer = 'null' | 'throw' | 'adapter' | 'device fails';

/** A fake GPU whose requestAdapter calls answer in turn from `answers` (the last one repeats). */
function fakeGpu(answers: Answer[]) {
  let calls = 0;
  const device = { label: 'fake device' } as unknown as GPUDevice;
  const gpu = {
    getPreferredCanvasFormat: () => 'rgba8unorm' as GPUTextureFormat,
    requestAdapter: () => {
      const answer = answers[Math.min(calls, answers.length - 1)];
      calls += 1;
      if (answer === 'null') return Promise.resolve(null);
      if (answer === 'throw') return Promise.reject(new Error('A valid external Instance reference no longer exists.'));
      return Promise.resolve({
        features: new Set(['timestamp-query']),
        limits: { maxTextureDimension2D: 8192 },
        requestDevice: () =>
          answer === 'device fails' ? Promise.reject(new Error('device refused')) : Promise.resolve(device),
      } as unknown as GPUAdapter);
    },
  } as unknown as GPU;
  return { gpu, device, calls: () => calls };
}

/** Records each pause instead of sleeping it. */
function recordPauses() {
  const pauses: number[] = [];
  return { pauses, wait: (ms: number) => (pauses.push(ms), Promise.resolve()) };
}

describe('requestGpu', () => {
  vi.spyOn(console, 'warn').mockImplementation(() => undefined);

  it('takes the first adapter when there is one, without pausing', async () => {
    const fake = fakeGpu(['adapter']);
    const { pauses, wait } = recordPauses();
    const context = await requestGpu(fake.gpu, RETRY_DELAYS_MS, wait);
    expect(context.device).toBe(fake.device);
    expect(context.timestamps).toBe(true);
    expect(fake.calls()).toBe(1);
    expect(pauses).toEqual([]);
  });

  it('rides out a GPU process that answers null, then throws, then has an adapter', async () => {
    const fake = fakeGpu(['null', 'throw', 'adapter']);
    const { pauses, wait } = recordPauses();
    const context = await requestGpu(fake.gpu, RETRY_DELAYS_MS, wait);
    expect(context.device).toBe(fake.device);
    expect(fake.calls()).toBe(3);
    expect(pauses).toEqual(RETRY_DELAYS_MS.slice(0, 2));
  });

  it('asks a fresh adapter when a device cannot be made', async () => {
    const fake = fakeGpu(['device fails', 'adapter']);
    const context = await requestGpu(fake.gpu, RETRY_DELAYS_MS, recordPauses().wait);
    expect(context.device).toBe(fake.device);
    expect(fake.calls()).toBe(2);
  });

  it('gives up with the no-adapter message after every delay, a few seconds in all', async () => {
    const fake = fakeGpu(['null']);
    const { pauses, wait } = recordPauses();
    const failure = requestGpu(fake.gpu, RETRY_DELAYS_MS, wait);
    await expect(failure).rejects.toThrow(GpuUnavailableError);
    await expect(failure).rejects.toThrow(/found no GPU adapter/);
    expect(fake.calls()).toBe(RETRY_DELAYS_MS.length + 1);
    expect(pauses).toEqual(RETRY_DELAYS_MS);
    const total = RETRY_DELAYS_MS.reduce((a, b) => a + b, 0);
    expect(total).toBeGreaterThanOrEqual(1000);
    expect(total).toBeLessThanOrEqual(5000);
  });

  it('does not retry where the browser has no WebGPU at all', async () => {
    const { pauses, wait } = recordPauses();
    await expect(requestGpu(undefined, RETRY_DELAYS_MS, wait)).rejects.toThrow(/navigator\.gpu is missing/);
    expect(pauses).toEqual([]);
  });
});

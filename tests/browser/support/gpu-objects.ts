// The one GPU-object counter of the browser tests: before the page's script runs, the WebGPU
// prototypes are wrapped so that every queue submission, every create* call of GPUDevice and
// GPUTexture (by method name) and every destroy() of a buffer, texture or query set (by type) is
// counted. The counts are read from the page at any moment; the tests compare two readings.

import type { Page } from 'puppeteer-core';

/** By name: `submit`, `createBuffer`…, `createView`, `destroy:buffer`, `destroy:texture`, `destroy:querySet`. */
export type GpuCounts = Readonly<Record<string, number>> & { readonly submit: number };

/** Made anew for every frame by design (WebGPU has no reusable command encoder or swap-chain view). */
export const PER_FRAME_CREATIONS: readonly string[] = ['createCommandEncoder', 'createView'];

/** Objects that can be destroy()ed, by creator; the rest (pipelines, bind groups, samplers…) live for good. */
const DESTROYABLE = { createBuffer: 'buffer', createTexture: 'texture', createQuerySet: 'querySet' } as const;

/** Starts counting in every document `page` loads from now on. */
export async function countGpuObjects(page: Page): Promise<void> {
  await page.evaluateOnNewDocument(() => {
    const counts: Record<string, number> = { submit: 0 };
    (window as unknown as { gpuCounts: Record<string, number> }).gpuCounts = counts;
    const bump = (name: string) => (counts[name] = (counts[name] ?? 0) + 1);
    // eslint-disable-next-line @typescript-eslint/unbound-method -- the wrapper calls it with its own `this`
    const submit = GPUQueue.prototype.submit;
    GPUQueue.prototype.submit = function (this: GPUQueue, buffers: Iterable<GPUCommandBuffer>) {
      bump('submit');
      return submit.call(this, buffers);
    };
    for (const proto of [GPUDevice.prototype, GPUTexture.prototype] as unknown as Record<string, unknown>[]) {
      for (const name of Object.getOwnPropertyNames(proto)) {
        // Descriptors, not properties: the prototype's getters throw without an object.
        const original: unknown = Object.getOwnPropertyDescriptor(proto, name)?.value;
        if (!name.startsWith('create') || typeof original !== 'function') continue;
        proto[name] = function (this: unknown, ...args: unknown[]) {
          bump(name);
          return (original as (...a: unknown[]) => unknown).apply(this, args);
        };
      }
    }
    for (const [type, proto] of [
      ['buffer', GPUBuffer.prototype],
      ['texture', GPUTexture.prototype],
      ['querySet', GPUQuerySet.prototype],
    ] as const) {
      // eslint-disable-next-line @typescript-eslint/unbound-method -- the wrapper calls it with its own `this`
      const destroy = proto.destroy;
      (proto as { destroy: () => void }).destroy = function (this: unknown) {
        bump(`destroy:${type}`);
        return destroy.call(this as never);
      };
    }
  });
}

/** The counts so far. */
export const gpuCounts = (page: Page): Promise<GpuCounts> =>
  page.evaluate(() => ({ ...(window as unknown as { gpuCounts: GpuCounts }).gpuCounts }));

/** What was created between two readings, by method (those at 0 left out), except `ignored`. */
export function createdBetween(
  before: GpuCounts,
  after: GpuCounts,
  ignored: readonly string[] = PER_FRAME_CREATIONS,
): Record<string, number> {
  return Object.fromEntries(
    Object.entries(after)
      .filter(([name]) => name.startsWith('create') && !ignored.includes(name))
      .map(([name, n]): [string, number] => [name, n - (before[name] ?? 0)])
      .filter(([, n]) => n !== 0),
  );
}

/** Buffers, textures and query sets alive by the counts: created minus destroyed. */
export function liveObjects(counts: GpuCounts): number {
  return Object.entries(DESTROYABLE).reduce(
    (sum, [creator, type]) => sum + (counts[creator] ?? 0) - (counts[`destroy:${type}`] ?? 0),
    0,
  );
}

/** Creations of objects without destroy() (pipelines, bind groups, samplers, modules, layouts). */
export function permanentObjects(counts: GpuCounts): number {
  return Object.entries(counts)
    .filter(([name]) => name.startsWith('create') && !(name in DESTROYABLE) && !PER_FRAME_CREATIONS.includes(name))
    .reduce((sum, [, n]) => sum + n, 0);
}

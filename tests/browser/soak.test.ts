// Soak: 5000 frames while the pattern, the texture switch, the view, the filter and the canvas
// size change every few frames. After a warm-up that has met every combination, no GPU object is
// created that is not destroyed again (buffers and textures are counted by creation and by
// destroy(); pipelines, bind groups and samplers have no destroy, so they must not be created at
// all), the JS heap grows by less than 5 MB, and nothing reaches the console as an error.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession } from './support/browser-session';

const FRAMES = 5000;
const WARM_UP = 1000;
const CHUNK = 500;
const SWITCH_EVERY = 4;

/** Counts creations by method name and destroy() calls by object type. */
async function countGpuObjects(page: Page): Promise<void> {
  await page.evaluateOnNewDocument(() => {
    const counts: Record<string, number> = {};
    (window as unknown as { gpuObjects: Record<string, number> }).gpuObjects = counts;
    const bump = (name: string) => (counts[name] = (counts[name] ?? 0) + 1);
    const device = GPUDevice.prototype as unknown as Record<string, unknown>;
    for (const name of Object.getOwnPropertyNames(GPUDevice.prototype)) {
      // Read descriptors, not properties: the prototype's getters throw without a device.
      const original: unknown = Object.getOwnPropertyDescriptor(GPUDevice.prototype, name)?.value;
      if (!name.startsWith('create') || typeof original !== 'function') continue;
      device[name] = function (this: GPUDevice, ...args: unknown[]) {
        bump(name);
        return (original as (...a: unknown[]) => unknown).apply(this, args);
      };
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

const gpuObjects = (page: Page) =>
  page.evaluate(() => ({ ...(window as unknown as { gpuObjects: Record<string, number> }).gpuObjects }));

/** Objects alive by the counts: buffers, textures and query sets created minus destroyed. */
function live(counts: Record<string, number>): number {
  const made = (counts.createBuffer ?? 0) + (counts.createTexture ?? 0) + (counts.createQuerySet ?? 0);
  const gone = (counts['destroy:buffer'] ?? 0) + (counts['destroy:texture'] ?? 0) + (counts['destroy:querySet'] ?? 0);
  return made - gone;
}

/** Creations of objects without destroy(): pipelines, bind groups, samplers, modules, layouts. */
function permanent(counts: Record<string, number>): number {
  return Object.entries(counts)
    .filter(
      ([name]) =>
        name.startsWith('create') &&
        !['createBuffer', 'createTexture', 'createQuerySet', 'createCommandEncoder', 'createView'].includes(name),
    )
    .reduce((sum, [, n]) => sum + n, 0);
}

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

describe('soak', () => {
  it(`draws ${FRAMES} frames while switching settings, without growing`, async () => {
    const app = await session.open('size=64x64&animate=0', { beforeNavigation: countGpuObjects });
    const cdp = await app.page.createCDPSession();
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    let afterWarmUp: { counts: Record<string, number>; heap: number } | null = null;
    const started = Date.now();
    for (let done = 0; done < FRAMES; done += CHUNK) {
      await app.page.evaluate(
        async (from, count, every) => {
          const patterns = ['checkered', 'geometric', 'waves'];
          const views = ['shaded', 'normal', 'mask', 'uv', 'depth', 'shadow'];
          const filters = ['nearest', 'linear', 'trilinear', 'anisotropic'];
          const sizes = ['64x64', '80x60', '48x96'];
          for (let frame = from; frame < from + count; frame++) {
            const step = Math.floor(frame / every);
            if (frame % every === 0) {
              // One setting changes at each step, in turn; each cycles through its values.
              const turn = Math.floor(step / 5);
              const changes = [
                { pattern: patterns[turn % patterns.length] },
                { texture: turn % 2 === 0 ? '0' : '1' },
                { view: views[turn % views.length] },
                { filter: filters[turn % filters.length] },
                { size: sizes[turn % sizes.length] },
              ];
              await window.torusApp.set(changes[step % 5] as unknown as Record<string, string>);
            }
            await window.torusApp.frame();
          }
        },
        done,
        CHUNK,
        SWITCH_EVERY,
      );
      if (done + CHUNK === WARM_UP) afterWarmUp = { counts: await gpuObjects(app.page), heap: await heap() };
    }
    const end = { counts: await gpuObjects(app.page), heap: await heap() };
    const warm = afterWarmUp!;
    const report = {
      frames: FRAMES,
      seconds: (Date.now() - started) / 1000,
      liveGpuObjects: [live(warm.counts), live(end.counts)],
      permanentCreatedAfterWarmUp: permanent(end.counts) - permanent(warm.counts),
      heapGrowthMB: (end.heap - warm.heap) / 1024 / 1024,
    };
    console.log(`soak: ${JSON.stringify(report)}`);
    expect(live(end.counts), `buffers and textures alive: ${JSON.stringify(end.counts)}`).toBeLessThanOrEqual(
      live(warm.counts),
    );
    expect(report.permanentCreatedAfterWarmUp).toBe(0);
    expect(report.heapGrowthMB).toBeLessThan(5);
    expect(app.problems).toEqual([]);
    await app.page.close();
  }, 900_000);
});

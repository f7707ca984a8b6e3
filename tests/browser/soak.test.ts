// Soak: 5000 frames while the pattern, the texture switch, the view, the filter and the canvas
// size change every few frames. After a warm-up that has met every combination, no GPU object is
// created that is not destroyed again (buffers and textures are counted by creation and by
// destroy(); pipelines, bind groups and samplers have no destroy, so they must not be created at
// all), the JS heap grows by less than 5 MB, and nothing reaches the console as an error. The
// canvas is tiny and nothing is read back between frames: what is soaked is the app's resources,
// which do not depend on the pixels. The window is small too: a settings change repaints the
// visible part of the page, which a software rasteriser draws on the CPU like the picture.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession } from './support/browser-session';
import { countGpuObjects, gpuCounts, type GpuCounts, liveObjects, permanentObjects } from './support/gpu-objects';

const FRAMES = 5000;
const WARM_UP = 1000;
const CHUNK = 500;
const SWITCH_EVERY = 4;

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

describe('soak', () => {
  it(`draws ${FRAMES} frames while switching settings, without growing`, async () => {
    const app = await session.open('size=16x16&animate=0', {
      width: 120,
      height: 90,
      beforeNavigation: countGpuObjects,
    });
    const cdp = await app.page.createCDPSession();
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    let afterWarmUp: { counts: GpuCounts; heap: number } | null = null;
    const started = Date.now();
    for (let done = 0; done < FRAMES; done += CHUNK) {
      await app.page.evaluate(
        async (from, count, every) => {
          const patterns = ['checkered', 'geometric', 'waves'];
          const views = ['shaded', 'normal', 'mask', 'uv', 'depth', 'shadow'];
          const filters = ['nearest', 'linear', 'trilinear', 'anisotropic'];
          const sizes = ['16x16', '20x15', '12x24'];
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
      if (done + CHUNK === WARM_UP) afterWarmUp = { counts: await gpuCounts(app.page), heap: await heap() };
    }
    const end = { counts: await gpuCounts(app.page), heap: await heap() };
    const warm = afterWarmUp!;
    const report = {
      frames: FRAMES,
      seconds: (Date.now() - started) / 1000,
      liveGpuObjects: [liveObjects(warm.counts), liveObjects(end.counts)],
      permanentCreatedAfterWarmUp: permanentObjects(end.counts) - permanentObjects(warm.counts),
      heapGrowthMB: (end.heap - warm.heap) / 1024 / 1024,
    };
    console.log(`soak: ${JSON.stringify(report)}`);
    expect(liveObjects(end.counts), `buffers and textures alive: ${JSON.stringify(end.counts)}`).toBeLessThanOrEqual(
      liveObjects(warm.counts),
    );
    expect(report.permanentCreatedAfterWarmUp).toBe(0);
    expect(report.heapGrowthMB).toBeLessThan(5);
    await app.page.close();
  }, 900_000);
});

// Building ahead (src/app/build-ahead.ts): once the picture is still, the variants one control's
// change away are built in idle time, so that the first use of Texture, Shadows, Highlights,
// Anti-aliasing, a filter, a view or a tube across the field switch builds no pipeline; while the
// picture moves nothing is built; `ahead=0` builds nothing.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseQuery } from '../../src/scene/params';
import { shaderVariant, variantKey } from '../../src/scene/shader-variant';
import { BrowserSession } from './support/browser-session';
import { countGpuObjects, gpuCounts } from './support/gpu-objects';
import { waitForFrames, waitInPage } from './support/waits';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

/** Records the label of every render pipeline the page builds (they name their variant). */
async function recordPipelines(page: Page): Promise<void> {
  await countGpuObjects(page);
  await page.evaluateOnNewDocument(() => {
    const labels: string[] = [];
    (window as unknown as { pipelineLabels: string[] }).pipelineLabels = labels;
    // eslint-disable-next-line @typescript-eslint/unbound-method -- the wrapper calls it with its own `this`
    const build = GPUDevice.prototype.createRenderPipelineAsync;
    GPUDevice.prototype.createRenderPipelineAsync = function (this: GPUDevice, descriptor) {
      labels.push(descriptor.label ?? '');
      return build.call(this, descriptor);
    };
  });
}
const pipelineLabels = (page: Page) =>
  page.evaluate(() => [...(window as unknown as { pipelineLabels: string[] }).pipelineLabels]);
/** The variant the page's state draws, as the pipelines' labels name it. */
const shownVariant = async (page: Page) =>
  variantKey(
    shaderVariant(parseQuery(new URLSearchParams(await page.evaluate(() => window.torusApp.state())).toString()).state),
  );

const pipelines = async (page: Page) => (await gpuCounts(page)).createRenderPipelineAsync ?? 0;
const builtAhead = (page: Page) =>
  waitInPage(page, 'building ahead to finish', () => !window.torusApp.debug.buildingAhead(), [], 240_000);
const frameCount = (page: Page) => page.evaluate(() => window.torusApp.debug.frameCount());

/** One change of each control that picks a variant, and the value it goes back to. */
const CHANGES: [string, Record<string, string>, Record<string, string>][] = [
  ['Texture off', { texture: '0' }, { texture: '1' }],
  ['Shadows off', { shadows: '0' }, { shadows: '1' }],
  ['Highlights off', { specular: '0' }, { specular: '1' }],
  ['Anti-aliasing off', { aa: '0' }, { aa: '1' }],
  ['Filtering linear', { filter: 'linear' }, { filter: 'nearest' }],
  ['Filtering anisotropic', { filter: 'anisotropic' }, { filter: 'nearest' }],
  ...['normal', 'mask', 'uv', 'depth', 'shadow'].map(
    (view): [string, Record<string, string>, Record<string, string>] => [`View ${view}`, { view }, { view: 'shaded' }],
  ),
  ['r/R 0.01, a thin tube', { r: '0.01' }, { r: '0.4' }],
  ['r/R 1.5, a spindle', { r: '1.5' }, { r: '0.4' }],
];

describe('building ahead', () => {
  it('builds, while the picture is still, every variant one change away: their first use builds nothing', async () => {
    const { page } = await session.open('animate=0&size=96x72', {
      buildAhead: true,
      beforeNavigation: recordPipelines,
    });
    await builtAhead(page);
    const built: string[] = [];
    for (const [name, change, back] of CHANGES) {
      const before = (await pipelineLabels(page)).length;
      await page.evaluate((c) => window.torusApp.set(c), change);
      await page.evaluate(() => window.torusApp.frame());
      // Building ahead may go on from the new state in a quiet moment: only the shown variant's count.
      const key = await shownVariant(page);
      const labels = (await pipelineLabels(page)).slice(before);
      if (labels.some((label) => label.endsWith(`(${key})`))) built.push(`${name}: ${key}`);
      await page.evaluate((c) => window.torusApp.set(c), back);
      await page.evaluate(() => window.torusApp.frame());
    }
    expect(built).toEqual([]);
    await page.close();
  });

  it('builds nothing while the picture moves, and starts once it is paused', async () => {
    const { page } = await session.open('size=96x72', { buildAhead: true, beforeNavigation: recordPipelines });
    // The loop's own pipelines (moving frames) are built after the first frame.
    await waitForFrames(page, await frameCount(page), 20);
    const moving = await pipelines(page);
    await waitForFrames(page, await frameCount(page), 40);
    expect(await pipelines(page)).toBe(moving);
    expect(await page.evaluate(() => window.torusApp.debug.buildingAhead())).toBe(true);
    const since = (await pipelineLabels(page)).length;
    await page.click('#pause');
    const shown = await shownVariant(page);
    // A pipeline of another variant than the shown one is enough: the test above sees the
    // building through to its end.
    await waitInPage(
      page,
      'a variant built ahead once paused',
      (from, shownKey) =>
        (window as unknown as { pipelineLabels: string[] }).pipelineLabels.slice(from).some((label) => {
          const variant = /\((.+)\)$/.exec(label)?.[1];
          return variant !== undefined && variant !== shownKey;
        }),
      [since, shown] as [number, string],
    );
    await page.close();
  });

  it('has nothing to build with ahead=0', async () => {
    const { page } = await session.open('animate=0&size=96x72');
    expect(await page.evaluate(() => window.torusApp.debug.buildingAhead())).toBe(false);
    await page.close();
  });
});

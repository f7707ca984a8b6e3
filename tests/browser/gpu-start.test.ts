// A start that rides out a slow GPU process: with navigator.gpu.requestAdapter() stubbed to answer
// null a few times before the real adapter, the app starts and draws; when it never has an adapter,
// the page says so, torusApp.ready rejects, and nothing is thrown uncaught.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { RETRY_DELAYS_MS } from '../../src/gpu/gpu-context';
import { BrowserSession } from './support/browser-session';
import { assertNotBlank, readCanvas } from './support/images';
import { saveScreenshot } from './support/golden';

/**
 * Before the page's script: requestAdapter() answers null `nulls` times, then as the browser does
 * (`nulls` travels as JSON: a finite number).
 */
function adapterLate(nulls: number) {
  return async (page: Page): Promise<void> => {
    await page.evaluateOnNewDocument((count: number) => {
      const calls = { made: 0 };
      (window as unknown as { adapterCalls: typeof calls }).adapterCalls = calls;
      // eslint-disable-next-line @typescript-eslint/unbound-method -- the wrapper calls it with its own `this`
      const requestAdapter = GPU.prototype.requestAdapter;
      GPU.prototype.requestAdapter = function (this: GPU, options?: GPURequestAdapterOptions) {
        calls.made += 1;
        return calls.made <= count ? Promise.resolve(null) : requestAdapter.call(this, options);
      };
    }, nulls);
  };
}

const adapterCalls = (page: Page) =>
  page.evaluate(() => (window as unknown as { adapterCalls: { made: number } }).adapterCalls.made);

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

describe('a GPU process that answers late', () => {
  it('is waited for: no adapter twice, then the app starts and draws', async () => {
    const app = await session.open('size=64x64&animate=0', { beforeNavigation: adapterLate(2) });
    expect(await adapterCalls(app.page)).toBe(3);
    const image = await readCanvas(app.page);
    saveScreenshot('gpu-start-late-adapter', image);
    assertNotBlank(image);
    expect(await app.page.$eval('#fatal', (el) => (el as HTMLElement).hidden)).toBe(true);
    await app.page.close();
  });

  it('that never has an adapter gets the no-adapter message and a rejected ready', async () => {
    const app = await session.open('size=64x64&animate=0', {
      waitReady: false,
      beforeNavigation: adapterLate(1000),
    });
    const outcome = await app.page.evaluate(() =>
      window.torusApp.ready.then(
        () => 'resolved',
        (error: Error) => `rejected: ${error.message}`,
      ),
    );
    expect(outcome).toMatch(/^rejected: WebGPU is present but found no GPU adapter/);
    expect(await adapterCalls(app.page)).toBe(RETRY_DELAYS_MS.length + 1);
    const panel = await app.page.$eval('#fatal', (el) => ({
      hidden: (el as HTMLElement).hidden,
      text: el.textContent,
    }));
    expect(panel.hidden).toBe(false);
    expect(panel.text).toMatch(/found no GPU adapter/);
    expect(await app.page.$eval('#view', (c) => (c as HTMLCanvasElement).hidden)).toBe(true);
    await app.page.close();
  });
});

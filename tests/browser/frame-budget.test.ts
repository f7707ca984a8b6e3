// What frames cost the machine beyond their pixels: with nothing animating and nothing changing
// the app submits no GPU work at all, and drawing frames creates no GPU objects; the frame-time
// readout's figures agree with each other, it is never empty, and its legend is a key press away. Both are counted
// by wrapping the WebGPU prototypes before the page's script runs. Each test first waits for the
// state it needs (the loop gone idle, frames drawn); only "nothing over 2 s of idle" is timed, a
// bound that holds however slow the machine is.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession } from './support/browser-session';
import { countGpuObjects, createdBetween, gpuCounts, type GpuCounts } from './support/gpu-objects';
import { boxOf, screenshotPage } from './support/layout';
import { waitForFrames, waitForIdle, waitInPage } from './support/waits';

const counts = gpuCounts;
/** Objects created between two readings, besides the encoder and the view every frame makes by design. */
const creations = (before: GpuCounts, after: GpuCounts) => createdBetween(before, after);
/** Resolves after `ms` of idle time, over which the app must submit nothing. */
const idleFor = (ms: number) => new Promise((done) => setTimeout(done, ms));
const IDLE_MS = 2000;
const frameCount = (page: Page) => page.evaluate(() => window.torusApp.debug.frameCount());

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

describe('render on demand', () => {
  it('submits no GPU work over 2 s of idle with animate=0', async () => {
    const app = await session.open('size=128x128&animate=0', { beforeNavigation: countGpuObjects });
    await waitForIdle(app.page);
    const before = await counts(app.page);
    await idleFor(IDLE_MS);
    const after = await counts(app.page);
    expect(before.submit, 'the first frame was submitted').toBeGreaterThan(0);
    expect(after.submit - before.submit).toBe(0);
    await app.page.close();
  });

  it('animates, then submits nothing once paused', async () => {
    const app = await session.open('size=96x96', { beforeNavigation: countGpuObjects });
    const start = await counts(app.page);
    await waitForFrames(app.page, await frameCount(app.page), 4);
    const running = await counts(app.page);
    expect(running.submit - start.submit, 'frames while animating').toBeGreaterThan(3);
    await app.page.evaluate(() => window.torusApp.set({ animate: '0' }));
    await waitForIdle(app.page);
    const paused = await counts(app.page);
    await idleFor(IDLE_MS);
    expect((await counts(app.page)).submit - paused.submit).toBe(0);
    await app.page.close();
  });
});

describe('no per-frame allocation', () => {
  it('creates no GPU object over 100 frames drawn through the API', async () => {
    const app = await session.open('size=96x96&animate=0', { beforeNavigation: countGpuObjects });
    await app.page.evaluate(() => window.torusApp.frame());
    const before = await counts(app.page);
    await app.page.evaluate(async () => {
      for (let k = 0; k < 100; k++) await window.torusApp.frame();
    });
    const after = await counts(app.page);
    expect(after.submit - before.submit).toBeGreaterThanOrEqual(100);
    expect(creations(before, after)).toEqual({});
    await app.page.close();
  });

  it('creates no GPU object over 100 frames of the animation loop', async () => {
    const app = await session.open('size=96x96', { beforeNavigation: countGpuObjects });
    // Warm-up: the loop's first frames may make what later frames reuse.
    await waitForFrames(app.page, await frameCount(app.page), 2);
    const before = await counts(app.page);
    const start = await frameCount(app.page);
    await waitForFrames(app.page, start, 100);
    const after = await counts(app.page);
    expect((await frameCount(app.page)) - start).toBeGreaterThanOrEqual(100);
    expect(creations(before, after)).toEqual({});
    await app.page.close();
  });
});

describe('frame-time display', () => {
  const readings = (page: Page) => page.$eval('#frame-readings', (el) => el.textContent ?? '');

  it('shows the frame interval, the rate from the same clock and the GPU time of the same frames', async () => {
    const app = await session.open('size=96x96&stats=1');
    await waitInPage(
      app.page,
      'the frame-time display to show frames per second',
      () => /\d fps/.test(document.querySelector('#frame-readings')?.textContent ?? ''),
      [],
    );
    const text = await readings(app.page);
    const reading =
      /^frame (\d+\.\d) ms · rate (\d+\.\d) fps · GPU (\d+\.\d) ms( \(wall\))?(, behind)?( · scale \d+ %)?$/.exec(text);
    expect(reading, text).not.toBeNull();
    const [interval, rate, gpu] = [Number(reading![1]), Number(reading![2]), Number(reading![3])];
    // One clock for both: the rate is the inverse of the interval, to the digits shown.
    expect(Math.abs(rate - 1000 / interval)).toBeLessThanOrEqual(0.05 + (1000 / interval ** 2) * 0.05);
    // The GPU time never exceeds the interval unless the readout says the GPU is behind.
    expect(gpu <= interval || reading![5] !== undefined, text).toBe(true);
    const overlaps = await app.page.evaluate(() => {
      const a = document.querySelector('#frame-stats')!.getBoundingClientRect();
      const b = document.querySelector('#view')!.getBoundingClientRect();
      return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    });
    expect(overlaps).toBe(false);
    await app.page.keyboard.press(' ');
    await waitInPage(
      app.page,
      'the frame-time display to say paused',
      () => /^paused · GPU \d+\.\d ms/.test(document.querySelector('#frame-readings')?.textContent ?? ''),
      [],
    );
    await app.page.close();
  });

  it('is never an empty box, and explains each figure in a legend the keyboard reaches', async () => {
    const app = await session.open('size=96x96&stats=1&animate=0', { width: 640, height: 480 });
    await waitInPage(
      app.page,
      'the readout to say paused',
      () => document.querySelector('#frame-readings')!.textContent === 'paused',
      [],
    );
    const box = await boxOf(app.page, '#frame-stats');
    expect(box.width).toBeGreaterThan(40);
    await screenshotPage(app.page, 'readout-paused');
    // From the picture, Tab reaches the legend's button; Enter opens it.
    await app.page.focus('#view');
    await app.page.keyboard.press('Tab');
    expect(await app.page.evaluate(() => document.activeElement?.closest('.frame-legend') !== null)).toBe(true);
    await app.page.keyboard.press('Enter');
    await waitInPage(
      app.page,
      'the legend to open',
      () => document.querySelector('.frame-legend')!.hasAttribute('open'),
      [],
    );
    const terms = await app.page.$$eval('.frame-legend dt', (list) => list.map((t) => t.textContent));
    for (const word of ['frame', 'rate', 'GPU', 'behind', 'scale', 'paused', 'starting', 'idle'])
      expect(terms).toContain(word);
    expect(await app.page.$eval('.frame-legend summary', (s) => s.textContent)).toMatch(/What the figures mean/);
    await screenshotPage(app.page, 'readout-legend');
    await app.page.close();
  });

  it('is hidden with stats=0, and off by default under automation (tests and benchmarks)', async () => {
    const app = await session.open('size=96x96&animate=0&stats=0');
    expect(await app.page.$eval('#frame-stats', (el) => (el as HTMLElement).hidden)).toBe(true);
    await app.page.close();
    const automated = await session.open('size=96x96&animate=0');
    expect(await automated.page.$eval('#frame-stats', (el) => (el as HTMLElement).hidden)).toBe(true);
    expect((await automated.page.evaluate(() => window.torusApp.state())).stats).toBe('0');
    await automated.page.close();
  });
});

// Shareable state and export: the address follows every change with replaceState (no history
// entries), "Copy link" copies a link that reproduces the picture exactly, and "Save PNG" saves
// the picture at the canvas size (pixel-identical) or larger, with progress.

import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, BrowserSession, type AppPage } from './support/browser-session';
import { OUTPUT_DIR } from './support/golden';
import { compareImages, readCanvas, readPng } from './support/images';
import { followDownloads, type Downloads } from './support/downloads';
import { waitForFrames, waitForIdle, waitInPage } from './support/waits';

let session: BrowserSession;
let app: AppPage;
const VIEWPORT = { width: 1000, height: 700 };

beforeAll(async () => {
  session = await BrowserSession.start();
  const origin = new URL(session.url()).origin;
  await session.context.overridePermissions(origin, ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
  app = await session.open('size=320x240', VIEWPORT);
});
afterAll(async () => session?.close());

let downloads: Downloads;

/** Waits until the download `name` is complete on disk; its path. */
async function waitForFile(name: string): Promise<string> {
  try {
    return await downloads.saved(name);
  } catch (error) {
    const said = await app.page.$eval('#notices', (s) => s.textContent);
    throw new Error(`${(error as Error).message} Found ${downloads.listed().join(', ')}; the page said ${said}`, {
      cause: error,
    });
  }
}

describe('the address', () => {
  it('follows changes without adding history entries', async () => {
    const length = await app.page.evaluate(() => history.length);
    for (const fov of ['30', '35', '40']) await app.page.evaluate((f) => window.torusApp.set({ fov: f }), fov);
    await app.page.evaluate(() => window.torusApp.set({ pattern: 'waves', light: '120,25' }));
    // The address follows a moment later (it is replaced at most every 200 ms).
    await waitInPage(
      app.page,
      'the address to carry light=120,25',
      () => new URLSearchParams(location.search).get('light') === '120,25',
      [],
    );
    const query = new URLSearchParams(await app.page.evaluate(() => location.search));
    expect(query.get('fov')).toBe('40');
    expect(query.get('pattern')).toBe('waves');
    expect(query.get('light')).toBe('120,25');
    expect(await app.page.evaluate(() => history.length)).toBe(length);
  });
});

describe('Copy link', () => {
  it('copies a link that reproduces the paused picture exactly', async () => {
    await app.page.evaluate(() =>
      window.torusApp.set({ animate: '0', eye: '2.1,1.7,3.2', texture: '1', spinSpeed: '31', size: '320x240' }),
    );
    await app.page.click('#copy-link');
    // No own image on the page: the notice says nothing about them.
    await waitInPage(
      app.page,
      'the notice that the link was copied',
      () => document.querySelector('#notices')?.textContent === 'Link copied: it opens paused at this picture.×',
      [],
    );
    const link = await app.page.evaluate(() => navigator.clipboard.readText());
    expect(link).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/torus-tracer\/\?/);
    const original = await readCanvas(app.page);
    const copy = await session.open(link.slice(session.url().length + 1), VIEWPORT);
    const reopened = await readCanvas(copy.page);
    expect(compareImages(reopened, original, 0).differing).toBe(0);
    await copy.page.close();
  });

  it('says a link copied while playing plays from this pose, and copies that pose paused in one click', async () => {
    const { page } = app;
    const clipboard = () => page.evaluate(() => navigator.clipboard.readText());
    if ((await appState(page)).animate === '0') await page.click('#pause');
    await waitInPage(page, 'the torus to play', () => window.torusApp.state().animate === '1', []);
    await waitForFrames(page, await page.evaluate(() => window.torusApp.debug.frameCount()), 3);
    await page.click('#copy-link');
    await waitInPage(
      page,
      'the notice that the link plays',
      () =>
        /^Link copied: it plays from the pose on screen when you copied it\./.test(
          document.querySelector('#notices li span')?.textContent ?? '',
        ),
      [],
    );
    const playing = new URL(await clipboard()).searchParams;
    await page.click('#notices .notice-action');
    await waitInPage(
      page,
      'the notice that the still link was copied',
      () => /^Still link copied: it opens paused/.test(document.querySelector('#notices li span')?.textContent ?? ''),
      [],
    );
    const still = new URL(await clipboard()).searchParams;
    // The same pose, paused.
    expect(still.get('animate')).toBe('0');
    expect(playing.get('animate')).not.toBe('0');
    const without = (params: URLSearchParams) => [...params].filter(([name]) => name !== 'animate');
    expect(without(still)).toEqual(without(playing));
    // The playing link plays; the still one stands still on the picture of that pose, exactly.
    const moving = await session.open(playing.toString(), VIEWPORT);
    await waitForFrames(moving.page, await moving.page.evaluate(() => window.torusApp.debug.frameCount()), 3);
    await moving.page.close();
    const opened = await session.open(still.toString(), VIEWPORT);
    await waitForIdle(opened.page);
    const reopened = await readCanvas(opened.page);
    expect((await appState(opened.page)).spin).toBe(playing.get('spin'));
    await opened.page.close();
    // This page, paused and given the still link's pose, shows the same picture.
    await page.bringToFront();
    await page.click('#pause');
    await page.evaluate((params) => window.torusApp.set(params), Object.fromEntries(still));
    expect(compareImages(reopened, await readCanvas(page), 0).differing).toBe(0);
  });
});

describe('Save PNG', () => {
  beforeAll(async () => {
    downloads = await followDownloads(session.context, resolve(OUTPUT_DIR, 'downloads'));
  });

  it('saves the canvas-size picture, identical to the canvas', async () => {
    const shown = await readCanvas(app.page);
    await app.page.select('#export-size', 'canvas');
    await app.page.click('#save-png');
    const saved = readPng(await waitForFile(`torus-${shown.width}x${shown.height}.png`));
    expect(compareImages(saved, shown, 0).differing).toBe(0);
    await waitInPage(
      app.page,
      'the notice that the picture was saved',
      () => /^Saved torus-\d+x\d+\.png/.test(document.querySelector('#notices')?.textContent ?? ''),
      [],
    );
  });

  it('saves 3840 × 2160, off screen, showing progress while it renders', async () => {
    await app.page.evaluate(() => {
      const bar = document.querySelector('#export-progress') as HTMLProgressElement;
      (window as unknown as { progressSeen: boolean }).progressSeen = false;
      new MutationObserver(() => {
        if (!bar.hidden) (window as unknown as { progressSeen: boolean }).progressSeen = true;
      }).observe(bar, { attributes: true });
    });
    await app.page.evaluate(() => window.torusApp.set({ aa: '0' }));
    await app.page.select('#export-size', '3840x2160');
    await app.page.click('#save-png');
    const saved = readPng(await waitForFile('torus-3840x2160.png'));
    expect([saved.width, saved.height]).toEqual([3840, 2160]);
    expect(await app.page.evaluate(() => (window as unknown as { progressSeen: boolean }).progressSeen)).toBe(true);
    expect(await app.page.$eval('#export-progress', (p) => (p as HTMLElement).hidden)).toBe(true);
    expect(await app.page.$eval('#save-png', (b) => (b as HTMLButtonElement).disabled)).toBe(false);
  });

  it('offers only sizes within the device limit', async () => {
    const sizes = await app.page.$$eval('#export-size option', (list) => list.map((o) => o.value));
    expect(sizes).toEqual(['canvas', '1920x1080', '2560x1440', '3840x2160', '7680x4320']);
  });
});

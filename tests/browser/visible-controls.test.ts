// Every control, operated with real keys and clicks from the default state, visibly changes the
// picture (at least 1 % of its pixels by 8/255 or more), or the panel says why it would not: the
// speeds while paused, Reset view on the default view, the filter that barely differs here.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession, type AppPage } from './support/browser-session';
import { saveScreenshot } from './support/golden';
import { readCanvas, type Image } from './support/images';

/** A pixel counts as changed when a channel moved by this much (out of 255). */
const VISIBLE_DELTA = 8;
const MIN_CHANGED = 0.01;
const DEFAULTS = {
  pattern: 'checkered',
  texture: '1',
  R: '1',
  r: '0.4',
  light: '30,10',
  lightFrame: 'object',
  specular: '1',
  shininess: '40',
  shadows: '1',
  cut: '0',
  view: 'shaded',
  filter: 'nearest',
  aa: '1',
  animate: '0',
  tilt: '28',
  spin: '20',
};

let session: BrowserSession;
let app: AppPage;
let base: Image;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=200x150&animate=0', { width: 1280, height: 800 });
  base = await readCanvas(app.page);
});
afterAll(async () => session?.close());

function changed(a: Image, b: Image): number {
  let count = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const delta = Math.max(
      Math.abs(a.data[i]! - b.data[i]!),
      Math.abs(a.data[i + 1]! - b.data[i + 1]!),
      Math.abs(a.data[i + 2]! - b.data[i + 2]!),
    );
    if (delta >= VISIBLE_DELTA) count++;
  }
  return count / (a.width * a.height);
}

/** The share of pixels the input changed, once the picture has moved on (textures load later). */
async function shareChanged(page: Page, name: string): Promise<number> {
  let share = 0;
  for (let attempt = 0; attempt < 50 && share < MIN_CHANGED; attempt++) {
    const image = await readCanvas(page);
    share = changed(image, base);
    if (share >= MIN_CHANGED) saveScreenshot(`visible-${name}`, image);
  }
  return share;
}

async function keys(page: Page, selector: string, key: 'ArrowRight' | 'ArrowLeft' | 'ArrowDown', times: number) {
  await page.focus(selector);
  for (let k = 0; k < times; k++) await page.keyboard.press(key);
}

const reset = (page: Page) => page.evaluate((d) => window.torusApp.set({ ...d, eye: '0,0,0' }), DEFAULTS);
const visibleText = (page: Page, selector: string) =>
  page.$eval(selector, (el) => ((el as HTMLElement).hidden ? '' : (el.textContent ?? '')));

const CONTROLS: [name: string, operate: (page: Page) => Promise<unknown>][] = [
  ['pattern', (page) => keys(page, '#pattern', 'ArrowDown', 1)],
  ['texture', (page) => page.click('#texture')],
  ['size-r', (page) => keys(page, '#setting-major-radius', 'ArrowRight', 30)],
  ['tube-ratio', (page) => keys(page, '#setting-tube-ratio', 'ArrowRight', 40)],
  ['cut', (page) => page.click('#setting-cut')],
  ['light-azimuth', (page) => keys(page, '#setting-light-azimuth', 'ArrowRight', 20)],
  ['light-elevation', (page) => keys(page, '#setting-light-elevation', 'ArrowRight', 20)],
  ['light-frame', (page) => page.select('#setting-light-frame', 'world')],
  ['highlights', (page) => page.click('#setting-specular')],
  ['shininess', (page) => keys(page, '#setting-shininess', 'ArrowLeft', 100)],
  ['shadows', (page) => page.click('#setting-shadows')],
  ['view', (page) => keys(page, '#setting-view', 'ArrowDown', 1)],
  ['filter-trilinear', (page) => page.select('#setting-filter', 'trilinear')],
  ['filter-anisotropic', (page) => page.select('#setting-filter', 'anisotropic')],
  ['anti-aliasing', (page) => page.click('#setting-aa')],
];

describe('from the default state', () => {
  for (const [name, operate] of CONTROLS) {
    it(`${name} changes at least 1 % of the picture`, async () => {
      await reset(app.page);
      await operate(app.page);
      const share = await shareChanged(app.page, name);
      console.log(`${name}: ${(100 * share).toFixed(2)} % of the pixels changed`);
      expect(share).toBeGreaterThanOrEqual(MIN_CHANGED);
    });
  }

  it('Linear filtering either changes 1 % or the panel says why the change is slight', async () => {
    await reset(app.page);
    await app.page.select('#setting-filter', 'linear');
    const share = changed(await readCanvas(app.page), base);
    const said = await visibleText(app.page, '#setting-filter-about');
    console.log(`Linear against Nearest, default view at 200 × 150: ${(100 * share).toFixed(2)} % of the pixels`);
    if (share < MIN_CHANGED) expect(said).toMatch(/slight/);
  });

  it('the speeds, paused, say they show once playing; Play then moves the picture', async () => {
    await reset(app.page);
    expect(await visibleText(app.page, '#group-motion-note')).toMatch(/Paused: the speeds show once you press Play/);
    await app.page.click('#pause');
    expect(await visibleText(app.page, '#group-motion-note')).toBe('');
    expect(await shareChanged(app.page, 'play')).toBeGreaterThanOrEqual(MIN_CHANGED);
    await app.page.click('#pause');
  });

  it('Reset view is disabled on the default view, and enabled once the camera moved', async () => {
    await reset(app.page);
    expect(await app.page.$eval('#reset-view', (b) => (b as HTMLButtonElement).disabled)).toBe(true);
    await app.page.evaluate(() => window.torusApp.set({ eye: '1,2,4' }));
    expect(await app.page.$eval('#reset-view', (b) => (b as HTMLButtonElement).disabled)).toBe(false);
  });

  it('notes say when a control has nothing to show in this state', async () => {
    await reset(app.page);
    await app.page.click('#setting-specular');
    expect(await visibleText(app.page, '#setting-shininess-note')).toMatch(/No effect while Highlights are off/);
    await app.page.click('#texture');
    expect(await visibleText(app.page, '#setting-filter-note')).toMatch(/No effect while the texture is off/);
    await app.page.select('#setting-view', 'normal');
    expect(await visibleText(app.page, '#setting-aa-note')).toMatch(/one ray per pixel/);
    expect(await visibleText(app.page, '#group-light-note')).toMatch(/normal view shows no lighting/);
    await reset(app.page);
    expect(await visibleText(app.page, '#setting-shininess-note')).toBe('');
  });
});

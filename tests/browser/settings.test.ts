// The settings panel with the keyboard and the pointer: Size R grows the torus in a fixed view, the
// tube slider keeps the ratio within what the renderer is verified for and, with the camera Size R
// fixed, keeps the torus in the picture, motion sliders set the
// speeds, switches and menus set their parameters; prefers-reduced-motion starts paused.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, afterTwoFrames, BrowserSession, type AppPage } from './support/browser-session';
import { boxOf, torusBox } from './support/layout';

let session: BrowserSession;
let app: AppPage;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=320x240&animate=0&eye=0,2,4', { width: 1100, height: 700 });
});
afterAll(async () => session?.close());

async function press(page: Page, selector: string, key: 'ArrowRight' | 'ArrowLeft' | 'End' | 'Home', times = 1) {
  await page.focus(selector);
  for (let k = 0; k < times; k++) await page.keyboard.press(key);
  await afterTwoFrames(page);
}

describe('shape sliders', () => {
  it('grow R with the keyboard in a fixed view, keeping r/R: the torus grows on screen', async () => {
    const before = await appState(app.page);
    await press(app.page, '#setting-major-radius', 'ArrowRight', 100);
    const after = await appState(app.page);
    const [R0, r0, R1, r1] = [before.R, before.r, after.R, after.r].map(Number) as [number, number, number, number];
    expect(R1).toBeGreaterThan(R0 * 1.5);
    expect(r1 / R1).toBeCloseTo(r0 / R0, 9);
    expect(after.eye).toBe(before.eye);
    expect(await app.page.$eval('#setting-major-radius + output', (o) => o.textContent)).toBe(`${R1.toFixed(2)}`);
  });

  it('run the tube slider over the whole family, 1e-4 to 3, with the horn torus marked on it', async () => {
    await press(app.page, '#setting-tube-ratio', 'End');
    let s = await appState(app.page);
    expect(Number(s.r) / Number(s.R)).toBeCloseTo(3, 9);
    await press(app.page, '#setting-tube-ratio', 'Home');
    s = await appState(app.page);
    expect(Number(s.r) / Number(s.R)).toBeCloseTo(1e-4, 12);
    // Set elsewhere, with the slider not in the user's hand, the thumb follows the state.
    await app.page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await app.page.evaluate(() => window.torusApp.set({ R: '1', r: '1' }));
    const horn = await app.page.$eval('#setting-tube-ratio', (input) => {
      const slider = input as HTMLInputElement;
      return {
        value: slider.value,
        mark: slider.list?.options[0]?.value,
        shown: slider.nextElementSibling?.textContent,
      };
    });
    expect(horn.mark).toBe(horn.value);
    expect(horn.shown).toBe('1 (horn)');
    await press(app.page, '#setting-tube-ratio', 'ArrowRight');
    s = await appState(app.page);
    expect(Number(s.r) / Number(s.R)).toBeCloseTo(1.0001, 9);
    await app.page.evaluate(() => window.torusApp.set({ R: '1', r: '0.4', eye: '0,2,4' }));
  });

  it('cut the torus open with the Cut switch, carried by state()', async () => {
    await app.page.click('#setting-cut');
    expect((await appState(app.page)).cut).toBe('1');
    await app.page.click('#setting-cut');
    expect((await appState(app.page)).cut).toBe('0');
  });

  it('back the camera Size R fixed off just enough for a thicker tube, the torus kept in the picture', async () => {
    await app.page.click('#reset-view');
    await afterTwoFrames(app.page);
    await press(app.page, '#setting-major-radius', 'ArrowRight');
    await press(app.page, '#setting-major-radius', 'ArrowLeft');
    const fixed = (await appState(app.page)).eye;
    await press(app.page, '#setting-tube-ratio', 'End');
    const thick = await appState(app.page);
    expect(Number(thick.r) / Number(thick.R)).toBeCloseTo(3, 9);
    expect(thick.eye).not.toBe(fixed);
    const [torus, canvas] = [await torusBox(app.page), await boxOf(app.page, '#view')];
    expect(torus.x).toBeGreaterThan(canvas.x);
    expect(torus.y).toBeGreaterThan(canvas.y);
    expect(torus.x + torus.width).toBeLessThan(canvas.x + canvas.width);
    expect(torus.y + torus.height).toBeLessThan(canvas.y + canvas.height);
    // Size R still shows its effect: the camera stays where it is.
    await press(app.page, '#setting-major-radius', 'ArrowRight', 5);
    expect((await appState(app.page)).eye).toBe(thick.eye);
    await app.page.evaluate(() => window.torusApp.set({ R: '1', r: '0.4', eye: '0,2,4' }));
  });
});

describe('motion and light', () => {
  it('set the spin speed with a drag of the slider', async () => {
    const slider = (await app.page.$('#setting-spin-speed'))!;
    const box = (await slider.boundingBox())!;
    await app.page.mouse.click(box.x + box.width - 2, box.y + box.height / 2);
    await afterTwoFrames(app.page);
    expect(Number((await appState(app.page)).spinSpeed)).toBeGreaterThan(150);
  });

  it('set the light direction and frame, highlights and shadows', async () => {
    await press(app.page, '#setting-light-elevation', 'ArrowLeft', 10);
    expect((await appState(app.page)).light).toBe('30,0');
    await app.page.select('#setting-light-frame', 'world');
    expect((await appState(app.page)).lightFrame).toBe('world');
    await app.page.click('#setting-specular');
    expect((await appState(app.page)).specular).toBe('0');
    await app.page.focus('#setting-shadows');
    await app.page.keyboard.press('Space');
    expect((await appState(app.page)).shadows).toBe('0');
  });

  it('set the view, the filtering and anti-aliasing', async () => {
    await app.page.focus('#setting-view');
    await app.page.keyboard.press('ArrowDown');
    expect((await appState(app.page)).view).toBe('normal');
    await app.page.select('#setting-filter', 'trilinear');
    expect((await appState(app.page)).filter).toBe('trilinear');
    const aa = (await appState(app.page)).aa;
    await app.page.click('#setting-aa');
    expect((await appState(app.page)).aa).toBe(aa === '1' ? '0' : '1');
  });

  it('follow the state when it changes elsewhere', async () => {
    await app.page.evaluate(() => window.torusApp.set({ view: 'uv', shininess: '200' }));
    expect(await app.page.$eval('#setting-view', (s) => (s as HTMLSelectElement).value)).toBe('uv');
    expect(await app.page.$eval('#setting-shininess + output', (o) => o.textContent)).toBe('200');
  });
});

describe('prefers-reduced-motion', () => {
  it('starts paused, and an explicit animate=1 still animates', async () => {
    const still = await session.open('size=64x64', {
      beforeNavigation: (page) => page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]),
    });
    expect((await appState(still.page)).animate).toBe('0');
    expect(await still.page.$eval('#pause', (b) => b.textContent)).toBe('Play');
    await still.page.close();
    const moving = await session.open('size=64x64&animate=1', {
      beforeNavigation: (page) => page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]),
    });
    expect((await appState(moving.page)).animate).toBe('1');
    await moving.page.close();
  });
});

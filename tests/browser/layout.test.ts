// The page's layout at 1280 × 800, on a 390 × 844 phone (touch, both orientations, with safe-area
// insets) and with a fixed canvas size: the picture fills the page and comes first on the phone,
// the panel folds away and never covers the torus, Pattern, Texture and Pause are in view from
// 320 × 568 up, nothing moves when the readout, a notice or the export progress appears, and with
// `size` nothing overlaps the centred canvas; a window too short for the toolbar's rows keeps most
// of its height for the picture. A screenshot of each layout goes to tests/output.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, BrowserSession, type AppPage } from './support/browser-session';
import { denyDownloads } from './support/downloads';
import { waitInPage } from './support/waits';
import {
  DESKTOP,
  boxOf,
  controlBoxes,
  intersects,
  phone,
  phoneViewport,
  reachable,
  screenshotPage,
  torusBox,
} from './support/layout';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
  await denyDownloads(session.context);
});
afterAll(async () => session?.close());

const ALWAYS_SHOWN = ['#pattern', '#texture', '#pause'];

async function tapOn(page: Page, selector: string): Promise<void> {
  const box = await boxOf(page, selector);
  await page.touchscreen.tap(box.x + box.width / 2, box.y + box.height / 2);
}

/**
 * The menus whose longest option does not fit the menu's box (its text in the menu's font, its
 * padding and 16 px for the arrow): a cut option reads as another word.
 */
function cutMenus(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const measure = document.createElement('canvas').getContext('2d')!;
    const cut: string[] = [];
    for (const select of document.querySelectorAll('select')) {
      if (select.clientWidth === 0) continue;
      const style = getComputedStyle(select);
      measure.font = style.font;
      const room = select.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight) - 16;
      for (const option of select.options)
        if (measure.measureText(option.text).width > room) cut.push(`${select.id}: "${option.text}"`);
    }
    return cut;
  });
}

describe('desktop, 1280 × 800', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await session.open('animate=0&aa=0', DESKTOP);
  });

  it('fills the page with the picture beside the panel, the toolbar in one row', async () => {
    await screenshotPage(app.page, 'layout-desktop');
    const bar = await boxOf(app.page, '.toolbar');
    const stage = await boxOf(app.page, '#stage');
    const canvas = await boxOf(app.page, '#view');
    const panel = await boxOf(app.page, '#panel');
    expect(bar.height).toBeLessThan(60);
    expect(canvas).toEqual(stage);
    expect([stage.y, stage.y + stage.height]).toEqual([bar.height, 800]);
    expect(stage.width + panel.width).toBeCloseTo(1280, 0);
    const tops = await app.page.$$eval('.toolbar button, .toolbar select', (list) =>
      list.map((el) => Math.round(el.getBoundingClientRect().top)),
    );
    expect(new Set(tops).size).toBe(1);
    const torus = await torusBox(app.page);
    expect(intersects(torus, panel)).toBe(false);
    for (const selector of ALWAYS_SHOWN) expect(await reachable(app.page, selector), selector).toBe(true);
    expect(await cutMenus(app.page)).toEqual([]);
  });

  it('moves nothing when the readout, a notice and the export progress appear', async () => {
    const before = await controlBoxes(app.page);
    await app.page.click('#setting-stats');
    await app.page.click('#pause');
    await waitInPage(
      app.page,
      'the readout to show a rate',
      () => /fps/.test(document.querySelector('#frame-stats')?.textContent ?? ''),
      [],
    );
    await app.page.click('#pause');
    await app.page.evaluate(() => window.torusApp.set({ fov: 'wide' }));
    await app.page.select('#export-size', '1920x1080');
    await app.page.click('#save-png');
    await waitInPage(
      app.page,
      'the export progress bar to show',
      () => !(document.querySelector('#export-progress') as HTMLElement).hidden,
      [],
    );
    // Clicking Save PNG scrolled the panel to it; scrolled back, every box must be where it was.
    await app.page.$eval('#panel', (panel) => panel.scrollTo(0, 0));
    const during = await controlBoxes(app.page);
    await screenshotPage(app.page, 'layout-desktop-busy');
    expect(await app.page.$$eval('#notices li', (list) => list.length)).toBeGreaterThanOrEqual(2);
    for (const [id, box] of Object.entries(before)) {
      if (id.startsWith('BUTTON-') || id === 'dismiss-notices') continue; // the notices' own buttons
      expect(during[id], id).toEqual(box);
    }
    await waitInPage(
      app.page,
      'the notice that the export was saved',
      () => /Saved torus-1920x1080/.test(document.querySelector('#notices')!.textContent),
      [],
    );
    await app.page.click('#setting-stats');
  });

  it('folds the panel away for the picture to fill the width, and brings it back', async () => {
    await app.page.click('#settings-toggle');
    expect(await app.page.$eval('#settings-toggle', (b) => b.getAttribute('aria-expanded'))).toBe('false');
    await waitInPage(
      app.page,
      'the picture to fill the width',
      () => document.querySelector('#view')!.getBoundingClientRect().width === 1280,
      [],
    );
    await screenshotPage(app.page, 'layout-desktop-folded');
    await app.page.click('#settings-toggle');
    expect(await app.page.$eval('#panel', (p) => (p as HTMLElement).hidden)).toBe(false);
  });
});

describe('phone, 390 × 844, touch', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await session.open('animate=0&aa=0', phone());
  });

  it('puts the picture first: from the top 160 px, the full width, more than half the height', async () => {
    await screenshotPage(app.page, 'layout-phone');
    const canvas = await boxOf(app.page, '#view');
    expect(canvas.y).toBeLessThanOrEqual(160);
    expect([canvas.x, canvas.width]).toEqual([0, 390]);
    expect(canvas.height).toBeGreaterThanOrEqual(422);
    expect(await app.page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(844);
    const torus = await torusBox(app.page);
    expect(intersects(torus, await boxOf(app.page, '.toolbar'))).toBe(false);
    expect(await app.page.$eval('#panel', (p) => (p as HTMLElement).hidden)).toBe(true);
    for (const selector of ALWAYS_SHOWN) expect(await reachable(app.page, selector), selector).toBe(true);
  });

  it('opens the settings under the picture, and a setting changes with the torus in view', async () => {
    await tapOn(app.page, '#settings-toggle');
    await waitInPage(
      app.page,
      'the settings panel to open',
      () => !(document.querySelector('#panel') as HTMLElement).hidden,
      [],
    );
    await waitInPage(
      app.page,
      'the picture to end above the panel',
      () =>
        document.querySelector('#view')!.getBoundingClientRect().bottom <=
        document.querySelector('#panel')!.getBoundingClientRect().top,
      [],
    );
    const [canvas, panel] = [await boxOf(app.page, '#view'), await boxOf(app.page, '#panel')];
    const torus = await torusBox(app.page);
    expect(torus.y).toBeGreaterThanOrEqual(canvas.y);
    expect(torus.y + torus.height).toBeLessThanOrEqual(panel.y);
    await screenshotPage(app.page, 'layout-phone-settings');
    expect(await cutMenus(app.page)).toEqual([]);
    await app.page.$eval('#setting-shadows', (el) => el.scrollIntoView({ block: 'center' }));
    const shadows = (await appState(app.page)).shadows;
    await tapOn(app.page, 'label[for=setting-shadows]');
    expect((await appState(app.page)).shadows).toBe(shadows === '1' ? '0' : '1');
    expect(intersects(await torusBox(app.page), await boxOf(app.page, '#panel'))).toBe(false);
  });

  it('has touch targets of at least 44 px', async () => {
    const small = await app.page.evaluate(() => {
      const found: string[] = [];
      for (const el of document.querySelectorAll<HTMLElement>('button, select, input:not([type=file])')) {
        if (el.closest('[hidden]') || el.getBoundingClientRect().width === 0) continue;
        let r = el.getBoundingClientRect();
        const label = el.id ? document.querySelector(`label[for="${el.id}"]`) : null;
        if (el instanceof HTMLInputElement && el.type === 'checkbox' && label) {
          // A switch's target is the box and its label together.
          const l = label.getBoundingClientRect();
          r = new DOMRect(
            Math.min(r.x, l.x),
            Math.min(r.y, l.y),
            Math.max(r.right, l.right) - Math.min(r.x, l.x),
            Math.max(r.bottom, l.bottom) - Math.min(r.y, l.y),
          );
        }
        if (Math.min(r.width, r.height) < 44)
          found.push(`${el.id || el.tagName}: ${r.width.toFixed(0)}×${r.height.toFixed(0)}`);
      }
      return found;
    });
    expect(small).toEqual([]);
  });

  it('follows an orientation change, keeping Pattern, Texture and Pause in view', async () => {
    await phoneViewport(app.page, true);
    await waitInPage(
      app.page,
      'the picture to turn landscape',
      () => document.querySelector('#view')!.getBoundingClientRect().width > 500,
      [],
    );
    await screenshotPage(app.page, 'layout-phone-landscape');
    const [canvas, stage] = [await boxOf(app.page, '#view'), await boxOf(app.page, '#stage')];
    expect(canvas).toEqual(stage);
    expect(await app.page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(844);
    for (const selector of ALWAYS_SHOWN) expect(await reachable(app.page, selector), selector).toBe(true);
    await phoneViewport(app.page);
    await waitInPage(
      app.page,
      'the picture to turn back',
      () => document.querySelector('#view')!.getBoundingClientRect().width === 390,
      [],
    );
  });

  it('keeps the controls and the readout inside the safe area', async () => {
    const client = await app.page.createCDPSession();
    await client.send('Emulation.setSafeAreaInsetsOverride', { insets: { top: 47, bottom: 34, left: 0, right: 0 } });
    await app.page.evaluate(() => window.torusApp.set({ stats: '1' }));
    await waitInPage(
      app.page,
      'the toolbar to keep clear of the top inset',
      () => document.querySelector('#pattern')!.getBoundingClientRect().top >= 47,
      [],
    );
    const stats = await boxOf(app.page, '#frame-stats');
    const panelPadding = await app.page.$eval('#panel', (p) => parseFloat(getComputedStyle(p).paddingBottom));
    expect(stats.y + stats.height).toBeLessThanOrEqual(844 - 34);
    expect(panelPadding).toBeGreaterThanOrEqual(34);
    await screenshotPage(app.page, 'layout-phone-safe-area');
    await client.send('Emulation.setSafeAreaInsetsOverride', { insets: {} });
  });
});

describe('a fixed canvas size', () => {
  it('centres the canvas in the stage, and nothing overlaps it, notices and readout included', async () => {
    const app = await session.open('size=240x240&animate=0&aa=0&stats=1&fov=wide&pattern=plaid&R=x', {
      width: 1280,
      height: 800,
    });
    await app.page.evaluate(() => window.torusApp.frame());
    await screenshotPage(app.page, 'layout-fixed-size');
    const [canvas, stage] = [await boxOf(app.page, '#view'), await boxOf(app.page, '#stage')];
    expect(canvas.x + canvas.width / 2).toBeCloseTo(stage.x + stage.width / 2, 0);
    expect(canvas.y + canvas.height / 2).toBeCloseTo(stage.y + stage.height / 2, 0);
    const others = await app.page.evaluate(() =>
      [...document.querySelectorAll('body *')]
        .filter((el) => el.id !== 'view' && !el.contains(document.querySelector('#view')))
        .map((el) => {
          const r = el.getBoundingClientRect();
          return { what: el.id || el.className || el.tagName, x: r.x, y: r.y, width: r.width, height: r.height };
        })
        .filter((b) => b.width > 0 && b.height > 0),
    );
    // The link's three ignored values fold into one notice.
    expect(await app.page.$$eval('#notices > li', (list) => list.length)).toBe(1);
    expect(others.filter((b) => intersects(b, canvas)).map((b) => b.what)).toEqual([]);
    await app.page.close();
  });

  it('keeps the Pattern menu, Texture and Pause in view at 1920 × 1080 and 320 × 568', async () => {
    const app = await session.open('size=64x64&animate=0', { width: 1920, height: 1080 });
    for (const [width, height] of [
      [1920, 1080],
      [320, 568],
    ] as const) {
      await app.page.setViewport({ width, height });
      for (const selector of ALWAYS_SHOWN)
        expect(await reachable(app.page, selector), `${selector} at ${width}`).toBe(true);
    }
    await app.page.close();
  });
});

describe('a short window', () => {
  it('keeps most of its height for the picture, and every toolbar control reachable without scrolling sideways', async () => {
    const app = await session.open('animate=0&aa=0', { width: 240, height: 200 });
    for (const [width, height] of [
      [240, 200],
      [160, 160],
      [320, 240],
      [200, 400],
    ] as const) {
      await app.page.setViewport({ width, height });
      await waitInPage(
        app.page,
        `the drawing buffer to follow a ${width}×${height} window`,
        (w: number) => (document.querySelector('#view') as HTMLCanvasElement).width === w,
        [width],
      );
      const canvas = await boxOf(app.page, '#view');
      expect(canvas.height, `the picture's height in a ${width}×${height} window`).toBeGreaterThanOrEqual(height * 0.6);
      // The controls wrap onto rows of the window's width: none is cut off at its right edge.
      const overflow = await app.page.$eval('.toolbar', (bar) => bar.scrollWidth - bar.clientWidth);
      expect(overflow, `the toolbar's sideways overflow at ${width}×${height}`).toBe(0);
      const controls = await app.page.$$eval('.toolbar button:not([hidden]), .toolbar select', (list) =>
        list.map((el) => `#${el.id}`),
      );
      for (const selector of controls) {
        await app.page.$eval(selector, (el) => el.scrollIntoView({ block: 'nearest' }));
        expect(await reachable(app.page, selector), `${selector} at ${width}×${height}`).toBe(true);
      }
    }
    await screenshotPage(app.page, 'layout-short-window');
    await app.page.close();
  });
});

describe('while loading', () => {
  it('shows menus with a choice in them and no heading without content', async () => {
    let release: () => void = () => undefined;
    const held = new Promise<void>((resolve) => (release = resolve));
    const page = await session.context.newPage();
    await page.setViewport({ width: 1280, height: 800 });
    await page.setRequestInterception(true);
    page.on('request', (request) => {
      if (!/\/assets\/index-[^/]*\.js$/.test(request.url())) return void request.continue();
      void held.then(() => request.continue());
    });
    // The page's script is held back: its load cannot finish until it is let through.
    const loaded = page.goto(session.url('animate=0&size=64x64'), { waitUntil: 'load' });
    await page.waitForSelector('#export-size', { timeout: 60_000 });
    const before = await page.evaluate(() => ({
      menus: [...document.querySelectorAll('select')].map((s) => s.selectedOptions[0]?.textContent ?? ''),
      headings: [...document.querySelectorAll('h2, dl')].filter((el) => el.textContent?.trim() === '').length,
      loading: document.querySelector('#loading')?.textContent,
    }));
    expect(before).toEqual({
      menus: ['Checkered', 'Canvas size', '30 fps', 'High', 'Auto'],
      headings: 0,
      loading: 'Loading the ray tracer…',
    });
    release();
    await loaded;
    await page.evaluate(() => window.torusApp.ready);
    expect(await page.$$eval('#shortcuts dt', (list) => list.length)).toBeGreaterThan(0);
    await page.close();
  });
});

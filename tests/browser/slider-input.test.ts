// Every slider change ends in the state, whatever the frame rate: quick clicks (1280 × 800) and
// taps (390 × 844) on the Tilt slider while the torus animates (frames take hundreds of
// milliseconds under SwiftShader), a change that lands together with another one before the next
// frame, and a run of key presses. Each value is in the state as soon as its input event is
// handled, not a frame later.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, BrowserSession, type AppPage } from './support/browser-session';
import { DESKTOP, phone as phonePage } from './support/layout';
import { waitInPage } from './support/waits';

let session: BrowserSession;
let app: AppPage;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('', DESKTOP);
});
afterAll(async () => session?.close());

const TILT = '#setting-tilt-speed';

/** Client x of `value` (°/s) on the Tilt slider's track, and its y. */
async function trackPoint(page: Page, value: number): Promise<{ x: number; y: number }> {
  const box = (await (await page.$(TILT))!.boundingBox())!;
  // The thumb's centre travels between half a thumb from either end; 16 px is Chromium's thumb.
  const inset = 8;
  return { x: box.x + inset + ((box.width - 2 * inset) * (value + 180)) / 360, y: box.y + box.height / 2 };
}

describe('the Tilt slider while animating', () => {
  it('keeps the last of three quick clicks', async () => {
    expect((await appState(app.page)).animate).toBe('1');
    const values: number[] = [];
    for (const target of [60, 84, 108]) {
      const { x, y } = await trackPoint(app.page, target);
      await app.page.mouse.click(x, y);
      values.push(Number(await app.page.$eval(TILT, (input) => (input as HTMLInputElement).value)));
    }
    // Read right after the clicks, before any frame could have passed on a change.
    const state = await appState(app.page);
    expect(Number(state.tiltSpeed)).toBe(values[2]);
    expect(values[2]).toBeGreaterThan(100);
    await waitInPage(
      app.page,
      'the slider output to follow the state',
      (v) => window.torusApp.state().tiltSpeed === String(v),
      [values[2]],
    );
    expect(await app.page.$eval(`${TILT} + output`, (o) => o.textContent)).toBe(`${values[2]}°/s`);
  });

  it('keeps a change that lands with another one before the next frame', async () => {
    // Another control changes the state within the same task as the click, and focus moves on:
    // the slider must not be put back to the state it had before its own change.
    await app.page.evaluate((selector) => {
      const input = document.querySelector(selector)!;
      input.addEventListener(
        'input',
        () => {
          (document.activeElement as HTMLElement | null)?.blur();
          void window.torusApp.set({ spinSpeed: '30' });
        },
        { once: true },
      );
    }, TILT);
    const { x, y } = await trackPoint(app.page, -90);
    await app.page.mouse.click(x, y);
    const value = Number(await app.page.$eval(TILT, (input) => (input as HTMLInputElement).value));
    expect(value).toBeLessThan(-80);
    const state = await appState(app.page);
    expect([Number(state.tiltSpeed), state.spinSpeed]).toEqual([value, '30']);
  });

  it('keeps every one of 40 quick key presses', async () => {
    await app.page.focus(TILT);
    await app.page.keyboard.press('Home');
    for (let k = 0; k < 40; k++) await app.page.keyboard.press('ArrowRight');
    expect((await appState(app.page)).tiltSpeed).toBe(String(-180 + 40));
  });
});

describe('the Tilt slider by touch on a phone, while animating', () => {
  it('keeps the last of three quick taps', async () => {
    const phone = await session.open('', phonePage());
    const toggle = (await (await phone.page.$('#settings-toggle'))!.boundingBox())!;
    await phone.page.touchscreen.tap(toggle.x + toggle.width / 2, toggle.y + toggle.height / 2);
    await waitInPage(
      phone.page,
      'the settings panel to open',
      () => !(document.querySelector('#panel') as HTMLElement).hidden,
      [],
    );
    await phone.page.$eval(TILT, (el) => el.scrollIntoView({ block: 'center' }));
    const values: number[] = [];
    for (const target of [-60, -84, -108]) {
      const { x, y } = await trackPoint(phone.page, target);
      await phone.page.touchscreen.tap(x, y);
      values.push(Number(await phone.page.$eval(TILT, (input) => (input as HTMLInputElement).value)));
    }
    expect(values[2]).toBeLessThan(-100);
    expect(Number((await appState(phone.page)).tiltSpeed)).toBe(values[2]);
    await phone.page.close();
  });
});

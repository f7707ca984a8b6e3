// Screens: the canvas follows devicePixelRatio (a 2× display gets a 2× drawing buffer), a
// phone-sized viewport keeps every control reachable without sideways scrolling, and an
// automated accessibility check (axe-core) finds no violations on desktop or phone layouts, with
// the settings open, with notices and with the frame-time readout.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { axeViolations } from './support/axe';
import { BrowserSession } from './support/browser-session';
import { waitInPage } from './support/waits';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

describe('device pixel ratio', () => {
  it('gives a 2× display a drawing buffer of twice the canvas CSS size', async () => {
    const app = await session.open('animate=0', { width: 900, height: 600, deviceScaleFactor: 2 });
    await app.page.evaluate(() => window.torusApp.frame());
    const box = await app.page.$eval('#view', (c) => {
      const canvas = c as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      return { width: canvas.width, height: canvas.height, cssWidth: rect.width, cssHeight: rect.height };
    });
    expect(box.width).toBe(Math.round(box.cssWidth * 2));
    expect(box.height).toBe(Math.round(box.cssHeight * 2));
    const pixels = await app.page.evaluate(async () => {
      const p = await window.torusApp.pixels();
      return [p.width, p.height];
    });
    expect(pixels).toEqual([box.width, box.height]);
    await app.page.close();
  });
});

describe('phone-sized viewport', () => {
  it('keeps every control visible and reachable without sideways scrolling', async () => {
    const app = await session.open('animate=0', { width: 390, height: 844, deviceScaleFactor: 1 });
    const layout = await app.page.evaluate(() => {
      const controls = [
        ...document.querySelectorAll<HTMLElement>('button, select, input:not([type=file]):not([hidden])'),
      ].filter((el) => !el.closest('[hidden]'));
      const outside = controls.filter((el) => {
        const r = el.getBoundingClientRect();
        return r.width === 0 || r.left < 0 || r.right > window.innerWidth;
      });
      const small = controls.filter((el) => {
        const r = el.getBoundingClientRect();
        return Math.min(r.width, r.height) < 18;
      });
      const canvas = document.querySelector('#view')!.getBoundingClientRect();
      return {
        scrollWidth: document.documentElement.scrollWidth,
        width: window.innerWidth,
        outside: outside.map((el) => el.id || el.tagName),
        small: small.map((el) => el.id || el.tagName),
        canvas: [canvas.width, canvas.height],
      };
    });
    expect(layout.scrollWidth).toBeLessThanOrEqual(layout.width);
    expect(layout.outside).toEqual([]);
    expect(layout.small).toEqual([]);
    expect(layout.canvas[0]).toBeGreaterThan(300);
    expect(layout.canvas[1]).toBeGreaterThan(300);
    await app.page.close();
  });
});

describe('accessibility (axe-core)', () => {
  for (const [name, width, height] of [
    ['desktop', 1280, 800],
    ['phone', 390, 844],
  ] as const) {
    it(`has no violations on the ${name} layout`, async () => {
      const app = await session.open('animate=0', {
        width,
        height,
        beforeNavigation: (page) => page.setBypassCSP(true),
      });
      expect(await axeViolations(app.page)).toEqual([]);
      await app.page.close();
    });
  }

  it('has no violations on the phone layout with the settings open', async () => {
    const app = await session.open('animate=0&aa=0', {
      width: 390,
      height: 844,
      beforeNavigation: (page) => page.setBypassCSP(true),
    });
    await app.page.click('#settings-toggle');
    expect(await app.page.$eval('#panel', (p) => (p as HTMLElement).hidden)).toBe(false);
    expect(await axeViolations(app.page)).toEqual([]);
    await app.page.close();
  });

  it('has no violations with a fixed size, notices of ignored values and the frame-time readout', async () => {
    const app = await session.open('size=200x150&animate=1&stats=1&pattern=plaid&fov=wide', {
      width: 1280,
      height: 800,
      beforeNavigation: (page) => page.setBypassCSP(true),
    });
    await waitInPage(
      app.page,
      'the readout to show a rate',
      () => /fps/.test(document.querySelector('#frame-stats')?.textContent ?? ''),
      [],
    );
    expect(await axeViolations(app.page)).toEqual([]);
    await app.page.close();
  });

  it('has no violations with a notice shown', async () => {
    const app = await session.open('animate=0&fov=wide', {
      width: 1000,
      height: 700,
      beforeNavigation: (page) => page.setBypassCSP(true),
    });
    await app.page.evaluate(() => window.torusApp.set({ pattern: 'waves' }));
    expect(await axeViolations(app.page)).toEqual([]);
    await app.page.close();
  });
});

// The embedded picture (embed=1) with real input, opened directly at 200 × 150 (touch), 640 × 360
// and 1280 × 800, and inside an <iframe> of a host page made from Copy embed code's own snippet:
// the picture fills the frame with no toolbar or panel; the overlay's Play/Pause, Texture and
// pattern work by click, tap and key; its Open link carries the state without `embed`; a bad value
// gets no notice while a lost device, a broken image and missing WebGPU are still said; the
// keyboard camera works; with `size` the overlay keeps off the canvas; axe finds nothing.

import type { Frame, Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, BrowserSession, type AppPage, type OpenOptions } from './support/browser-session';
import { axeViolations } from './support/axe';
import { copiedTexts, openWithClipboard } from './support/clipboard';
import { recordCanvas } from './support/canvas-budget';
import { imageFixtures } from './support/image-files';
import { boxOf, intersects, reachable, screenshotPage, type Box } from './support/layout';
import { pollUntil, waitInPage } from './support/waits';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

function openWith(query: string, options: OpenOptions = {}): Promise<AppPage> {
  return openWithClipboard(session, query, options);
}

/** The overlay's code loads after the page's: waits for it. */
const waitForOverlay = (target: Page | Frame) =>
  target.waitForSelector('.embed-overlay #embed-open', { timeout: 120_000 }).then(() => undefined);

const shown = (page: Page | Frame, selector: string) =>
  page.$eval(selector, (el) => {
    const style = getComputedStyle(el);
    const box = el.getBoundingClientRect();
    return style.display !== 'none' && style.visibility !== 'hidden' && box.width > 0 && box.height > 0;
  });

const noticeTexts = (page: Page | Frame) =>
  page.$$eval('#notices li .notice-text', (list) => list.map((n) => n.textContent ?? ''));

const untilNotice = (page: Page, pattern: RegExp) =>
  waitInPage(
    page,
    `a notice matching ${pattern}`,
    (source: string, flags: string) =>
      [...document.querySelectorAll('#notices li')].some((n) => new RegExp(source, flags).test(n.textContent ?? '')),
    [pattern.source, pattern.flags],
  );

/** Waits until the app's state has `name` at `value`. */
const untilState = (target: Page | Frame, name: string, value: string) =>
  target.waitForFunction((n: string, v: string) => window.torusApp.state()[n] === v, { polling: 'raf' }, name, value);

/** The Open link's address, and the page's own address without `embed`, once they agree. */
async function openLinkMatchesAddress(page: Page | Frame): Promise<URL> {
  await page.waitForFunction(
    () => {
      const address = new URL(window.location.href);
      address.searchParams.delete('embed');
      return document.querySelector<HTMLAnchorElement>('#embed-open')?.href === address.href;
    },
    { polling: 'raf' },
  );
  return new URL(await page.$eval('#embed-open', (a) => (a as HTMLAnchorElement).href));
}

/** The Open link carries state() (a fitted camera stays fitted: no eye), and no `embed`. */
async function expectOpenLinkCarriesState(page: Page | Frame): Promise<void> {
  const link = await openLinkMatchesAddress(page);
  expect(link.searchParams.has('embed')).toBe(false);
  const state = await page.evaluate(() => window.torusApp.state());
  expect(state).not.toHaveProperty('embed');
  for (const [name, value] of Object.entries(state)) {
    if (name === 'eye' && !link.searchParams.has('eye')) continue;
    expect(link.searchParams.get(name), name).toBe(value);
  }
  expect(new URL(await page.evaluate(() => window.location.href)).searchParams.get('embed')).toBe('1');
}

const areaOf = (box: Box) => box.width * box.height;

describe('embedded, 640 × 360', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await openWith('embed=1&animate=0&aa=0', { width: 640, height: 360, deviceScaleFactor: 0.5 });
    await waitForOverlay(app.page);
  });

  it('shows the picture alone, filling the frame, with the overlay at its foot', async () => {
    const { page } = app;
    for (const selector of ['.toolbar', '#panel', '#settings-toggle', '#frame-stats']) {
      expect(await shown(page, selector), selector).toBe(false);
    }
    expect(await boxOf(page, '#view')).toEqual({ x: 0, y: 0, width: 640, height: 360 });
    for (const selector of ['#embed-play', '#embed-texture', '#embed-pattern', '#embed-open']) {
      expect(await reachable(page, selector), selector).toBe(true);
    }
    const overlay = await boxOf(page, '.embed-overlay');
    expect(areaOf(overlay) / (640 * 360)).toBeLessThan(0.15);
    expect(await page.$eval('#embed-open', (a) => a.textContent)).toBe('Open in Torus Tracer');
    expect(await noticeTexts(page)).toEqual([]);
    await screenshotPage(page, 'embed-640x360');
  });

  it('plays and pauses, and turns the texture off and on, by clicks', async () => {
    const { page } = app;
    expect(await page.$eval('#embed-play', (b) => b.textContent)).toBe('Play');
    await page.click('#embed-play');
    await untilState(page, 'animate', '1');
    expect(await page.$eval('#embed-play', (b) => b.textContent)).toBe('Pause');
    await page.click('#embed-play');
    await untilState(page, 'animate', '0');
    await page.click('#embed-texture');
    await untilState(page, 'texture', '0');
    expect(await page.$eval('#embed-texture', (b) => b.getAttribute('aria-pressed'))).toBe('false');
    await expectOpenLinkCarriesState(page);
    await page.click('#embed-texture');
    await untilState(page, 'texture', '1');
  });

  it('turns the camera by the arrow keys and picks the pattern by keys alone', async () => {
    const { page } = app;
    const before = await appState(page);
    await page.mouse.click(320, 100);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('view');
    await page.keyboard.press('ArrowLeft');
    await pollUntil(page, 'the camera to turn', async () => (await appState(page)).eye !== before.eye);
    await page.keyboard.press('Tab');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('embed-pattern');
    await page.keyboard.press('ArrowDown');
    await untilState(page, 'pattern', 'geometric');
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('embed-open');
    await expectOpenLinkCarriesState(page);
    expect((await openLinkMatchesAddress(page)).searchParams.get('pattern')).toBe('geometric');
  });

  it('passes axe', async () => {
    expect(await axeViolations(app.page)).toEqual([]);
    expect(app.problems).toEqual([]);
  });
});

describe('embedded, 200 × 150 with touch', () => {
  let app: AppPage;
  beforeAll(async () => {
    // A bad value and an unknown name: the console has them, the picture no notice.
    app = await openWith('embed=1&animate=0&aa=0&fov=999&zoom=2', {
      beforeNavigation: (page) => page.setViewport({ width: 200, height: 150, hasTouch: true }),
    });
    await waitForOverlay(app.page);
  });

  it('shows no notice for the bad value, and drops it from the address', async () => {
    const { page } = app;
    expect(await noticeTexts(page)).toEqual([]);
    const address = new URL(await page.evaluate(() => window.location.href)).searchParams;
    expect(address.has('fov')).toBe(false);
    expect(address.has('zoom')).toBe(false);
    expect(address.get('embed')).toBe('1');
  });

  it('shrinks the overlay to one short row of icons that covers little of the picture', async () => {
    const { page } = app;
    const overlay = await boxOf(page, '.embed-overlay');
    expect(overlay.height).toBeLessThanOrEqual(40);
    expect(overlay.x + overlay.width).toBeLessThanOrEqual(200);
    expect(areaOf(overlay) / (200 * 150)).toBeLessThan(0.3);
    for (const selector of ['#embed-play', '#embed-texture', '#embed-pattern', '#embed-open']) {
      expect(await reachable(page, selector), selector).toBe(true);
      const box = await boxOf(page, selector);
      expect(Math.min(box.width, box.height), selector).toBeGreaterThanOrEqual(24);
    }
    // The words are gone from sight, not from the names.
    expect(await page.$eval('#embed-open .embed-word', (w) => w.getBoundingClientRect().width)).toBeLessThanOrEqual(1);
    expect(await axeViolations(page)).toEqual([]);
    await screenshotPage(page, 'embed-200x150');
  });

  it('plays, turns the texture off and the camera by taps and a swipe', async () => {
    const { page } = app;
    const tap = async (selector: string) => {
      const box = await boxOf(page, selector);
      await page.touchscreen.tap(box.x + box.width / 2, box.y + box.height / 2);
    };
    await tap('#embed-play');
    await untilState(page, 'animate', '1');
    await tap('#embed-play');
    await untilState(page, 'animate', '0');
    await tap('#embed-texture');
    await untilState(page, 'texture', '0');
    const before = (await appState(page)).eye;
    await page.touchscreen.touchStart(60, 50);
    for (let k = 1; k <= 6; k++) await page.touchscreen.touchMove(60 + 8 * k, 50);
    await page.touchscreen.touchEnd();
    await pollUntil(page, 'the swipe to turn the camera', async () => (await appState(page)).eye !== before);
    await expectOpenLinkCarriesState(page);
  });

  it('still says what fails: a lost device and a broken image', async () => {
    const { page } = app;
    await page.evaluate(() => window.torusApp.debug.loseDevice());
    await untilNotice(page, /GPU was reset/);
    await page.evaluate(() => window.torusApp.frame());
    await (await page.$('input#image-file'))!.uploadFile(imageFixtures().truncated);
    await untilNotice(page, /truncated\.png could not be decoded/);
    expect(await noticeTexts(page)).toHaveLength(2);
    expect(await reachable(page, '#embed-play')).toBe(true);
    await screenshotPage(page, 'embed-200x150-errors');
    expect(await axeViolations(page)).toEqual([]);
    expect(app.problems).toEqual([]);
  });
});

describe('embedded, 1280 × 800', () => {
  it('keeps the words, follows the pose while playing and passes axe', async () => {
    const app = await openWith('embed=1&aa=0', { width: 1280, height: 800, deviceScaleFactor: 0.25 });
    const { page } = app;
    await waitForOverlay(page);
    expect(await boxOf(page, '#view')).toEqual({ x: 0, y: 0, width: 1280, height: 800 });
    expect(await page.$eval('#embed-open .embed-word', (w) => w.getBoundingClientRect().width)).toBeGreaterThan(60);
    const spinOf = async () => new URL(await page.$eval('#embed-open', (a) => (a as HTMLAnchorElement).href));
    const first = (await spinOf()).searchParams.get('spin');
    await waitInPage(page, 'the pose to move on', (s: string | null) => window.torusApp.state().spin !== s, [first]);
    await page.hover('#embed-open');
    expect((await spinOf()).searchParams.get('spin')).not.toBe(first);
    expect((await spinOf()).searchParams.get('animate')).toBe('1');
    await page.keyboard.press('Escape');
    expect(await axeViolations(page)).toEqual([]);
    await screenshotPage(page, 'embed-1280x800');
    expect(app.problems).toEqual([]);
    await page.close();
  });
});

describe('embedded with a fixed canvas size', () => {
  it('keeps the overlay below a small canvas, and hides it where there is no room', async () => {
    const small = await openWith('embed=1&animate=0&aa=0&size=160x90', { width: 640, height: 360 });
    await waitForOverlay(small.page);
    const overlay = await boxOf(small.page, '.embed-overlay');
    expect(intersects(overlay, await boxOf(small.page, '#view'))).toBe(false);
    expect(await shown(small.page, '.embed-overlay')).toBe(true);
    await screenshotPage(small.page, 'embed-size-160x90');
    await small.page.close();
    const filling = await openWith('embed=1&animate=0&aa=0&size=320x180', {
      width: 640,
      height: 360,
      deviceScaleFactor: 0.5,
    });
    await waitForOverlay(filling.page);
    await waitInPage(filling.page, 'the overlay to hide', () => document.querySelector('.no-room') !== null, []);
    expect(await shown(filling.page, '.embed-overlay')).toBe(false);
    expect([small.problems, filling.problems]).toEqual([[], []]);
    await filling.page.close();
  });
});

describe('Copy embed code, and its snippet in a host page', () => {
  it('copies an <iframe> of this picture with embed=1, and the snippet shows it embedded', async () => {
    const app = await openWith('animate=0&aa=0&pattern=waves', { width: 1000, height: 700, deviceScaleFactor: 0.25 });
    const { page } = app;
    await page.click('#copy-embed');
    await untilNotice(page, /Embed code copied/);
    const [code = ''] = await copiedTexts(page);
    expect(code).toMatch(/^<iframe src="[^"]+" width="640" height="360" title="[^"]+"[^<>]*><\/iframe>$/);
    const src = new URL(/src="([^"]+)"/.exec(code)![1]!.replace(/&amp;/g, '&'));
    expect(src.searchParams.get('embed')).toBe('1');
    expect([...src.searchParams.keys()].at(-1)).toBe('embed');
    for (const [name, value] of Object.entries(await appState(page))) {
      if (name !== 'eye') expect(src.searchParams.get(name), name).toBe(value);
    }
    expect(`${src.origin}${src.pathname}`).toBe(session.server.url);
    // Where the clipboard is refused, the snippet waits selected in a field of its own.
    await page.evaluate(() =>
      Object.defineProperty(navigator, 'clipboard', {
        configurable: true,
        value: { writeText: () => Promise.reject(new Error('refused')) },
      }),
    );
    await page.click('#copy-embed');
    await untilNotice(page, /Copy the embed code from the field below the button/);
    const field = await page.$eval('#embed-field', (f) => {
      const input = f as HTMLInputElement;
      return { hidden: input.hidden, value: input.value, focused: document.activeElement === input };
    });
    expect(field).toEqual({ hidden: false, value: code, focused: true });
    expect(app.problems).toEqual([]);
    await page.close();

    // The host: a page of the server's origin outside the app (a plain 404 page, no policy).
    const host = await session.browser.newPage();
    const problems: string[] = [];
    host.on('pageerror', (error) => problems.push(String(error)));
    await host.setViewport({ width: 700, height: 420, deviceScaleFactor: 0.5 });
    await host.goto(new URL('/host-page', session.server.url).href);
    // The host's own files (its favicon) are not there; the app's must all be.
    const ofApp = (url = '') => url.startsWith(session.server.url);
    host.on('console', (message) => {
      const text = `${message.text()} ${message.location().url ?? ''}`;
      if (message.type() === 'error' && !(/404/.test(text) && !ofApp(message.location().url))) problems.push(text);
    });
    await host.setContent(`<!doctype html><html lang="en"><title>Course page</title><main>${code}</main></html>`);
    const frameHandle = (await host.waitForSelector('iframe'))!;
    const frame = await frameHandle.contentFrame();
    await frame.waitForFunction(() => window.torusApp !== undefined);
    await frame.evaluate(() => window.torusApp.ready);
    recordCanvas(
      ...(await frame.$eval(
        '#view',
        (c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height] as const,
      )),
    );
    await waitForOverlay(frame);
    expect(await frame.evaluate(() => window.torusApp.state().pattern)).toBe('waves');
    expect(await shown(frame, '#panel')).toBe(false);
    expect(await boxOf(host, 'iframe')).toMatchObject({ width: 640, height: 360 });
    await frame.click('#embed-play');
    await untilState(frame, 'animate', '1');
    await frame.click('#embed-play');
    await untilState(frame, 'animate', '0');
    await expectOpenLinkCarriesState(frame);
    await screenshotPage(host, 'embed-in-host-page');
    expect(problems).toEqual([]);
    await host.close();
  });
});

describe('without WebGPU, embedded', () => {
  it('says so in the frame, with no overlay over the words', async () => {
    const app = await openWith('embed=1', {
      width: 320,
      height: 200,
      waitReady: false,
      beforeNavigation: async (page) => {
        await page.evaluateOnNewDocument(() =>
          Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined }),
        );
      },
    });
    const { page } = app;
    await page.evaluate(() => window.torusApp.ready.catch(() => undefined));
    await waitForOverlay(page);
    expect(await page.$eval('#fatal', (f) => f.textContent ?? '')).toMatch(/WebGPU/);
    expect(await shown(page, '#fatal')).toBe(true);
    expect(await shown(page, '.embed-overlay')).toBe(false);
    expect(app.problems).toEqual([]);
    await page.close();
  });
});

describe('embed= with a value it cannot use', () => {
  it('shows the whole page, and names the value in a notice', async () => {
    const app = await openWith('embed=yes&animate=0&aa=0', { width: 640, height: 360, deviceScaleFactor: 0.5 });
    const { page } = app;
    expect(await shown(page, '.toolbar')).toBe(true);
    await untilNotice(page, /embed "yes" was ignored: it must be 1 or 0/);
    expect(await page.$('.embed-overlay')).toBeNull();
    expect(new URL(await page.evaluate(() => window.location.href)).searchParams.has('embed')).toBe(false);
    expect(app.problems).toEqual([]);
    await page.close();
  });
});

// The split picture (compare=1) with real input: left of the divider the picture is, pixel for
// pixel, the solver=classic picture and right of it the solver=robust one, in the shaded view and
// every debug view; the divider drags with the mouse, with a finger on the phone layout and moves
// with the arrow keys; its count is large at the far scene and small at the default view; links
// and state() carry compare and split, bad values are notices; the inspector says which solver drew
// a pixel; with `size` the handle sits outside the canvas; axe finds nothing on desktop and phone.

import type { CDPSession, Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, BrowserSession, type AppPage } from './support/browser-session';
import { axeViolations } from './support/axe';
import { readCanvas, type Image } from './support/images';
import { DESKTOP, boxOf, intersects, phone, screenshotPage } from './support/layout';
import { pollUntil, waitInPage } from './support/waits';

/** The contract's far scene: 2000 radii away, where the closed form falls apart. */
const FAR = 'eye=0,1100,2250&fov=0.08';
const SMALL = 'size=160x120&animate=0';
const VIEWS = ['shaded', 'normal', 'mask', 'uv', 'depth', 'shadow'] as const;

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

/** Column x of the split picture is the classic solver's when its centre is left of split · W. */
const classicColumn = (x: number, split: number, width: number) => x + 0.5 < split * width;

/** Pixels of `a` that differ from `b` in columns where `take(x)` holds. */
function differing(a: Image, b: Image, take: (x: number) => boolean): number {
  let count = 0;
  for (let y = 0; y < a.height; y++) {
    for (let x = 0; x < a.width; x++) {
      if (!take(x)) continue;
      const k = 4 * (y * a.width + x);
      if (a.data[k] !== b.data[k] || a.data[k + 1] !== b.data[k + 1] || a.data[k + 2] !== b.data[k + 2]) count++;
    }
  }
  return count;
}

async function pictureOf(page: Page, params: Record<string, string>): Promise<Image> {
  await page.evaluate((p) => window.torusApp.set(p), params);
  return readCanvas(page);
}

/** The count of the picture now shown, once it is the current picture's. */
async function countShown(page: Page): Promise<{ disagree: number; pixels: number; text: string }> {
  await waitInPage(
    page,
    'the disagreement count of this picture',
    () => {
      const readout = document.querySelector<HTMLElement>('#compare-readout');
      return readout !== null && !readout.hidden && readout.getAttribute('aria-busy') === 'false';
    },
    [],
  );
  return page.$eval('#compare-readout', (el) => ({
    disagree: Number((el as HTMLElement).dataset.disagree),
    pixels: Number((el as HTMLElement).dataset.pixels),
    text: el.textContent ?? '',
  }));
}

/** axe's script is added to the page, past its security policy. */
const allowAxe = (page: Page) => page.setBypassCSP(true);

const splitOf = async (page: Page) => Number((await appState(page)).split);

/** Waits until state() reports a split within 0.01 of `expected`. */
const splitNear = (page: Page, expected: number) =>
  pollUntil(
    page,
    `the split to reach ${expected}`,
    async () => Math.abs((await splitOf(page)) - expected) < 0.01,
    () => `split is ${expected}`,
  );

describe('the split picture, pixel for pixel', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await session.open(`${SMALL}&${FAR}&compare=1&split=0.37`);
  });

  for (const view of VIEWS) {
    it(`${view}: classic left of the divider, robust right of it`, async () => {
      const { page } = app;
      const { width } = await readCanvas(page);
      const split = 0.37;
      const classic = await pictureOf(page, { view, compare: '0', solver: 'classic' });
      const robust = await pictureOf(page, { view, compare: '0', solver: 'robust' });
      // Whatever `solver` says: here it says classic.
      const both = await pictureOf(page, { view, compare: '1', split: String(split), solver: 'classic' });
      const left = (x: number) => classicColumn(x, split, width);
      // The anti-aliasing traces a block again when a neighbour differs: next to the divider the
      // neighbours are the other solver's, so those columns are compared without it below.
      const antialiased = view === 'shaded' || view === 'mask';
      const near = (x: number) => antialiased && Math.abs(x + 0.5 - split * width) < 4;
      expect(differing(classic, robust, left), 'the solvers differ on the left').toBeGreaterThan(50);
      expect(
        differing(classic, robust, (x) => !left(x)),
        'and on the right',
      ).toBeGreaterThan(50);
      expect(differing(both, classic, (x) => left(x) && !near(x))).toBe(0);
      expect(differing(both, robust, (x) => !left(x) && !near(x))).toBe(0);
      if (!antialiased) return;
      const flatClassic = await pictureOf(page, { view, compare: '0', solver: 'classic', aa: '0' });
      const flatRobust = await pictureOf(page, { view, compare: '0', solver: 'robust', aa: '0' });
      const flatBoth = await pictureOf(page, { view, compare: '1', aa: '0' });
      expect(differing(flatBoth, flatClassic, left)).toBe(0);
      expect(differing(flatBoth, flatRobust, (x) => !left(x))).toBe(0);
      await page.evaluate(() => window.torusApp.set({ aa: '1' }));
    });
  }

  it('counts many disagreeing pixels at the far scene, and says why', async () => {
    const { page } = app;
    await page.evaluate(() => window.torusApp.set({ view: 'shaded', compare: '1' }));
    const far = await countShown(page);
    expect(far.pixels).toBe(160 * 120);
    expect(far.disagree).toBeGreaterThan(0.05 * far.pixels);
    expect(far.text).toMatch(/disagree on/);
    expect(far.text).toMatch(/cancellation/);
    console.log(`far scene: ${far.disagree} of ${far.pixels} pixels disagree`);
  });

  it('the inspector says which solver drew the pixel, on either side', async () => {
    const { page } = app;
    const left = await page.evaluate(() => window.torusApp.inspect(20, 60));
    const right = await page.evaluate(() => window.torusApp.inspect(140, 60));
    expect(left.solvedBy).toBe('classic');
    expect(left.side).toBe('left');
    expect(right.solvedBy).not.toBe('classic');
    expect(right.side).toBe('right');
  });
});

describe('links and state()', () => {
  it('state() carries compare and split, and the link made from it draws the same picture', async () => {
    const first = await session.open(`${SMALL}&${FAR}&compare=1&split=0.625`);
    const state = await appState(first.page);
    expect(state.compare).toBe('1');
    expect(state.split).toBe('0.625');
    const image = await readCanvas(first.page);
    const again = await session.open(new URLSearchParams(state).toString());
    expect(differing(await readCanvas(again.page), image, () => true)).toBe(0);
    const plain = await appState(again.page);
    await again.page.evaluate(() => window.torusApp.set({ compare: '0' }));
    expect((await appState(again.page)).split).toBe(plain.split);
    await first.page.close();
    await again.page.close();
  });

  it('ignores a bad split or compare with a notice; at the default view few pixels or none disagree', async () => {
    const app = await session.open(`${SMALL}&compare=yes&split=1.5`, {
      expectedConsole: [/Ignored compare=/, /Ignored split=/],
    });
    const { page } = app;
    const state = await appState(page);
    expect(state.compare).toBe('0');
    expect(state.split).toBe('0.5');
    const notices = await page.$eval('#notices', (n) => n.textContent ?? '');
    expect(notices).toMatch(/split/);
    expect(notices).toMatch(/compare/);
    await page.evaluate(() => window.torusApp.set({ compare: '1' }));
    const near = await countShown(page);
    expect(near.disagree).toBeLessThan(0.002 * near.pixels);
    console.log(`default view: ${near.disagree} of ${near.pixels} pixels disagree`);
    await page.close();
  });
});

/** The handle's centre, in CSS pixels. */
async function handleCentre(page: Page): Promise<{ x: number; y: number }> {
  const box = await boxOf(page, '.compare-handle');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

const waitForHandle = (page: Page) =>
  waitInPage(
    page,
    'the divider to show',
    () => {
      const handle = document.querySelector<HTMLElement>('.compare-handle');
      return handle !== null && !handle.hidden;
    },
    [],
  );

describe('desktop, 1280 × 800', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await session.open('animate=0', { ...DESKTOP, beforeNavigation: allowAxe });
  });

  it('the Compare switch shows the divider, which the mouse drags', async () => {
    const { page } = app;
    await page.click('#setting-compare');
    await waitForHandle(page);
    expect((await appState(page)).compare).toBe('1');
    const canvas = await boxOf(page, '#view');
    const at = await handleCentre(page);
    expect(at.x).toBeCloseTo(canvas.x + canvas.width / 2, 0);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    for (let k = 1; k <= 5; k++) await page.mouse.move(at.x - (k * canvas.width) / 20, at.y);
    await page.mouse.up();
    await splitNear(page, 0.25);
    const moved = await handleCentre(page);
    expect(moved.x).toBeCloseTo(canvas.x + 0.25 * canvas.width, -1);
    await countShown(page);
  });

  it('arrow keys move it by 1 %, Shift by 10 %; Home and End to the edges', async () => {
    const { page } = app;
    const from = await splitOf(page);
    await page.focus('.compare-handle');
    for (let k = 0; k < 3; k++) await page.keyboard.press('ArrowRight');
    await splitNear(page, from + 0.03);
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.up('Shift');
    await splitNear(page, from + 0.03 - 0.1);
    await page.keyboard.press('End');
    await splitNear(page, 1);
    await page.keyboard.press('Home');
    await splitNear(page, 0);
    expect(await page.$eval('.compare-handle', (h) => h.getAttribute('aria-valuenow'))).toBe('0.0');
    await page.keyboard.press('PageUp');
    await splitNear(page, 0.1);
  });

  it('the inspector, by clicks on either side, says which solver drew the pixel', async () => {
    const { page } = app;
    const canvas = await boxOf(page, '#view');
    const details = () => page.$eval('#inspect-details', (d) => d.textContent ?? '');
    await page.click('#inspect');
    await waitInPage(
      page,
      'the inspector to open',
      () => !document.querySelector<HTMLElement>('#inspector')!.hidden,
      [],
    );
    await page.mouse.click(canvas.x + 0.05 * canvas.width, canvas.y + canvas.height / 2);
    await pollUntil(page, 'an inspection left of the divider', async () => /left of the divider/.test(await details()));
    expect(await details()).toMatch(/closed-form classic solver/);
    await page.mouse.click(canvas.x + 0.5 * canvas.width, canvas.y + canvas.height / 2);
    await pollUntil(page, 'an inspection right of the divider', async () =>
      /right of the divider/.test(await details()),
    );
    expect(await details()).not.toMatch(/closed-form classic solver/);
  });

  it('the Solver menu sets solver, which the split picture overrides and says so', async () => {
    const { page } = app;
    await page.select('#setting-solver', 'classic');
    expect((await appState(page)).solver).toBe('classic');
    expect(await page.$eval('#setting-solver-note', (n) => n.textContent ?? '')).toMatch(/classic left, robust right/);
    await page.select('#setting-solver', 'robust');
    expect((await appState(page)).solver).toBe('robust');
  });

  it('axe finds nothing with the compare UI open', async () => {
    const { page } = app;
    await countShown(page);
    await screenshotPage(page, 'compare-desktop');
    expect(await axeViolations(page)).toEqual([]);
  });
});

type Touch = { x: number; y: number };
const touch = (client: CDPSession, type: 'touchStart' | 'touchMove' | 'touchEnd', points: Touch[]) =>
  client.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p, id) => ({ ...p, id: id + 1 })) });

describe('phone, 390 × 844', () => {
  let app: AppPage;
  beforeAll(async () => {
    const layout = phone();
    app = await session.open('animate=0&compare=1', {
      ...layout,
      beforeNavigation: async (page) => {
        await layout.beforeNavigation?.(page);
        await allowAxe(page);
      },
    });
  });

  it('a finger drags the divider by its 44 px handle', async () => {
    const { page } = app;
    await waitForHandle(page);
    const handle = await boxOf(page, '.compare-handle');
    expect(handle.width).toBeGreaterThanOrEqual(44);
    expect(handle.height).toBeGreaterThanOrEqual(44);
    const canvas = await boxOf(page, '#view');
    const at = await handleCentre(page);
    const client = await page.createCDPSession();
    await touch(client, 'touchStart', [at]);
    for (let k = 1; k <= 5; k++) await touch(client, 'touchMove', [{ x: at.x + (k * canvas.width) / 20, y: at.y }]);
    await touch(client, 'touchEnd', []);
    await splitNear(page, 0.75);
  });

  it('axe finds nothing with the compare UI open', async () => {
    const { page } = app;
    await countShown(page);
    await screenshotPage(page, 'compare-phone');
    expect(await axeViolations(page)).toEqual([]);
  });
});

describe('a fixed canvas (size)', () => {
  it('keeps the handle outside the canvas and draws no line over it', async () => {
    const app = await session.open('size=200x150&animate=0&compare=1&split=0.3', DESKTOP);
    const { page } = app;
    await waitForHandle(page);
    const canvas = await boxOf(page, '#view');
    const handle = await boxOf(page, '.compare-handle');
    expect(intersects(canvas, handle)).toBe(false);
    expect(handle.x + handle.width / 2).toBeCloseTo(canvas.x + 0.3 * canvas.width, 0);
    expect(await page.$eval('.compare-line', (l) => (l as HTMLElement).hidden)).toBe(true);
    await screenshotPage(page, 'compare-fixed-size');
    await page.close();
  });
});

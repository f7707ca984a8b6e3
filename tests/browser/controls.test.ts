// The pattern menu and the Texture button, driven with real keys and clicks: the picture must
// become exactly the golden of the chosen pattern (or of the plain albedo), and aria-pressed must
// follow the texture state while the button's label stays "Texture".

import { resolve } from 'node:path';
import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession, type AppPage } from './support/browser-session';
import { CHANNEL_TOLERANCE, GOLDEN_DIR, OUTLIER_FRACTION, saveScreenshot } from './support/golden';
import { compareImages, readCanvas, readPng } from './support/images';
import { pollUntil } from './support/waits';

let session: BrowserSession;
let app: AppPage;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=256x256&animate=0');
});

afterAll(async () => {
  await session?.close();
});

/**
 * Waits until the canvas shows the golden `name`: the change a key or click makes may need a
 * texture to load first, and nothing in the page says when it is in place but the picture itself.
 */
async function expectPicture(page: Page, name: string): Promise<void> {
  const expected = readPng(resolve(GOLDEN_DIR, `${name}.png`));
  const allowed = Math.floor(OUTLIER_FRACTION * expected.width * expected.height);
  let differing = Number.POSITIVE_INFINITY;
  await pollUntil(
    page,
    `the picture to match golden ${name}`,
    async () => {
      const image = await readCanvas(page);
      differing = compareImages(image, expected, CHANNEL_TOLERANCE).differing;
      if (differing <= allowed) saveScreenshot(`controls-${name}`, image);
      return differing <= allowed;
    },
    () => `${differing} pixels differ, ${allowed} allowed`,
  );
}

const pressed = (page: Page) => page.$eval('#texture', (b) => b.getAttribute('aria-pressed'));
const label = (page: Page) => page.$eval('#texture', (b) => b.textContent);
const selected = (page: Page) => page.$eval('#pattern', (s) => (s as HTMLSelectElement).value);
const focused = (page: Page) => page.evaluate(() => document.activeElement?.id ?? '');

describe('pattern menu', () => {
  it('lists the three built-in patterns', async () => {
    const options = await app.page.$$eval('#pattern option', (list) => list.map((o) => [o.value, o.textContent]));
    expect(options).toEqual([
      ['checkered', 'Checkered'],
      ['geometric', 'Geometric'],
      ['waves', 'Waves'],
    ]);
    expect(await selected(app.page)).toBe('checkered');
  });

  it('is reached with Tab and changes pattern with the arrow keys', async () => {
    await app.page.keyboard.press('Tab');
    expect(await focused(app.page)).toBe('pattern');
    await app.page.keyboard.press('ArrowDown');
    expect(await selected(app.page)).toBe('geometric');
    await expectPicture(app.page, 'geometric');
    await app.page.keyboard.press('ArrowDown');
    expect(await selected(app.page)).toBe('waves');
    await expectPicture(app.page, 'waves');
    expect((await app.page.evaluate(() => window.torusApp.state())).pattern).toBe('waves');
  });

  it('changes pattern through a click on the menu and a key to choose', async () => {
    await app.page.click('#pattern');
    await app.page.keyboard.press('Home');
    await app.page.keyboard.press('Enter');
    expect(await selected(app.page)).toBe('checkered');
    await expectPicture(app.page, 'checkered');
  });
});

describe('Texture button', () => {
  it('turns the texture off with a click, keeping its label', async () => {
    expect(await pressed(app.page)).toBe('true');
    await app.page.click('#texture');
    expect(await pressed(app.page)).toBe('false');
    expect(await label(app.page)).toBe('Texture');
    await expectPicture(app.page, 'texture-off');
  });

  it('turns it back on with Space and off again with Enter, once reached with the keyboard', async () => {
    await app.page.focus('#pattern');
    await app.page.keyboard.press('Tab');
    expect(await focused(app.page)).toBe('texture');
    await app.page.keyboard.press('Space');
    expect(await pressed(app.page)).toBe('true');
    await expectPicture(app.page, 'checkered');
    await app.page.keyboard.press('Enter');
    expect(await pressed(app.page)).toBe('false');
    await expectPicture(app.page, 'texture-off');
    expect((await app.page.evaluate(() => window.torusApp.state())).texture).toBe('0');
  });

  it('follows the state when it is set through the API', async () => {
    await app.page.evaluate(() => window.torusApp.set({ texture: '1' }));
    expect(await pressed(app.page)).toBe('true');
    await app.page.evaluate(() => window.torusApp.set({ pattern: 'waves' }));
    expect(await selected(app.page)).toBe('waves');
  });
});

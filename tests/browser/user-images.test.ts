// The user's own images through the file input (real files), a drop on the page and a paste: a
// good image joins the pattern menu and shows on the torus; a broken one gets a clear message
// and the texture on screen stays as it was.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, BrowserSession, type AppPage } from './support/browser-session';
import { saveScreenshot } from './support/golden';
import { pixelAt, readCanvas, type Image } from './support/images';
import { hugePng, imageFixtures, pngBytes } from './support/image-files';
import { waitForEvent, waitInPage } from './support/waits';

let session: BrowserSession;
let app: AppPage;
const files = imageFixtures();

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=160x160&animate=0', { width: 1000, height: 700 });
});
afterAll(async () => session?.close());

const notices = (page: Page) => page.$$eval('#notices li span', (list) => list.map((n) => n.textContent ?? ''));

async function upload(page: Page, path: string): Promise<void> {
  const input = (await page.$('input#image-file'))!;
  await input.uploadFile(path);
}

/** Waits until the app has chosen the pattern `name` (it decodes images asynchronously). */
const untilPattern = (page: Page, name: string, what: string) =>
  waitInPage(page, what, (wanted: string) => window.torusApp.state().pattern === wanted, [name]);

/** Waits until a notice matching `pattern` is shown. */
const untilNotice = (page: Page, pattern: RegExp, timeoutMs?: number) =>
  waitInPage(
    page,
    `a notice matching ${pattern}`,
    (source: string, flags: string) =>
      [...document.querySelectorAll('#notices li span')].some((n) =>
        new RegExp(source, flags).test(n.textContent ?? ''),
      ),
    [pattern.source, pattern.flags],
    timeoutMs,
  );

function countColour(image: Image, match: (rgb: [number, number, number]) => boolean): number {
  let n = 0;
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) {
      const [r, g, b] = pixelAt(image, x, y);
      if (match([r, g, b])) n++;
    }
  }
  return n;
}

const greenish = ([r, g, b]: [number, number, number]) => g > 90 && g > 2 * r && g > 1.5 * b;

describe('a good image', () => {
  it('joins the pattern menu and shows on the torus', async () => {
    await upload(app.page, files.good);
    await untilPattern(app.page, 'image-1', 'the image to be chosen');
    const options = await app.page.$$eval('#pattern option', (list) => list.map((o) => o.textContent));
    expect(options).toEqual(['Checkered', 'Geometric', 'Waves', 'stripes.png']);
    expect(await app.page.$eval('#pattern', (s) => (s as HTMLSelectElement).value)).toBe('image-1');
    const image = await readCanvas(app.page);
    saveScreenshot('user-image-stripes', image);
    expect(countColour(image, greenish)).toBeGreaterThan(300);
  });
});

describe('images that cannot be used', () => {
  const broken: [string, keyof typeof files, RegExp][] = [
    ['a truncated PNG', 'truncated', /truncated\.png could not be decoded/],
    ['a corrupt PNG (valid header, garbage data)', 'corrupt', /corrupt\.png could not be decoded/],
    ['an empty file', 'empty', /empty\.png is empty/],
    ['a text file named .png', 'text', /notes\.png could not be decoded/],
    ['a format the browser cannot decode', 'tiff', /scan\.tiff could not be decoded/],
    ['an SVG with a script', 'svg', /script\.svg could not be decoded/],
  ];
  for (const [what, key, message] of broken) {
    it(`${what}: says why and keeps the texture`, async () => {
      const before = await readCanvas(app.page);
      const pattern = (await appState(app.page)).pattern;
      const count = (await notices(app.page)).length;
      await upload(app.page, files[key]);
      await untilNotice(app.page, message);
      expect((await notices(app.page)).length).toBeGreaterThan(Math.min(count, 3));
      expect((await appState(app.page)).pattern).toBe(pattern);
      const after = await readCanvas(app.page);
      expect(Buffer.compare(Buffer.from(before.data), Buffer.from(after.data))).toBe(0);
      expect(await app.page.$$eval('#pattern option', (list) => list.length)).toBe(4);
    });
  }

  it('never runs the script inside an SVG', async () => {
    expect(await app.page.evaluate(() => (window as unknown as { __svgRan?: number }).__svgRan)).toBeUndefined();
  });
});

describe('an image wider than the GPU allows', () => {
  it('is scaled down to fit, and says so', async () => {
    await upload(app.page, files.wide);
    await untilPattern(app.page, 'image-2', 'the wide image to be chosen');
    // The notices of the files that failed before go once this one loads.
    await waitInPage(
      app.page,
      'the notices of failed files to go',
      () =>
        ![...document.querySelectorAll('#notices li span')].some((n) => /could not be|is empty/.test(n.textContent)),
      [],
    );
    // The scale-down notice comes once the texture is shown, which may be after the menu moved.
    await untilNotice(app.page, /9000×8, larger than this GPU allows \(8192\); it was scaled down/);
  });
});

describe('a 16000 × 16000 PNG', () => {
  it('is scaled down to fit and said so, or refused with a message, the texture kept', async () => {
    const before = (await appState(app.page)).pattern;
    const count = await app.page.$$eval('#pattern option', (list) => list.length);
    await upload(app.page, hugePng());
    // Decoding 256 megapixels on a busy machine's CPU can take a while.
    await untilNotice(app.page, /huge-16000\.png|16000×16000/, 180_000);
    const said = (await notices(app.page)).join('\n');
    const pattern = (await appState(app.page)).pattern;
    console.log(
      `16000 × 16000 PNG: ${pattern === before ? 'refused' : 'scaled down'}; the page said: ${said.split('\n').pop()}`,
    );
    if (pattern === before) {
      expect(said).toMatch(/huge-16000\.png (could not be decoded|is too large)/);
      expect(await app.page.$$eval('#pattern option', (list) => list.length)).toBe(count);
    } else {
      expect(said).toMatch(/16000×16000, larger than this GPU allows \(8192\); it was scaled down/);
    }
    await app.page.evaluate((p) => window.torusApp.set({ pattern: p }), before);
    // The huge texture's GPU work (upload, mipmaps) may still be queued: a frame resolves once the
    // GPU has reached it, so the next test waits only for its own image.
    await waitForEvent(
      'the GPU to finish the huge image',
      app.page.evaluate(() => window.torusApp.frame()),
      180_000,
    );
  });
});

describe('drop and paste', () => {
  const pngBase64 = pngBytes(16, 16, () => [20, 200, 60]).toString('base64');

  async function deliver(page: Page, how: 'drop' | 'paste', name: string): Promise<void> {
    await page.evaluate(
      (data, kind, fileName) => {
        const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
        const transfer = new DataTransfer();
        transfer.items.add(new File([bytes], fileName, { type: 'image/png' }));
        if (kind === 'drop') {
          document.body.dispatchEvent(
            new DragEvent('dragover', { dataTransfer: transfer, bubbles: true, cancelable: true }),
          );
          document.body.dispatchEvent(
            new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }),
          );
        } else {
          document.dispatchEvent(
            new ClipboardEvent('paste', { clipboardData: transfer, bubbles: true, cancelable: true }),
          );
        }
      },
      pngBase64,
      how,
      name,
    );
  }

  /** The name the next user image will get. */
  const nextImage = async (page: Page) =>
    `image-${(await page.$$eval('#pattern option', (list) => list.length)) - 3 + 1}`;

  it('takes an image dropped on the page', async () => {
    const name = await nextImage(app.page);
    await deliver(app.page, 'drop', 'dropped.png');
    await untilPattern(app.page, name, 'the dropped image to be chosen');
    expect(await app.page.$$eval('#pattern option', (list) => list.map((o) => o.textContent))).toContain('dropped.png');
  });

  it('takes a pasted image', async () => {
    const name = await nextImage(app.page);
    await deliver(app.page, 'paste', 'pasted.png');
    await untilPattern(app.page, name, 'the pasted image to be chosen');
    const image = await readCanvas(app.page);
    expect(countColour(image, greenish)).toBeGreaterThan(1000);
  });
});

// Device loss: when the GPU device goes (simulated with torusApp.debug.loseDevice(), which
// destroys it as a reset would), the app acquires a new adapter and device, rebuilds everything
// and shows the same state and the same picture, within 2 s, twenty times in a row; a user's
// image and the animation survive it too.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession } from './support/browser-session';
import { compareImages, readCanvas } from './support/images';
import { imageFixtures } from './support/image-files';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

describe('device loss', () => {
  it('recovers the same state and picture within 2 s, 20 times in a row', async () => {
    const app = await session.open('size=160x120&animate=0&pattern=geometric&light=20,12');
    const before = await readCanvas(app.page);
    const state = await app.page.evaluate(() => window.torusApp.state());
    const times: number[] = [];
    for (let k = 0; k < 20; k++) {
      const started = Date.now();
      await app.page.evaluate(() => window.torusApp.debug.loseDevice());
      const after = await readCanvas(app.page);
      times.push(Date.now() - started);
      expect(compareImages(after, before, 0).differing, `picture after loss ${k + 1}`).toBe(0);
    }
    console.log(`device loss: 20 recoveries, ${Math.min(...times)}–${Math.max(...times)} ms each`);
    expect(Math.max(...times)).toBeLessThanOrEqual(2000);
    expect(await app.page.evaluate(() => window.torusApp.state())).toEqual(state);
    expect(await app.page.$eval('#notices', (n) => n.textContent)).toMatch(/GPU was reset/);
    expect(app.problems).toEqual([]);
    await app.page.close();
  });

  it('keeps a user image and the animation through a loss', async () => {
    const app = await session.open('size=120x90');
    await (await app.page.$('input#image-file'))!.uploadFile(imageFixtures().good);
    await app.page.waitForFunction(() => window.torusApp.state().pattern === 'image-1');
    await app.page.evaluate(() => window.torusApp.debug.loseDevice());
    const frames = await app.page.evaluate(async () => {
      const start = window.torusApp.debug.frameCount();
      await new Promise((r) => setTimeout(r, 500));
      return window.torusApp.debug.frameCount() - start;
    });
    expect(frames, 'the animation runs on after the loss').toBeGreaterThan(3);
    await app.page.evaluate(() => window.torusApp.set({ animate: '0' }));
    const image = await readCanvas(app.page);
    let green = 0;
    for (let k = 0; k < image.data.length; k += 4)
      if ((image.data[k + 1] ?? 0) > 150 && (image.data[k] ?? 0) < 80) green++;
    expect(green, 'the user image is still on the torus').toBeGreaterThan(100);
    expect(app.problems).toEqual([]);
    await app.page.close();
  });
});

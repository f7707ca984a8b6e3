// Device loss: when the GPU device goes (simulated with torusApp.debug.loseDevice(), which
// destroys it as a reset would), the app acquires a new adapter and device, rebuilds everything
// and shows the same state and the same picture, twenty times in a row; a user's image and the
// animation survive it too. Recovery times are printed; they are bounded only generously (20 s),
// since a busy machine may be several times slower than the one the figures came from.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession } from './support/browser-session';
import { saveScreenshot } from './support/golden';
import { compareImages, readCanvas } from './support/images';
import { imageFixtures } from './support/image-files';
import { waitForFrames, waitInPage } from './support/waits';

/**
 * A recovery slower than this is a hang, not a slow machine: the slowest seen was 6.6 s, on the
 * 2-core machine with other test runs keeping it 5 times oversubscribed (0.6–0.8 s when idle).
 */
const RECOVERY_LIMIT_MS = 20_000;

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

describe('device loss', () => {
  it('recovers the same state and picture, 20 times in a row', async () => {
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
      if (k === 19) saveScreenshot('device-loss-after-20', after);
    }
    console.log(`device loss: 20 recoveries, ${Math.min(...times)}–${Math.max(...times)} ms each`);
    expect(Math.max(...times), 'the slowest recovery, in ms').toBeLessThanOrEqual(RECOVERY_LIMIT_MS);
    expect(await app.page.evaluate(() => window.torusApp.state())).toEqual(state);
    expect(await app.page.$eval('#notices', (n) => n.textContent)).toMatch(/GPU was reset/);
    await app.page.close();
  });

  it('keeps a user image and the animation through a loss', async () => {
    const app = await session.open('size=120x90');
    await (await app.page.$('input#image-file'))!.uploadFile(imageFixtures().good);
    await waitInPage(app.page, 'the user image to be chosen', () => window.torusApp.state().pattern === 'image-1', []);
    await app.page.evaluate(() => window.torusApp.debug.loseDevice());
    // The animation loop runs on by itself: more frames come without anything asking for them.
    const recovered = await app.page.evaluate(() => window.torusApp.debug.frameCount());
    await waitForFrames(app.page, recovered, 5);
    // Paused at the starting pose, so that the picture does not depend on how long all this took.
    await app.page.evaluate(() => window.torusApp.set({ animate: '0', spin: '20', tilt: '28' }));
    const image = await readCanvas(app.page);
    saveScreenshot('device-loss-user-image', image);
    let green = 0;
    for (let k = 0; k < image.data.length; k += 4)
      if ((image.data[k + 1] ?? 0) > 150 && (image.data[k] ?? 0) < 80) green++;
    expect(green, 'the user image is still on the torus').toBeGreaterThan(100);
    await app.page.close();
  });
});

// The animation loop's adaptive quality: on a canvas too large for 30 fps here it lowers the render
// scale (never below half the CSS-pixel resolution) or defers anti-aliasing; the moment motion
// stops it draws the full-quality picture, the very one a fresh load of the same state shows; debug
// views are never reduced.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession, type AppPage } from './support/browser-session';
import { pollUntil, waitForFrames, waitForIdle, waitInPage } from './support/waits';

let session: BrowserSession;

beforeAll(async () => {
  session = await BrowserSession.start();
});

afterAll(async () => {
  await session?.close();
});

/** A window in which nothing covers the canvas, so that its screenshot is the picture alone. */
const DESKTOP = { width: 1280, height: 800 };

/** Large enough that a SwiftShader frame of the defaults takes well over 33 ms. */
const SIZE = '640x480';

const loopQuality = (page: Page) => page.evaluate(() => window.torusApp.debug.loopQuality());

/** The canvas as the page shows it. */
async function shownCanvas(page: Page): Promise<Uint8Array> {
  const canvas = await page.$('canvas');
  if (!canvas) throw new Error('no canvas');
  return new Uint8Array(await canvas.screenshot({ type: 'png' }));
}

describe('adaptive quality', () => {
  let app: AppPage;

  it('lowers the quality while the torus spins, within the floor', async () => {
    app = await session.open(`size=${SIZE}`, DESKTOP);
    const seen: { scale: number; antialias: boolean }[] = [];
    await pollUntil(
      app.page,
      'the loop to draw a reduced frame',
      async () => {
        const quality = await loopQuality(app.page);
        seen.push(quality);
        return quality.scale < 1 || !quality.antialias;
      },
      () => `last loop quality ${JSON.stringify(seen.at(-1))}`,
    );
    // Half the CSS-pixel resolution at a device pixel ratio of 1.
    for (const quality of seen) expect(quality.scale).toBeGreaterThanOrEqual(0.5);
  });

  it('draws the full-quality picture of a fresh load the moment the spin is paused', async () => {
    // A page behind another of its window gets no animation frames.
    await app.page.bringToFront();
    await app.page.evaluate(() => window.torusApp.set({ animate: '0' }));
    await waitForIdle(app.page);
    expect(await loopQuality(app.page)).toEqual({ scale: 1, antialias: true });
    const paused = await shownCanvas(app.page);
    const state = await app.page.evaluate(() => window.torusApp.state());
    const fresh = await session.open(new URLSearchParams(state).toString(), DESKTOP);
    await waitForIdle(fresh.page);
    expect(Buffer.from(await shownCanvas(fresh.page)).equals(Buffer.from(paused))).toBe(true);
    await fresh.page.close();
  });

  it("leaves the fresh load's picture after Pause, wherever in the turn it is clicked (20 moments)", async () => {
    // The frame-time readout on, as a user has it (its timed frames end later).
    const playing = await session.open(`size=${SIZE}&spinAxis=torus&stats=1`, DESKTOP);
    const reference = await session.open(`size=${SIZE}&spinAxis=torus&animate=0`, DESKTOP);
    const frames = () => playing.page.evaluate(() => window.torusApp.debug.frameCount());
    for (let k = 0; k < 20; k++) {
      // A page in the background gets no animation frames: each page is brought forward to work.
      await playing.page.bringToFront();
      if (k > 0) await playing.page.click('#pause');
      // A different number of loop frames each time, so that the click falls at other moments of a frame.
      await waitForFrames(playing.page, await frames(), 1 + (k % 4));
      await playing.page.click('#pause');
      await waitForIdle(playing.page);
      const paused = await shownCanvas(playing.page);
      const state = await playing.page.evaluate(() => window.torusApp.state());
      expect(state.animate, `moment ${k}`).toBe('0');
      await reference.page.bringToFront();
      await reference.page.evaluate((s) => window.torusApp.set(s), state);
      await waitForIdle(reference.page);
      const fresh = await shownCanvas(reference.page);
      expect(Buffer.from(paused).equals(Buffer.from(fresh)), `moment ${k}: spin ${state.spin}`).toBe(true);
    }
    await Promise.all([playing.page.close(), reference.page.close()]);
  });

  it("shows each moving frame of a torus turning about its own axis as its pose's still picture, but for the edges", async () => {
    const page = (await session.open(`size=${SIZE}&spinAxis=torus`)).page;
    // The reshade pipeline is built off the first frame's path: on a busy machine the first loop
    // frames are traced at the controller's level until it is ready.
    await waitInPage(
      page,
      'a loop frame at full scale, one ray a pixel (reshaded)',
      () => {
        const { scale, antialias } = window.torusApp.debug.loopQuality();
        return scale === 1 && !antialias;
      },
      [],
    );
    const compared = await page.evaluate(async () => {
      const t = window.torusApp;
      const frames = [];
      for (let k = 0; k < 3; k++) frames.push(await t.debug.loopFrame());
      const result = [];
      for (const moving of frames) {
        await t.set({ ...moving.state, animate: '0' });
        const still = await t.pixels();
        const { width, height, data } = still;
        let squares = 0;
        for (let i = 0; i < data.length; i += 4)
          for (let c = 0; c < 3; c++) squares += ((data[i + c] ?? 0) - (moving.data[i + c] ?? 0)) ** 2;
        // The still picture's inside (a torus pixel whose 8 neighbours are torus too) that the
        // moving frame shows as background: a tile the reshade left out.
        const background = (pixels: Uint8ClampedArray | Uint8Array, i: number) =>
          pixels[i] === data[0] && pixels[i + 1] === data[1] && pixels[i + 2] === data[2];
        let holes = 0;
        for (let y = 1; y < height - 1; y++)
          for (let x = 1; x < width - 1; x++) {
            let inside = true;
            for (let dy = -1; dy <= 1; dy++)
              for (let dx = -1; dx <= 1; dx++) inside &&= !background(data, ((y + dy) * width + x + dx) * 4);
            if (inside && background(moving.data, (y * width + x) * 4)) holes += 1;
          }
        result.push({ db: 10 * Math.log10((255 * 255 * 3 * width * height) / Math.max(squares, 1e-9)), holes });
      }
      return result;
    });
    // Reshaded frames are 35 to 41 dB here, half-size frames stretched about 32 dB, a frame of
    // another pose or spin far less.
    for (const { db, holes } of compared) {
      expect(db).toBeGreaterThan(34);
      expect(holes).toBe(0);
    }
    await page.close();
  });

  it('goes back to the full-size picture of a torus turning about its own axis once a drag of the camera ends', async () => {
    const { page } = await session.open(`size=${SIZE}&spinAxis=torus`, DESKTOP);
    const [cx, cy] = await page.$eval('#view', (canvas) => {
      const box = canvas.getBoundingClientRect();
      return [box.x + box.width / 2, box.y + box.height / 2] as const;
    });
    await page.mouse.move(cx + 40, cy);
    await page.mouse.down();
    let step = 0;
    // Traced at full scale, a dragged frame of this size is far slower than 30 fps here.
    await pollUntil(page, 'a loop frame below full scale while the camera is dragged', async () => {
      step += 1;
      await page.mouse.move(cx + 40 * Math.cos(step / 4), cy + 40 * Math.sin(step / 4));
      return (await loopQuality(page)).scale < 1;
    });
    await page.mouse.up();
    const released = await page.evaluate(() => window.torusApp.debug.frameCount());
    await waitInPage(
      page,
      'a reshaded loop frame (full scale, one ray a pixel), or 20 loop frames, after the drag',
      (since: number) => {
        const { scale, antialias } = window.torusApp.debug.loopQuality();
        return (scale === 1 && !antialias) || window.torusApp.debug.frameCount() >= since + 20;
      },
      [released],
    );
    expect(await loopQuality(page), 'the loop quality within 20 frames of the drag').toEqual({
      scale: 1,
      antialias: false,
    });
    // A frame reshaded on the distances held again, not one traced at a lower scale (about 32 dB here).
    const db = await page.evaluate(async () => {
      const t = window.torusApp;
      const moving = await t.debug.loopFrame();
      await t.set({ ...moving.state, animate: '0' });
      const still = await t.pixels();
      let squares = 0;
      for (let i = 0; i < still.data.length; i += 4)
        for (let c = 0; c < 3; c++) squares += ((still.data[i + c] ?? 0) - (moving.data[i + c] ?? 0)) ** 2;
      return 10 * Math.log10((255 * 255 * 3 * still.width * still.height) / Math.max(squares, 1e-9));
    });
    expect(db).toBeGreaterThan(34);
    await page.close();
  });

  // Below full scale a canvas that fills its box is presented smaller while it moves; at a ratio of
  // 2, at most at CSS resolution. At ratio 1, the desktop's canvas: a vertical spin traced at that
  // size is far slower than 30 fps on any machine of this kind, so the loop goes below full scale.
  for (const { ratio, view, query } of [
    { ratio: 1, view: { ...DESKTOP, deviceScaleFactor: 1 }, query: 'spinAxis=world' },
    { ratio: 2, view: { width: 320, height: 300, deviceScaleFactor: 2 }, query: 'spinAxis=torus' },
  ]) {
    it(`at a device pixel ratio of ${ratio} presents a moving picture below full scale as a smaller buffer, and the still one at the full buffer`, async () => {
      const { page } = await session.open(query, view);
      const buffer = () =>
        page.$eval('#view', (c) => {
          const canvas = c as HTMLCanvasElement;
          const box = canvas.getBoundingClientRect();
          return { width: canvas.width, height: canvas.height, cssWidth: box.width, cssHeight: box.height };
        });
      await waitInPage(
        page,
        'a loop frame presented at most at CSS resolution, below full scale',
        (most: number) => {
          const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
          const css = canvas.getBoundingClientRect().width;
          return canvas.width <= css * most + 1 && canvas.width < css * window.devicePixelRatio - 1;
        },
        [ratio === 1 ? 0.99 : 1],
      );
      // A copy of a moving frame is stretched to the still picture's buffer.
      const copy = await page.evaluate(async () => {
        const frame = await window.torusApp.debug.loopFrame();
        return [frame.width, frame.height];
      });
      await page.click('#pause');
      await waitForIdle(page);
      const still = await buffer();
      expect([still.width, still.height]).toEqual([
        Math.round(still.cssWidth * ratio),
        Math.round(still.cssHeight * ratio),
      ]);
      expect(copy).toEqual([still.width, still.height]);
      expect(await loopQuality(page)).toEqual({ scale: 1, antialias: true });
      await page.close();
    });
  }

  it('never reduces a debug view', async () => {
    await app.page.bringToFront();
    await app.page.evaluate(() => window.torusApp.set({ view: 'normal', animate: '1' }));
    // A shaded frame already in flight may still land; after two more, every frame is the normal view's.
    await waitForFrames(app.page, await app.page.evaluate(() => window.torusApp.debug.frameCount()), 2);
    const since = await app.page.evaluate(() => window.torusApp.debug.frameCount());
    const seen: { scale: number; antialias: boolean }[] = [];
    await pollUntil(app.page, 'twenty loop frames of the normal view', async () => {
      seen.push(await loopQuality(app.page));
      return (await app.page.evaluate(() => window.torusApp.debug.frameCount())) >= since + 20;
    });
    expect(seen.filter((quality) => quality.scale !== 1)).toEqual([]);
  });
});

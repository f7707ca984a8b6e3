// "Save video" through the real controls: a 96×96, 12-frame turn is saved, read back with mediabunny
// and holds the right frames, size and duration, its frames matching pixels() at their times;
// Cancel stops a recording and the app goes on; a spin speed of 0, bad sizes, a browser without
// WebCodecs and one without any codec each get a clear message, an outcome the notice of its kind.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession, afterTwoFrames, type AppPage } from './support/browser-session';
import { OUTPUT_DIR, saveScreenshot } from './support/golden';
import { assertNotBlank, readCanvas, type Image } from './support/images';
import { followDownloads, type Downloads } from './support/downloads';
import { countGpuObjects, createdBetween, gpuCounts } from './support/gpu-objects';
import { screenshotPage } from './support/layout';
import { waitInPage } from './support/waits';
import { decodeVideo } from './support/video-reader';

let session: BrowserSession;
let downloads: Downloads;
const LONG_WAIT = { timeout: 240_000, polling: 100 };

beforeAll(async () => {
  session = await BrowserSession.start();
  downloads = await followDownloads(session.context, resolve(OUTPUT_DIR, 'video-downloads'));
});
afterAll(async () => session?.close());

const status = (page: Page) => page.$eval('#video-status', (s) => s.textContent ?? '');
const note = (page: Page) => page.$eval('#video-note', (s) => s.textContent ?? '');
const saveDisabled = (page: Page) => page.$eval('#save-video', (b) => (b as HTMLButtonElement).disabled);
/** The video's controls are bound after the first frame (the note says what Save video will do). */
const videoBound = (page: Page) =>
  waitInPage(
    page,
    'the video controls to be bound',
    () => document.querySelector('#video-note')!.textContent !== '',
    [],
  );
/** The video's one notice: its kind (the class it is shown with) and its text. */
const videoNotice = (page: Page) =>
  page.$eval('#notices li[data-key="video"]', (li) => [li.className, li.querySelector('.notice-text')?.textContent]);
const frameCount = (page: Page) => page.evaluate(() => window.torusApp.debug.frameCount());

/** Types into the size field as a user would: select what is there, type over it. */
async function typeSize(page: Page, size: string): Promise<void> {
  await page.click('#video-size', { count: 3 });
  await page.keyboard.press('End');
  await page.keyboard.down('Shift');
  await page.keyboard.press('Home');
  await page.keyboard.up('Shift');
  await page.keyboard.type(size);
}

/** Waits until the video status reads `pattern`; fails with what it said instead. */
async function waitForStatus(page: Page, pattern: RegExp): Promise<string> {
  try {
    await page.waitForFunction(
      (source: string) => new RegExp(source).test(document.querySelector('#video-status')?.textContent ?? ''),
      LONG_WAIT,
      pattern.source,
    );
  } catch (error) {
    throw new Error(`the video status never matched ${pattern}: it says "${await status(page)}"`, { cause: error });
  }
  return status(page);
}

/** Waits until the video status gives an outcome (not progress) and returns it. */
async function outcome(page: Page): Promise<string> {
  await page.waitForFunction(() => {
    const said = document.querySelector('#video-status')?.textContent ?? '';
    return said !== '' && !/^(Preparing|Recording)/.test(said);
  }, LONG_WAIT);
  return status(page);
}

/** Presses Save video with the controls as they are set; what the status says of it at the end. */
async function pressSave(page: Page): Promise<string> {
  // A fresh status, so that the last video's outcome is not taken for this one's.
  await page.$eval('#video-status', (s) => (s.textContent = ''));
  await page.click('#save-video');
  return outcome(page);
}

/** The saved file, once Chromium reports it complete. */
async function savedFile(name: string): Promise<Uint8Array> {
  try {
    return new Uint8Array(readFileSync(await downloads.saved(name)));
  } catch (error) {
    throw new Error(`${(error as Error).message} Found ${downloads.listed().join(', ')}.`, { cause: error });
  }
}

/** Mean absolute difference of each of R, G, B over the picture, in 1/255 steps. */
function meanChannelError(a: Image, b: Image): number[] {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  const sums = [0, 0, 0];
  for (let i = 0; i < a.data.length; i += 4) {
    for (let c = 0; c < 3; c++) sums[c]! += Math.abs((a.data[i + c] ?? 0) - (b.data[i + c] ?? 0));
  }
  return sums.map((sum) => sum / (a.width * a.height));
}

/**
 * An untextured torus lit from a fixed world direction: tilted, it precesses as it spins, so its
 * outline and shading change every frame. A textured one would not do here: its red and white
 * checks, 6 px across at 96 × 96, lose 5.7/255 of red to 4:2:0 chroma alone (measured without any
 * codec), beyond the 3/255 the comparison allows; see docs/video.md.
 */
const SCENE = 'size=96x96&spinSpeed=360&animate=0&texture=0&lightFrame=world';

/** The picture pixels() shows at animated time `seconds` from the pose at time 0, `spin0`. */
async function pixelsAt(page: Page, spin0: number, seconds: number): Promise<Image> {
  await page.evaluate((spin) => window.torusApp.set({ animate: '0', spin }), String(spin0 + 360 * seconds));
  return readCanvas(page);
}

/** Saves a video with the controls as they are set; the file's bytes. */
async function saveVideo(page: Page, name: string): Promise<Uint8Array> {
  expect(await pressSave(page)).toMatch(new RegExp(`^Saved ${name.replace(/\./g, '\\.')}: `));
  return savedFile(name);
}

describe('Save video', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await session.open(SCENE, { width: 1280, height: 800, beforeNavigation: countGpuObjects });
    await videoBound(app.page);
  });

  it('saves one turn, 12 frames of 96 × 96 over 1 s, whose frames match pixels() at their times', async () => {
    const { page } = app;
    await typeSize(page, '96x96');
    await page.select('#video-fps', '12');
    expect(await note(page)).toBe('One turn at 96 × 96: 12 frames, 1.00 s; the video loops.');
    const before = await frameCount(page);
    const said = await pressSave(page);
    console.log(said);
    expect(said).toMatch(/^Saved torus-turn-96x96-12fps-vp9\.webm: VP9 \(WebM\), 12 frames, \d+ KB, in [\d.]+ s\.$/);
    expect(await page.$eval('#video-progress', (p) => (p as HTMLElement).hidden)).toBe(true);
    expect(await page.$eval('#cancel-video', (b) => (b as HTMLElement).hidden)).toBe(true);
    // Rendering the video drew no frames of the picture, and the paused app stays idle.
    await afterTwoFrames(page);
    expect(await frameCount(page)).toBe(before);

    const k = 7;
    const video = await decodeVideo(session, await savedFile('torus-turn-96x96-12fps-vp9.webm'), [0, k]);
    expect(video.codec).toBe('vp9');
    expect([video.width, video.height]).toEqual([96, 96]);
    expect(video.timestamps.length).toBe(12);
    video.timestamps.forEach((t, i) => expect(t).toBeCloseTo(i / 12, 3));
    expect(video.duration).toBeCloseTo(1, 3);

    const spin0 = Number((await page.evaluate(() => window.torusApp.state())).spin);
    for (const index of [0, k]) {
      const decoded = video.frames.get(index);
      if (!decoded) throw new Error(`frame ${index} was not decoded`);
      assertNotBlank(decoded, 20);
      const expected = await pixelsAt(page, spin0, index / 12);
      saveScreenshot(`video-frame-${index}`, decoded);
      saveScreenshot(`video-pixels-${index}`, expected);
      const error = meanChannelError(decoded, expected);
      console.log(`frame ${index}: mean error per channel ${error.map((e) => e.toFixed(2)).join(', ')} (of 255)`);
      for (const channel of error) expect(channel).toBeLessThanOrEqual(3);
      // The frame is the picture of its own time, not of the frame before or after it.
      for (const neighbour of [index - 1, index + 1]) {
        const other = meanChannelError(decoded, await pixelsAt(page, spin0, neighbour / 12));
        expect(Math.max(...other)).toBeGreaterThan(2 * Math.max(...error));
      }
    }
    await page.evaluate((spin) => window.torusApp.set({ spin }), String(spin0));
  });

  it('writes AV1 in WebM and H.264 in MP4 (where the browser has it), a turn of 12.34 frames lasting one turn', async () => {
    const { page } = app;
    // 350 °/s: a turn of 1.0286 s is 12.34 frames at 12 fps; 12 are made, the last held to the end.
    await page.evaluate(() => window.torusApp.set({ spinSpeed: '350' }));
    await typeSize(page, '96x96');
    await page.select('#video-fps', '12');
    expect(await note(page)).toMatch(/^One turn at \d+ × \d+: 12 frames, 1\.03 s; the video loops\.$/);
    for (const [format, codec, file] of [
      ['webm-av1', 'av1', 'torus-turn-96x96-12fps-av1.webm'],
      ['mp4-avc', 'avc', 'torus-turn-96x96-12fps-avc.mp4'],
    ] as const) {
      await page.select('#video-format', format);
      const encodes = await page.evaluate(
        (name) => VideoEncoder.isConfigSupported({ codec: name, width: 96, height: 96, bitrate: 250e3, framerate: 12 }),
        codec === 'av1' ? 'av01.0.01M.08' : 'avc1.64000c',
      );
      if (!encodes.supported) {
        expect(await pressSave(page)).toMatch(/^The video could not be made: This browser cannot encode .* at 96 × 96/);
        continue;
      }
      const video = await decodeVideo(session, await saveVideo(page, file), [0]);
      expect(video.codec).toBe(codec);
      expect([video.width, video.height]).toEqual([96, 96]);
      expect(video.timestamps.length).toBe(12);
      video.timestamps.forEach((t, i) => expect(t).toBeCloseTo(i / 12, 3));
      expect(video.duration).toBeCloseTo(360 / 350, 3);
      for (const error of meanChannelError(video.frames.get(0)!, await readCanvas(page))) {
        expect(error).toBeLessThanOrEqual(3);
      }
    }
    await page.select('#video-format', 'auto');
    await page.evaluate(() => window.torusApp.set({ spinSpeed: '360' }));
  });

  it('makes no GPU objects per frame: a video of 24 frames makes as many as one of 12', async () => {
    const { page } = app;
    await typeSize(page, '80x80');
    // A first video of this size makes the renderer's targets for its bands, which it keeps.
    await page.select('#video-fps', '12');
    await saveVideo(page, 'torus-turn-80x80-12fps-vp9.webm');
    const made: Record<string, number>[] = [];
    for (const fps of ['12', '24']) {
      await page.select('#video-fps', fps);
      const before = await gpuCounts(page);
      await saveVideo(page, `torus-turn-80x80-${fps}fps-vp9.webm`);
      // Command encoders are made per submit by design; everything else counts, views included.
      made.push(createdBetween(before, await gpuCounts(page), ['createCommandEncoder']));
    }
    console.log('GPU objects made per video:', JSON.stringify(made));
    expect(made[1]).toEqual(made[0]);
    expect(made[0]!.createTexture).toBeGreaterThan(0);
  });

  it('says there is no turn to record while the spin speed is 0', async () => {
    const { page } = app;
    await page.select('#video-fps', '12');
    await page.evaluate(() => window.torusApp.set({ spinSpeed: '0' }));
    expect(await saveDisabled(page)).toBe(true);
    expect(await note(page)).toBe('Spin speed is 0: there is no turn to record.');
    expect(await page.$eval('#save-video', (b) => b.getAttribute('aria-describedby'))).toBe('video-note');
    await page.evaluate(() => window.torusApp.set({ spinSpeed: '360', tiltSpeed: '90' }));
    expect(await saveDisabled(page)).toBe(false);
    expect(await note(page)).toMatch(
      /^One turn at \d+ × \d+: 12 frames, 1\.00 s\. The tilt also moves and is not back where it started after one turn, so the loop jumps\.$/,
    );
    await page.evaluate(() => window.torusApp.set({ tiltSpeed: '720' }));
    expect(await note(page)).toMatch(/the video loops\.$/);
    await page.evaluate(() => window.torusApp.set({ tiltSpeed: '0' }));
  });

  it('checks the size as it is typed, with a reason and a size that can be used, before Save', async () => {
    const { page } = app;
    const limit = await page.evaluate(() =>
      navigator.gpu.requestAdapter().then((a) => a!.limits.maxTextureDimension2D),
    );
    const problem = () => page.$eval('#video-size-problem', (p) => ((p as HTMLElement).hidden ? null : p.textContent));
    const invalid = () => page.$eval('#video-size', (i) => i.getAttribute('aria-invalid'));
    await typeSize(page, '96x96');
    await page.keyboard.press('Enter');
    expect(await page.$eval('#video-size', (i) => i.getAttribute('aria-describedby'))).toContain('video-size-problem');
    for (const [typed, reason, suggestion] of [
      ['abc', /^"abc" is not a video size/, '96x96'],
      ['321x181', /^321 × 181 has an odd side/, '320x180'],
      ['99999x99999', /^99999 × 99999 is larger than this GPU renders/, `${limit}x${limit}`],
      ['0x0', /^0 × 0 is too small/, '16x16'],
    ] as const) {
      // Typed, not yet applied: the field says so at once, Save waits, the note says why.
      await typeSize(page, typed);
      expect(await invalid(), typed).toBe('true');
      expect(await problem(), typed).toMatch(reason);
      expect(await problem(), typed).toMatch(new RegExp(`Use ${suggestion}$`));
      expect(await saveDisabled(page), typed).toBe(true);
      expect(await note(page), typed).toBe('Save video waits for a size it can use (see above).');
      if (typed === '321x181') await screenshotPage(page, 'video-size-invalid');
    }
    // Leaving the field keeps the bad value to be fixed; Esc puts back the last good one.
    await page.keyboard.press('Tab');
    expect(await invalid()).toBe('true');
    await page.focus('#video-size');
    await page.keyboard.press('Escape');
    expect(await page.$eval('#video-size', (i) => (i as HTMLInputElement).value)).toBe('96x96');
    expect([await invalid(), await problem(), await saveDisabled(page)]).toEqual([null, null, false]);
    // The suggestion is one click away.
    await typeSize(page, '321x181');
    await page.click('#video-size-problem .suggestion');
    expect(await page.$eval('#video-size', (i) => (i as HTMLInputElement).value)).toBe('320x180');
    expect(await note(page)).toMatch(/^One turn at 320 × 180: /);
    // A good value shows in the note as it is typed, and is applied on Enter.
    await typeSize(page, '1280x720');
    expect(await note(page)).toMatch(/^One turn at 1280 × 720: /);
    expect(await saveDisabled(page)).toBe(false);
    await page.keyboard.press('Enter');
    await page.keyboard.type('x');
    await page.keyboard.press('Escape');
    expect(await page.$eval('#video-size', (i) => (i as HTMLInputElement).value)).toBe('1280x720');
    expect(downloads.listed().filter((name) => /torus-turn-(321|99999|0x)/.test(name))).toEqual([]);
  });

  it('stops at Cancel, saves nothing and leaves the app running', async () => {
    const { page } = app;
    await page.evaluate(() => window.torusApp.set({ spinSpeed: '5' }));
    await typeSize(page, '64x64');
    await page.select('#video-fps', '12');
    await page.click('#save-video');
    expect(await waitForStatus(page, /^Recording frame (?:[3-9]|[1-9]\d+) of \d+/)).toMatch(/ of 864…$/);
    await page.click('#cancel-video');
    expect(await outcome(page)).toBe('Video cancelled; nothing was saved.');
    expect(await videoNotice(page)).toEqual(['notice news', 'Video cancelled; nothing was saved.']);
    expect(await saveDisabled(page)).toBe(false);
    expect(await page.$eval('#video-size', (i) => (i as HTMLInputElement).disabled)).toBe(false);
    expect(downloads.listed().filter((name) => name.startsWith('torus-turn-64x64'))).toEqual([]);
    expect((await page.evaluate(() => window.torusApp.state())).spinSpeed).toBe('5');
    assertNotBlank(await readCanvas(page));
  });
});

describe('without an encoder', () => {
  it('says WebCodecs is missing, and the app keeps running', async () => {
    const app = await session.open('size=96x96&animate=0', {
      beforeNavigation: async (page) => {
        await page.evaluateOnNewDocument(() => {
          delete (window as { VideoEncoder?: unknown }).VideoEncoder;
        });
      },
    });
    await videoBound(app.page);
    expect(await saveDisabled(app.page)).toBe(true);
    expect(await note(app.page)).toMatch(/^Saving video needs WebCodecs, which this browser lacks/);
    assertNotBlank(await readCanvas(app.page));
    await app.page.close();
  });

  it('says no codec is available, and the app keeps running', async () => {
    const app = await session.open('size=96x96&animate=0&spinSpeed=360', {
      beforeNavigation: async (page) => {
        await page.evaluateOnNewDocument(() => {
          VideoEncoder.isConfigSupported = (config) => Promise.resolve({ supported: false, config });
        });
      },
    });
    await videoBound(app.page);
    await typeSize(app.page, '96x96');
    const said = await pressSave(app.page);
    expect(said).toMatch(/encodes none of VP9 \(WebM\), AV1 \(WebM\), H\.264 \(MP4\) at 96 × 96 at 30 fps/);
    expect(await videoNotice(app.page)).toEqual(['notice error', said]);
    expect(await saveDisabled(app.page)).toBe(false);
    assertNotBlank(await readCanvas(app.page));
    await app.page.close();
  });
});
